// The shared part of the campaign backends: directories, requests, the retry rule.
#include "experimenter/internal/campaign_context.h"

#include <cstdio>

#include <spdlog/sinks/basic_file_sink.h>

namespace autoexp::experimenter::internal {

CampaignContext::CampaignContext(const Experiment& experiment, const RunOptions& options,
                                 Archive& archive_, CampaignRecord campaign_, RunSummary& summary_)
    : ex(experiment),
      o(options),
      archive(archive_),
      campaign(std::move(campaign_)),
      summary(summary_),
      jobs(options.jobs.value_or(experiment.campaign.jobs)),
      retries(options.retries.value_or(experiment.campaign.retries)),
      progress(campaign.episodes_planned, archive_.status(campaign.id), options.interactive),
      schedule(experiment, archive_, campaign.id, summary_.archive, options.autoexp_program) {
  const auto dir = std::filesystem::absolute(summary.archive).parent_path() /
                   ("campaign-" + std::to_string(campaign.id));
  std::filesystem::create_directories(dir);
  auto sink =
      std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "supervisor.log").string());
  log = std::make_shared<spdlog::logger>("campaign-" + std::to_string(campaign.id), sink);
  log->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  log->flush_on(spdlog::level::info);
  log->info("campaign {} '{}' {} with {} jobs, {} retries; archive {}", campaign.id, campaign.name,
            summary.resumed ? "resumed" : "started", jobs, retries, summary.archive.string());
}

void CampaignContext::assign_models(EpisodeRecord& e) const {
  e.model_version = schedule.models_for(e.index).version;
}

bool CampaignContext::build_models_if_due(std::int64_t next_index) {
  const bool nightly = schedule.nightly_due(std::time(nullptr));
  if (!nightly && !schedule.needs_build_before(next_index)) return false;
  if (o.progress) o.progress("learning models before episode " + std::to_string(next_index));
  log->info("learning models for episodes from {} on", next_index);
  const auto built = schedule.build(next_index, next_index, nightly, o.stop);
  if (built) log->info("models {}: {} ({})", built->version, built->status, built->detail);
  if (built && o.progress)
    o.progress("models " + built->version + ": " + built->status +
               (built->status == "built" ? "" : " (" + built->detail + "); previous models stay"));
  return true;
}

std::filesystem::path CampaignContext::episode_dir(std::int64_t index, int attempt) const {
  char name[64];
  std::snprintf(name, sizeof name, "episode-%06lld.a%d", static_cast<long long>(index), attempt);
  return std::filesystem::absolute(summary.archive).parent_path() /
         ("campaign-" + std::to_string(campaign.id)) / name;
}

EpisodeRequest CampaignContext::request_for(const EpisodeRecord& e,
                                            const std::filesystem::path& dir) const {
  EpisodeRequest request;
  request.experiment = &ex;
  request.campaign_id = campaign.id;
  request.episode_index = e.index;
  request.seed = e.seed;
  request.variance = e.variance;
  request.models = schedule.models_for(e.index).directory.string();
  request.episode_dir = dir;
  request.command_dir = ex.file.parent_path();
  request.extra_path = o.extra_path;
  request.grace_period_s = o.grace_period_s.value_or(ex.campaign.grace_period_s);
  request.cleaner_timeout_s = ex.campaign.cleaner_timeout_s;
  request.tail_lines = ex.campaign.output_tail_lines;
  return request;
}

bool CampaignContext::conclude(EpisodeRecord& e, std::int64_t attempt_id,
                               const std::filesystem::path& dir, const EpisodeResult& result) {
  bool final = result.status != RunStatus::kInterrupted;
  if (final && is_infrastructure_failure(result.status) && e.infrastructure_failures < retries) {
    final = false;  // re-run with the same seed and variance
    ++e.infrastructure_failures;
  }
  archive.finish_attempt(e, attempt_id, result, final, dir / "episode.db", o.ingest);
  log->info("episode {} (attempt row {}): {}{}{}{} ({:.1f} s, models '{}')", e.index, attempt_id,
            to_string(result.status), final ? "" : " (will re-run)",
            result.failure_worker.empty() ? "" : " in " + result.failure_worker,
            result.failure_detail.empty() ? "" : ": " + result.failure_detail,
            result.ended_at - result.started_at, e.model_version);
  if (!result.cleaners_ok) log->warn("cleaner failed: {}", result.cleaner_failure);
  std::lock_guard lock(mutex);
  progress.attempt_finished(result, final);
  if (result.cleaners_ok) {
    consecutive_cleaner_failures = 0;
  } else if (++consecutive_cleaner_failures >= ex.campaign.max_cleaner_failures) {
    summary.stopped_by_cleaners = true;
    summary.stop_reason = std::to_string(consecutive_cleaner_failures) +
                          " consecutive cleaner failures (last: " + result.cleaner_failure +
                          "); stopping rather than running on a dirty environment";
    stop_pool = true;
  }
  return final;
}

}  // namespace autoexp::experimenter::internal
