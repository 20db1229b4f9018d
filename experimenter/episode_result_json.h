// EpisodeResult as JSON: how a Slurm array task hands an episode's result to the supervisor
// through the shared campaign directory.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "experimenter/episode_runner.h"

namespace autoexp::experimenter {

nlohmann::json to_json(const EpisodeResult& result);
/// Throws std::runtime_error naming the field when `j` is not a result.
EpisodeResult episode_result_from_json(const nlohmann::json& j);
/// Parses a run status name; throws std::runtime_error for an unknown one.
RunStatus run_status_from_string(const std::string& name);

/// Writes `j` to `path` atomically (temporary file, fsync, rename), so that a reader never
/// sees half a file.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j);

}  // namespace autoexp::experimenter
