// `autoexp replay`: re-runs an archived episode with its stored seed, variance, model
// version (AUTOEXP_MODELS = that version's directory in model_versions) and the campaign's own
// experiment description (workers, checklists), then compares the new memory with the archived one
// field by field (simulated times, parameters, failures, objects, transforms, metadata; wall-clock
// times are ignored) and reports the first divergence. `--sample K` does this for K randomly chosen
// episodes: the determinism audit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experimenter/ask_archive.h"
#include "recorder/episode_data.h"

namespace CLI {
class App;
}

namespace autoexp::experimenter {

/// Where two memories first differ.
struct Divergence {
  std::string path;   ///< task path ("set-table/fetch-and-place#2/pick-up"), or the part
                      ///< of the memory ("metadata", "transforms", "episode")
  std::string field;  ///< e.g. "parameter arm", "failure_class", "context count"
  std::string old_value, new_value;  ///< "<absent>" when one side lacks it
};

/// Compares two memories; nullopt when identical (ignoring wall-clock times, source keys,
/// origin and OWL individual names). Contexts are compared in begin order, each with its
/// parameters, failures, failure handling, objects, designator uses and images, so the
/// first divergence reported is the earliest task that differs; then episode fields,
/// metadata, designators and transforms.
std::optional<Divergence> compare_memories(const recorder::EpisodeData& archived,
                                           const recorder::EpisodeData& replayed);

/// Settings of a replay.
struct ReplayOptions {
  /// Directory of the replay's episode (created; must not hold an earlier replay). Empty:
  /// a fresh directory under the system temp dir.
  std::filesystem::path out;
  /// Prepended to the workers' PATH (autoexp's own bin dir, as `autoexp run` does).
  std::vector<std::string> extra_path;
  double grace_period_s = 5;
  /// `--frames DIR`: created (must be absent or empty) and given to the workers as
  /// AUTOEXP_FRAMES_DIR, where a worker that renders (head or free camera, offscreen) writes
  /// PNG frames of the replay for a person to watch. Empty: the variable is not set. The
  /// variable goes through this process's environment, so replays with frames must not run
  /// concurrently in one process.
  std::filesystem::path frames;
};

/// The result of replaying one episode.
struct ReplayResult {
  std::int64_t episode_id = 0;
  std::string run_status;  ///< of the replay
  bool identical = false;
  std::optional<Divergence> divergence;
  std::filesystem::path episode_dir;  ///< where the replay ran (episode.db, logs)
  std::int64_t contexts = 0;          ///< contexts compared
  std::filesystem::path frames_dir;   ///< ReplayOptions::frames (empty: none asked for)
  std::int64_t frame_count = 0;       ///< *.png files the workers wrote there
};

/// Replays episode `episode_id` (episodes.id) of `archive`. AskError when the episode has
/// no memory, its campaign's description no longer parses, or `out` is not empty.
ReplayResult replay_episode(const AskArchive& archive, std::int64_t episode_id,
                            const ReplayOptions& options);

/// K episodes (with memories, final status) chosen with learners' seeded Rng; all of them
/// when k >= their number. Sorted by id.
std::vector<std::int64_t> sample_episodes(const AskArchive& archive,
                                          std::optional<std::int64_t> campaign, int k,
                                          std::uint64_t seed);

/// The result as one line: "episode 7: identical (84 tasks)" or "episode 7: differs at
/// PATH: FIELD: old X, new Y".
std::string format_replay(const ReplayResult& result);
/// The result as JSON.
nlohmann::json replay_to_json(const ReplayResult& result);

/// Registers `autoexp replay --archive A (--episode ID | --sample K) [--out DIR]
/// [--frames DIR] [--json]`; exits 1 when an episode differs.
void add_replay_command(CLI::App& app);

}  // namespace autoexp::experimenter
