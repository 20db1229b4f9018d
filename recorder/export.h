// Exporters of one episodic memory: KnowRob OWL (as the thesis's cram_log.owl), Graphviz
// DOT (thesis Figure 5.2), the thesis's tf.json and logged_designators.json, and ARFF
// data sets (Weka) of task instances.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "recorder/episode_data.h"
#include "recorder/query.h"

namespace autoexp::recorder {

/// KnowRob OWL/RDF-XML in the format of the original SEMREC exporter (see README):
/// contexts as NamedIndividuals with taskContext, taskSuccess, start/endTime, subAction,
/// next/previousAction, parameters (listed in annotatedParameterType), designators,
/// failures (eventFailure, caughtFailure) and metadata on the RobotExperiment. Every
/// string is XML-escaped; strings that XML cannot carry (invalid UTF-8, control bytes) are
/// written as xsd:base64Binary. Deterministic: the same memory gives the same bytes.
std::string export_owl(const EpisodeData& data);

/// A Graphviz digraph: one record node per context (task type, times, duration,
/// parameters) filled green on success, red on failure, grey while open; edges parent ->
/// child in order; failure nodes linked to the context that threw and the contexts that
/// caught or rethrew them; image and object notes. Renders with `dot -Tsvg`.
std::string export_dot(const EpisodeData& data);

/// tf.json: a JSON array of the stored transforms as the thesis's mongodb export,
/// {"header": {"frame_id", "stamp": {"date": ms}}, "child_frame_id", "transform":
/// {"translation": {x,y,z}, "rotation": {x,y,z,w}}}; "date" is simulated time in ms.
std::string export_tf_json(const EpisodeData& data);

/// logged_designators.json: a JSON array, one object per designator: {"_id", "type",
/// "stamp": {"date": ms}, "designator": body, "uses": [{"context", "task", "purpose"}],
/// "equated_to": [ids]}.
std::string export_designators_json(const EpisodeData& data);

/// An ARFF relation of `instances` (one task type): one attribute per active parameter
/// name (own and inherited, shadowed as in active_parameters; numbers NUMERIC, bools and
/// texts NOMINAL, poses as NAME_x ... NAME_qw NUMERIC plus NAME_frame), then the class
/// attribute "outcome" (NOMINAL). Missing values are "?". Weka reads it.
std::string export_arff(const std::vector<TaskInstance>& instances, const std::string& relation);

/// Writes `text` to `file` (via a temporary file and rename); throws RecorderError.
void write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace autoexp::recorder
