// One episode: the description's workers started in order and watched (checklists,
// quit hooks, timeouts, crashes), torn down by process group, then the cleaners.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// The run status of an episode attempt (DESIGN.md "Episode outcome").
enum class RunStatus { kCompleted, kTimeout, kQuithook, kCrashed, kSetupFailed, kInterrupted };

/// "completed", "timeout", "quithook", "crashed", "setup-failed", "interrupted".
const char* to_string(RunStatus status);

/// True for the statuses a retry may cure (timeout, crashed, setup-failed).
bool is_infrastructure_failure(RunStatus status);

/// What happened to one worker or cleaner process.
struct WorkerResult {
  std::string role;  ///< "worker" or "cleaner"
  int position = 0;  ///< index in the description
  std::string command;
  std::vector<std::string> argv;  ///< arguments as passed (variance JSON included)
  /// completed | timeout | quithook | crashed | setup-failed | not-started | stopped
  std::string status = "not-started";
  std::optional<int> exit_code, signal;
  std::vector<std::pair<std::string, double>> checklist_times;  ///< item, s after start
  std::vector<std::string> missing;                             ///< checklist items never seen
  std::string quithook;                 ///< name of the quit hook that fired, if any
  double started_at = 0, ended_at = 0;  ///< wall clock, s since epoch
};

/// Everything one attempt needs. The environment of DESIGN.md is built from these fields.
struct EpisodeRequest {
  const Experiment* experiment = nullptr;
  std::int64_t campaign_id = 0;
  std::int64_t episode_index = 0;
  std::uint64_t seed = 0;
  nlohmann::json variance = nlohmann::json::object();
  std::string models;                   ///< AUTOEXP_MODELS: model directory, "" before any
  std::filesystem::path episode_dir;    ///< fresh, empty; created by the runner
  std::filesystem::path command_dir;    ///< directory for relative commands (experiment dir)
  std::vector<std::string> extra_path;  ///< prepended to PATH (e.g. autoexp's own bin dir)
  double grace_period_s = 5;
  double cleaner_timeout_s = 300;
  int tail_lines = 250;
  const std::atomic<bool>* stop = nullptr;  ///< set → tear down, status interrupted
  /// Called whenever the set of live process groups changes (persisted for resume).
  std::function<void(const std::vector<int>&)> on_process_groups;
};

/// The outcome of one attempt.
struct EpisodeResult {
  RunStatus status = RunStatus::kCompleted;
  std::string failure_worker;         ///< e.g. "worker 2 (tablesetter)"
  std::string failure_detail;         ///< e.g. "checklist item 'done' missing after 30 s timeout"
  std::vector<WorkerResult> workers;  ///< workers then cleaners, in order
  bool cleaners_ok = true;
  std::string cleaner_failure;          ///< first cleaner problem, if any
  std::deque<std::string> tail;         ///< last output lines ("[worker 1 out] ...")
  double started_at = 0, ended_at = 0;  ///< wall clock, s since epoch
};

/// Runs one attempt to its end: workers in order (each waits for the previous one's
/// checklist), quit hooks checked on every line of every running worker, then teardown
/// (SIGTERM to every group, SIGKILL after the grace period; no process of the episode
/// survives) and the cleaners in order. Never throws for worker behaviour; I/O errors on
/// the episode directory throw std::runtime_error.
EpisodeResult run_episode(const EpisodeRequest& request);

/// The environment of every worker and cleaner: the supervisor's own plus AUTOEXP_*.
std::map<std::string, std::string> episode_environment(const EpisodeRequest& request);

/// Wall clock now, seconds since the Unix epoch.
double wall_now();

}  // namespace autoexp::experimenter
