// One table-setting episode end to end, as the tablesetter worker runs it: the problem and
// kitchen of the seed and task variance, the MuJoCo world, the process modules, perception,
// the decision sources (with the experience models of --models), the recorder writing
// episode.db, set-table, and the episode's evaluation (the table counts as set when every
// required object rests upright in its seat region). Deterministic: the same seed, variance
// and models give the same task tree.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/plans/robot.h"
#include "scenario/world/scene.h"
#include "scenario/world/task_sampler.h"

namespace autoexp::scenario::plans {

/// Inputs of an episode.
struct EpisodeOptions {
  std::uint64_t seed = 1;
  /// The task variance (JSON object; empty = sample the problem from the seed).
  nlohmann::json variance = nlohmann::json::object();
  /// Experience models directory (empty = none: batch-0 heuristics).
  std::filesystem::path models;
  /// Where episode.db (and failure_taxonomy.json) go; created if missing.
  std::filesystem::path out = ".";
  /// Knowledge directory (empty = the repository's scenario/knowledge).
  std::filesystem::path knowledge;
  /// Also write the thesis's export files (episode.owl, episode.dot, ...) into `out`.
  bool export_files = false;
  /// Called with each checklist line ("world ready", "running"); the caller prints it.
  std::function<void(const std::string&)> progress;
  /// Task description details per object type, merged into each task's object designator
  /// (e.g. {"cup": {"base-pose": {"x": 0.5, "y": 1.3}}}).
  nlohmann::json object_properties = nlohmann::json::object();
  /// Extra with_context constraints around set-table (e.g. {"search-locations": [...]}).
  nlohmann::json context = nlohmann::json::object();
  /// Plan settings.
  PlanConfig plan;
  /// Embodiment settings (tests make every put-down count as failed, say).
  ProcessConfig process;
  /// Called once per simulation step after the world stepped (tests inject world events).
  std::function<void(World&)> on_step;
  /// Small scenes for tests: this kitchen instead of the sampled one, and/or these tasks
  /// instead of the problem's.
  std::optional<SceneSpec> scene;
  std::optional<std::vector<Task>> tasks;
};

/// What happened.
struct EpisodeResult {
  std::string outcome;     ///< "success" or "failed: <class of the first unplaced task>"
  nlohmann::json problem;  ///< attendants, day, meal, table
  nlohmann::json tasks;    ///< per task: object-type, placed, object, failure, in-region
  int tasks_total = 0;
  int tasks_placed = 0;                      ///< tasks whose object rests upright in its region
  double simulated_time = 0;                 ///< s
  double wall_time = 0;                      ///< s (measured, never decided on)
  std::map<std::string, int> failures;       ///< thrown failures by class
  std::vector<std::string> open_containers;  ///< containers open at the end (ground truth)
  std::filesystem::path episode_db;
};

/// Bad episode input (variance, models, knowledge), naming the field.
class EpisodeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs one episode. Throws EpisodeInputError for bad input; robot failures are in the
/// result, never thrown.
EpisodeResult run_episode(const EpisodeOptions& options);

}  // namespace autoexp::scenario::plans
