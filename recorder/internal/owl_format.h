// Constants and small rules of the KnowRob OWL format shared by the exporter and the
// importer, so that what one writes the other reads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "recorder/episode_data.h"

namespace autoexp::recorder::internal {

inline constexpr const char* kXsdString = "&xsd;string";
inline constexpr const char* kXsdBoolean = "&xsd;boolean";
inline constexpr const char* kXsdDouble = "&xsd;double";
inline constexpr const char* kXsdBase64 = "&xsd;base64Binary";
inline constexpr const char* kKnowrobPose = "&knowrob;Pose";

inline constexpr std::string_view kOwlNs = "http://www.w3.org/2002/07/owl#";
inline constexpr std::string_view kXsdNs = "http://www.w3.org/2001/XMLSchema#";
inline constexpr std::string_view kKnowrobNs = "http://knowrob.org/kb/knowrob.owl#";
inline constexpr std::string_view kRdfsNs = "http://www.w3.org/2000/01/rdf-schema#";
inline constexpr std::string_view kRdfNs = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline constexpr std::string_view kLogNs = "http://knowrob.org/kb/cram_log.owl#";

/// The document start up to and including the ontology element, as the original wrote it.
extern const char* const kOwlHeader;

/// Context properties with a fixed meaning; parameter and purpose names equal to one of
/// them get their first byte escaped (see context_property_name).
const std::vector<std::string_view>& reserved_context_properties();
/// Same for the RobotExperiment individual (metadata keys).
const std::vector<std::string_view>& reserved_experiment_properties();

/// `encoded` unless it is a reserved context property, then with its first byte escaped.
std::string context_property_name(const std::string& encoded);
/// `encoded` unless it is a reserved experiment property, then with its first byte escaped.
std::string experiment_property_name(const std::string& encoded);

/// The failure class an importer infers for a context without knowrob:failureClass: the
/// class of its last thrown failure when it failed, else "".
std::string derived_failure_class(const ContextRecord& context,
                                  const std::vector<const FailureRecord*>& thrown);

}  // namespace autoexp::recorder::internal
