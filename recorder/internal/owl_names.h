// Naming rules of the KnowRob OWL format: property and class names made safe as XML names
// (and back), time-point names, and the individual names an episode's rows get on export.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "recorder/episode_data.h"

namespace autoexp::recorder::internal {

/// `name` as an XML NCName part: bytes outside [A-Za-z0-9._-], a '_' followed by 'x', and a
/// leading digit, '.' or '-' become "_xHH_" (HH = the byte in upper-case hex). Names made of
/// safe bytes (CALLPATTERN, _time_created, parameter-OBJECT) stay as they are.
std::string encode_name(std::string_view name);
/// Inverse of encode_name (decodes every "_xHH_").
std::string decode_name(std::string_view encoded);

/// Time in seconds as the text of a time-point name: shortest fixed notation that reads
/// back exactly, with at least three decimals ("1442310939.591", "12.500").
std::string format_time(double seconds);
/// "timepoint_" + format_time.
std::string timepoint_name(double seconds);
/// The seconds of a "timepoint_<number>" name; nullopt for anything else.
std::optional<double> parse_timepoint_name(std::string_view name);

/// The OWL property (local name, encoded) of a parameter: argument NAME -> parameter-NAME,
/// result NAME -> result-NAME, rtp NAME -> rtp-NAME, annotation NAME -> NAME (a leading
/// byte escaped when NAME itself begins with one of those prefixes).
std::string parameter_property(ParameterKind kind, std::string_view name);
/// Inverse of parameter_property on a decoded-or-not local name.
std::pair<ParameterKind, std::string> parse_parameter_property(std::string_view local_name);

/// Individual names of one episode's rows: the stored `individual` when there is one, else
/// a name derived from the row's id and an 8-hex-digit tag hashed from the task tree, so
/// that identical recordings get identical names.
class IndividualNames {
 public:
  explicit IndividualNames(const EpisodeData& data);
  const std::string& context(std::int64_t id) const;
  const std::string& failure(std::int64_t id) const;
  const std::string& designator(std::int64_t id) const;
  const std::string& object(std::int64_t seq) const;
  const std::string& image(std::int64_t seq) const;
  const std::string& experiment() const { return experiment_; }
  const std::string& annotation_information() const { return annotation_information_; }

 private:
  std::vector<std::string> contexts_, failures_, designators_, objects_, images_;
  std::vector<std::int64_t> failure_ids_, designator_ids_, object_seqs_, image_seqs_;
  std::string experiment_, annotation_information_;
};

}  // namespace autoexp::recorder::internal
