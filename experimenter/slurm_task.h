// The Slurm backend's compute-node side: what one job-array submission holds (the
// manifest) and the `autoexp slurm-task` run of one array task's episodes.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "experimenter/archive.h"

namespace autoexp::experimenter {

/// Everything the array tasks of one submission need, written by the supervisor as JSON.
struct SlurmManifest {
  struct Episode {
    EpisodeRecord record;
    std::int64_t attempt_id = 0;
    int attempt = 0;
    std::filesystem::path dir;
    std::filesystem::path models_dir;  ///< AUTOEXP_MODELS ("" before the first models)
  };
  std::int64_t campaign_id = 0;
  std::filesystem::path experiment_file;
  std::string experiment_text;  ///< parsed again on the node: the exact campaign text
  std::filesystem::path results_dir;
  std::vector<std::string> extra_path;
  double grace_period_s = 5;
  std::vector<std::vector<Episode>> tasks;  ///< per array task index, its episodes in order
};

void write_manifest(const std::filesystem::path& path, const SlurmManifest& manifest);
/// Throws std::runtime_error naming the file and field when it is not a manifest.
SlurmManifest read_manifest(const std::filesystem::path& path);

/// Runs the episodes of array task `task` one after the other with the same episode runner
/// as the local pool, writing results/attempt-<id>.json atomically after each. A result
/// that already exists (a requeued task) is not run again. When `stop` is set (SIGTERM from
/// scancel or the time limit) the running episode is torn down and no result is written for
/// it. Returns the process exit code (0, or 143 when stopped).
int run_slurm_task(const SlurmManifest& manifest, int task, const std::atomic<bool>* stop);

}  // namespace autoexp::experimenter
