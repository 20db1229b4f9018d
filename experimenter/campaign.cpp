// Campaign creation and resume; the backends (local_pool.cpp, slurm_backend.cpp) run it.
#include "experimenter/campaign.h"

#include <cmath>
#include <random>

#include "experimenter/internal/campaign_context.h"
#include "experimenter/progress.h"
#include "experimenter/variance.h"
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
    // Control episodes: the first share of every batch after the first re-runs the seeds
    // and variances of batch 0, so that batches compare on matched tasks.
    const int batch = ex.campaign.learning.batch_episodes;
    const int controls =
        batch > 0 ? static_cast<int>(std::lround(ex.campaign.learning.control_share * batch)) : 0;
    for (int i = 0; i < episodes; ++i) {
      EpisodeRecord e;
      e.index = i;
      const int in_batch = batch > 0 ? i % batch : i;
      if (batch > 0 && i >= batch && in_batch < controls) {
        e.is_control = true;
        e.control_of_index = in_batch;
        e.seed = planned[static_cast<std::size_t>(in_batch)].seed;
        e.variance = planned[static_cast<std::size_t>(in_batch)].variance;
      } else {
        e.seed = episode_seed(c.seed, static_cast<std::uint64_t>(i));
        e.variance = sample_variance(ex.variances, e.seed, vo);
      }
      planned.push_back(std::move(e));
    }
    c.id = archive.create_campaign(c, provenance, planned);
    campaign = c;
  }
  summary.campaign_id = campaign->id;
  archive.set_campaign_state(campaign->id, "running");

  internal::CampaignContext ctx(ex, o, archive, *campaign, summary);
  const std::string backend = o.backend.value_or(ex.campaign.backend);
  try {
    if (backend == "slurm")
      internal::run_slurm(ctx);
    else
      internal::run_local_pool(ctx);
  } catch (...) {
    archive.set_campaign_state(campaign->id, "stopped");
    throw;
  }

  summary.interrupted = o.stop && o.stop->load();
  summary.status = archive.status(campaign->id);
  const auto& counts = summary.status.by_status;
  const int unfinished =
      count_of(counts, "planned") + count_of(counts, "running") + count_of(counts, "interrupted");
  archive.set_campaign_state(campaign->id, unfinished == 0 ? "finished" : "stopped");
  summary.status.campaign.state = unfinished == 0 ? "finished" : "stopped";
  ctx.log->info("{}: {}{}", summary.status.campaign.state, ctx.progress.final_line(),
                summary.stop_reason.empty() ? "" : " (" + summary.stop_reason + ")");
  if (o.progress) o.progress(ctx.progress.final_line());
  return summary;
}

}  // namespace autoexp::experimenter
