// Import of real SEMREC/KnowRob memories (e.g. the thesis's cram_log.owl) and of this
// project's own OWL exports into episodic memories.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "recorder/episode_data.h"

namespace autoexp::recorder {

/// Reads every knowrob:RobotExperiment in OWL text into one memory each (document order):
/// the task tree reachable through subAction, with types, times, success, parameters
/// (every property named in annotatedParameterType), designators, objects, images,
/// failures with the contexts that caught or rethrew them, and the experiment's literal
/// properties as metadata. `file` names the source in messages and in source_key
/// ("owl:FILE#EXPERIMENT"). Throws RecorderError("FILE: line L, column C: ...") for
/// malformed XML, unknown properties, dangling references, inconsistent next/previous
/// links and any other structure the format does not allow.
std::vector<EpisodeData> parse_owl(std::string text, const std::string& file);

/// parse_owl on the contents of `file`.
std::vector<EpisodeData> read_owl(const std::filesystem::path& file);

/// What import_owl did with one experiment.
struct OwlImportResult {
  std::int64_t em_episode_id = 0;
  std::string source_key;
  bool already_present = false;  // imported before: nothing changed
  std::int64_t task_count = 0;
  std::int64_t failure_count = 0;
};

/// Reads `file` completely, then stores each experiment not yet present (by source_key,
/// "owl:<absolute path>#<experiment individual>") into `archive` inside one SAVEPOINT:
/// all experiments or none. Creates the EM tables if needed.
std::vector<OwlImportResult> import_owl(sqlite3* archive, const std::filesystem::path& file);

}  // namespace autoexp::recorder
