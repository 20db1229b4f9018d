// What the campaign's backends (local pool, Slurm) share once a campaign is prepared: the
// archive, settings, progress, and the one rule for concluding an attempt.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>

#include <spdlog/logger.h>

#include "experimenter/archive.h"
#include "experimenter/campaign.h"
#include "experimenter/model_schedule.h"
#include "experimenter/progress.h"

namespace autoexp::experimenter::internal {

struct CampaignContext {
  CampaignContext(const Experiment& experiment, const RunOptions& options, Archive& archive,
                  CampaignRecord campaign, RunSummary& summary);

  const Experiment& ex;
  const RunOptions& o;
  Archive& archive;
  const CampaignRecord campaign;
  RunSummary& summary;
  const int jobs;
  const int retries;

  std::mutex mutex;  // guards progress, the cleaner counter and summary
  Progress progress;
  ModelSchedule schedule;               // model versions per batch; learner runs
  std::shared_ptr<spdlog::logger> log;  // campaign-<id>/supervisor.log: every decision
  int consecutive_cleaner_failures = 0;
  std::atomic<bool> stop_pool{false};  // set by the cleaner rule or a fatal error

  /// A signal asked to stop, or the campaign stopped itself.
  bool should_stop() const { return stop_pool.load() || (o.stop && o.stop->load()); }
  /// runs/<name>/campaign-<id>/episode-<index>.a<attempt>
  std::filesystem::path episode_dir(std::int64_t index, int attempt) const;
  /// Sets the episode's model version from the schedule (recorded by begin_attempt).
  void assign_models(EpisodeRecord& e) const;
  /// Builds the models the episode at the front of the queue needs, if any is due (new
  /// batch or nightly time). All episodes before it must be final. Returns true if a
  /// learner ran.
  bool build_models_if_due(std::int64_t next_index);
  /// The request for one attempt of `e` (everything but stop and process-group callbacks).
  EpisodeRequest request_for(const EpisodeRecord& e, const std::filesystem::path& dir) const;
  /// Applies the retry rule (infrastructure failures re-run with the same seed up to
  /// `retries` times), stores the attempt (ingesting episode.db when final), counts it for
  /// progress and the cleaner rule. Returns true when the episode is final.
  bool conclude(EpisodeRecord& e, std::int64_t attempt_id, const std::filesystem::path& dir,
                const EpisodeResult& result);
};

/// Runs the unfinished episodes with `jobs` local runner threads.
void run_local_pool(CampaignContext& ctx);
/// Runs the unfinished episodes as Slurm job arrays (slurm_backend.cpp).
void run_slurm(CampaignContext& ctx);
/// Cancels every Slurm job of a campaign and leaves a marker so that the supervisor counts
/// the cancelled episodes as interrupted (they re-run when the campaign is resumed).
void cancel_slurm_jobs(Archive& archive, std::int64_t campaign_id,
                       const std::filesystem::path& archive_path);

}  // namespace autoexp::experimenter::internal
