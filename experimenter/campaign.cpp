// Campaign creation, resume and the local pool of episode runners.
#include "experimenter/campaign.h"

#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <thread>

#include "experimenter/progress.h"
#include "experimenter/signals.h"
#include "experimenter/variance.h"
#include "experimenter/worker_process.h"
#include "learners/random.h"

namespace autoexp::experimenter {

namespace fs = std::filesystem;

namespace {

// Everything that decides which episodes a campaign holds (besides the description).
nlohmann::json identity_settings(int episodes, std::uint64_t seed, const RunOptions& o) {
  return {{"episodes", episodes},
          {"seed", std::to_string(seed)},
          {"no_variance", o.no_variance},
          {"overrides", o.overrides}};
}

std::string short_sha(const std::string& sha) { return sha.substr(0, 12); }

// Compares a stored campaign with this run; empty when it may be resumed.
std::string resume_conflict(const CampaignRecord& c, const Experiment& ex, const RunOptions& o,
                            const std::string& sha) {
  if (c.experiment_sha256 != sha)
    return "it was started from a different experiment description (sha256 " +
           short_sha(c.experiment_sha256) + "…, now " + short_sha(sha) + "…)";
  const auto& s = c.settings;
  if (s.value("no_variance", false) != o.no_variance) return "--no-variance differs";
  if (s.value("overrides", nlohmann::json::object()) != nlohmann::json(o.overrides))
    return "the --set overrides differ (stored: " + s["overrides"].dump() + ")";
  const std::optional<std::uint64_t> seed = o.seed ? o.seed : ex.campaign.seed;
  if (seed && std::to_string(*seed) != s.value("seed", ""))
    return "the seed differs (stored: " + s.value("seed", std::string("?")) + ")";
  if (o.episodes && *o.episodes != s.value("episodes", 0))
    return "the episode count differs (stored: " + std::to_string(s.value("episodes", 0)) + ")";
  return {};
}

fs::path episode_dir(const fs::path& archive, std::int64_t campaign_id, std::int64_t index,
                     int attempt) {
  char name[64];
  std::snprintf(name, sizeof name, "episode-%06lld.a%d", static_cast<long long>(index), attempt);
  return archive.parent_path() / ("campaign-" + std::to_string(campaign_id)) / name;
}

// Kills what a killed supervisor left behind, before its episodes run again.
void kill_stale_groups(const std::vector<int>& groups) {
  for (int pgid : groups)
    if (process_group_alive(pgid)) ::kill(-pgid, SIGKILL);
}

}  // namespace

fs::path archive_path(const Experiment& ex, const RunOptions& o) {
  if (o.archive) return *o.archive;
  if (!ex.campaign.archive.empty()) return ex.campaign.archive;
  return fs::path("runs") / ex.file.stem() / "archive.db";
}

RunSummary run_campaign(const Experiment& ex, const RunOptions& o) {
  validate_overrides(ex.variances, o.overrides);
  RunSummary summary;
  summary.archive = archive_path(ex, o);
  Archive archive(summary.archive);
  const std::string name = ex.file.stem().string();
  const int jobs = o.jobs.value_or(ex.campaign.jobs);
  const int retries = o.retries.value_or(ex.campaign.retries);
  const int episodes = o.episodes.value_or(ex.campaign.episodes);
  if (jobs < 1 || episodes < 1 || retries < 0)
    throw std::invalid_argument("--jobs and --episodes must be >= 1, --retries >= 0");

  // Resume the latest unfinished campaign of this experiment, or create a new one.
  const Provenance provenance = collect_provenance(ex.file, ex.text);
  std::optional<CampaignRecord> campaign = archive.latest_campaign(name);
  if (campaign && !o.new_campaign) {
    const std::string conflict = resume_conflict(*campaign, ex, o, provenance.experiment_sha256);
    if (campaign->state != "finished" && !conflict.empty())
      throw CampaignConflict(summary.archive.string() + ": campaign " +
                             std::to_string(campaign->id) + " of '" + name +
                             "' is unfinished and cannot be resumed: " + conflict +
                             "; run with --new-campaign to start a new campaign");
    if (campaign->state == "finished" && conflict.empty()) {
      summary.campaign_id = campaign->id;
      summary.already_finished = true;
      summary.status = archive.status(campaign->id);
      return summary;
    }
    if (!conflict.empty()) campaign.reset();  // finished, and this is a different run
  } else if (o.new_campaign) {
    campaign.reset();
  }
  if (campaign) {
    summary.resumed = true;
  } else {
    CampaignRecord c;
    c.name = name;
    c.experiment_file = ex.file.string();
    c.experiment_text = ex.text;
    c.experiment_sha256 = provenance.experiment_sha256;
    if (o.seed)
      c.seed = *o.seed;
    else if (ex.campaign.seed)
      c.seed = *ex.campaign.seed;
    else
      c.seed = (static_cast<std::uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}();
    c.episodes_planned = episodes;
    c.settings = identity_settings(episodes, c.seed, o);
    // Every episode is planned (seed + variance) before any worker starts.
    std::vector<EpisodeRecord> planned;
    VarianceOptions vo{o.no_variance, o.overrides};
    for (int i = 0; i < episodes; ++i) {
      EpisodeRecord e;
      e.index = i;
      e.seed = episode_seed(c.seed, static_cast<std::uint64_t>(i));
      e.variance = sample_variance(ex.variances, e.seed, vo);
      planned.push_back(std::move(e));
    }
    c.id = archive.create_campaign(c, provenance, planned);
    campaign = c;
  }
  summary.campaign_id = campaign->id;
  archive.set_campaign_state(campaign->id, "running");
  kill_stale_groups(archive.recover_interrupted(campaign->id));

  // The pool: `jobs` threads take episodes in index order.
  std::deque<EpisodeRecord> queue;
  for (auto& e : archive.unfinished_episodes(campaign->id)) queue.push_back(std::move(e));
  std::mutex mutex;
  std::condition_variable changed;
  int running_threads = 0;
  int consecutive_cleaner_failures = 0;
  std::atomic<bool> stop_pool{false};
  const auto should_stop = [&] { return stop_pool.load() || (o.stop && o.stop->load()); };
  // One flag for the runners: set by a signal or by the cleaner rule.
  std::atomic<bool> runner_stop{false};
  Progress progress(campaign->episodes_planned, archive.status(campaign->id), o.interactive);

  const auto run_one = [&](EpisodeRecord e) {
    int attempt = e.attempts;
    for (;;) {
      ++attempt;
      const fs::path dir = episode_dir(summary.archive, campaign->id, e.index, attempt);
      std::error_code ec;
      fs::remove_all(dir, ec);  // fresh and empty, whatever an earlier run left
      const std::int64_t attempt_id = archive.begin_attempt(e, attempt, dir);
      EpisodeRequest request;
      request.experiment = &ex;
      request.campaign_id = campaign->id;
      request.episode_index = e.index;
      request.seed = e.seed;
      request.variance = e.variance;
      request.models = e.model_version;
      request.episode_dir = dir;
      request.command_dir = ex.file.parent_path();
      request.extra_path = o.extra_path;
      request.grace_period_s = o.grace_period_s.value_or(ex.campaign.grace_period_s);
      request.cleaner_timeout_s = ex.campaign.cleaner_timeout_s;
      request.tail_lines = ex.campaign.output_tail_lines;
      request.stop = &runner_stop;
      std::vector<int> live;
      request.on_process_groups = [&](const std::vector<int>& groups) {
        for (int g : live) unregister_process_group(g);
        for (int g : groups) register_process_group(g);
        live = groups;
        archive.set_process_groups(attempt_id, groups);
      };
      const EpisodeResult result = run_episode(request);
      for (int g : live) unregister_process_group(g);

      bool final = result.status != RunStatus::kInterrupted;
      if (final && is_infrastructure_failure(result.status) &&
          e.infrastructure_failures < retries) {
        final = false;  // retried with the same seed and variance
        ++e.infrastructure_failures;
      }
      archive.finish_attempt(e, attempt_id, result, final, dir / "episode.db", o.ingest);
      {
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
      }
      changed.notify_all();
      if (final || result.status == RunStatus::kInterrupted || should_stop()) return;
    }
  };

  std::vector<std::thread> threads;
  std::exception_ptr fatal;  // an I/O error in a runner stops the campaign and is rethrown
  for (int j = 0; j < jobs; ++j) {
    threads.emplace_back([&] {
      for (;;) {
        EpisodeRecord e;
        {
          std::lock_guard lock(mutex);
          if (queue.empty() || should_stop()) break;
          e = std::move(queue.front());
          queue.pop_front();
          ++summary.episodes_run;
        }
        try {
          run_one(std::move(e));
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!fatal) fatal = std::current_exception();
          stop_pool = true;
          break;
        }
      }
      std::lock_guard lock(mutex);
      --running_threads;
      changed.notify_all();
    });
    std::lock_guard lock(mutex);
    ++running_threads;
  }

  // The main thread watches for stop requests and reports progress.
  {
    std::unique_lock lock(mutex);
    while (running_threads > 0) {
      changed.wait_for(lock, std::chrono::milliseconds(200));
      if (should_stop()) runner_stop = true;
      if (o.progress) {
        if (auto line = progress.line_due()) o.progress(*line);
      }
    }
  }
  for (auto& t : threads) t.join();
  if (fatal) {
    archive.set_campaign_state(campaign->id, "stopped");
    std::rethrow_exception(fatal);
  }

  summary.interrupted = o.stop && o.stop->load();
  summary.status = archive.status(campaign->id);
  const auto& counts = summary.status.by_status;
  const int unfinished =
      count_of(counts, "planned") + count_of(counts, "running") + count_of(counts, "interrupted");
  archive.set_campaign_state(campaign->id, unfinished == 0 ? "finished" : "stopped");
  summary.status.campaign.state = unfinished == 0 ? "finished" : "stopped";
  if (o.progress) o.progress(progress.final_line());
  return summary;
}

}  // namespace autoexp::experimenter
