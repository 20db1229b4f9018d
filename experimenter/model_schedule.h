// The learning schedule of a campaign (DESIGN.md "The learning loop"): which model version
// each episode runs with, and the learner runs between batches and at night. The learner is
// a job of its own (a child process); a failed run leaves the previous models in use.
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experimenter/archive.h"
#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// The models an episode runs with: empty before the first successful build.
struct ModelChoice {
  std::string version;              ///< e.g. "v2"; recorded with the episode
  std::filesystem::path directory;  ///< AUTOEXP_MODELS
};

class ModelSchedule {
 public:
  ModelSchedule(const Experiment& experiment, Archive& archive, std::int64_t campaign_id,
                std::filesystem::path archive_path, std::filesystem::path autoexp_program);

  /// Batch of an episode index: index / batch-episodes (0 without batches).
  int batch_of(std::int64_t index) const;
  /// True when models for the batch of `index` must be built before it may start (all
  /// episodes before that batch must be final first).
  bool needs_build_before(std::int64_t index) const;
  /// True when the nightly rebuild time has passed today and tonight's build is not done.
  bool nightly_due(std::time_t now) const;
  /// Runs the learner on the episodes with index < `until` for the batch of `next_index`
  /// (`nightly` names it "nightly-YYYYMMDD" instead of "v<batch>") and records the result.
  /// When `stop` is set meanwhile, the learner is killed and nothing is recorded (nullopt).
  std::optional<ModelVersion> build(std::int64_t next_index, std::int64_t until, bool nightly,
                                    const std::atomic<bool>* stop = nullptr, std::time_t now = 0);
  /// The newest built models usable by the batch of `index`.
  ModelChoice models_for(std::int64_t index) const;

 private:
  std::vector<std::string> learner_argv(const std::filesystem::path& out, std::int64_t until) const;

  const Experiment& ex_;
  Archive& archive_;
  std::int64_t campaign_id_;
  std::filesystem::path archive_path_, program_, models_dir_;
  std::vector<ModelVersion> versions_;  // mirror of the archive's rows for this campaign
};

/// Expands {archive} {out} {campaign} {until} {autoexp} in a learner command.
std::vector<std::string> expand_learner_command(const std::vector<std::string>& command,
                                                const std::map<std::string, std::string>& values);

}  // namespace autoexp::experimenter
