// The Slurm backend's supervisor side: unfinished episodes are submitted as job arrays
// (K episodes per array task); array tasks write each episode's result into the campaign
// directory on shared storage; this side (the only archive writer) ingests them, maps Slurm
// states of tasks that ended without results, resubmits retries, and survives its own death:
// a restarted supervisor picks up queued and running tasks and results written meanwhile.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <set>
#include <thread>

#include "experimenter/episode_result_json.h"
#include "experimenter/internal/campaign_context.h"
#include "experimenter/slurm_client.h"
#include "experimenter/slurm_task.h"

namespace autoexp::experimenter::internal {

namespace fs = std::filesystem;

namespace {

fs::path slurm_dir(const CampaignContext& ctx) {
  return fs::absolute(ctx.summary.archive).parent_path() /
         ("campaign-" + std::to_string(ctx.campaign.id)) / "slurm";
}

fs::path cancel_marker(const CampaignContext& ctx) { return slurm_dir(ctx) / "cancelled"; }

fs::path result_file(const CampaignContext& ctx, std::int64_t attempt_id) {
  return slurm_dir(ctx) / "results" / ("attempt-" + std::to_string(attempt_id) + ".json");
}

// "s<submission>:<task>" → (submission, task).
std::pair<std::int64_t, int> parse_backend_job(const std::string& job) {
  const auto colon = job.find(':');
  return {std::stoll(job.substr(1, colon - 1)), std::stoi(job.substr(colon + 1))};
}

// A result for an attempt whose array task ended without writing one.
EpisodeResult result_from_slurm(const std::string& task, const std::string& state) {
  EpisodeResult r;
  r.started_at = r.ended_at = wall_now();
  r.failure_worker = "slurm array task " + task;
  switch (classify_slurm_state(state)) {
    case SlurmState::kTimeout:
      r.status = RunStatus::kTimeout;
      r.failure_detail =
          "array task ended " + state + " (Slurm time limit) before this episode finished";
      break;
    default:
      r.status = RunStatus::kCrashed;
      r.failure_detail = "array task ended " +
                         (state.empty() ? std::string("unknown to Slurm") : state) +
                         " without a result for this episode";
  }
  return r;
}

class SlurmRun {
 public:
  explicit SlurmRun(CampaignContext& ctx) : ctx_(ctx) {}

  void run() {
    ctx_.archive.recover_interrupted(ctx_.campaign.id);  // local leftovers, if any
    fs::create_directories(slurm_dir(ctx_) / "results");
    recover_submissions();
    // `autoexp cancel` left a marker: tasks it cancelled count as interrupted, not failed.
    cancelled_by_us_ = fs::exists(cancel_marker(ctx_));
    const auto poll = std::chrono::duration<double>(ctx_.ex.campaign.slurm.poll_interval_s);
    for (bool first = true;; first = false) {
      if (!first && fs::exists(cancel_marker(ctx_))) {  // cancelled while we run
        cancelled_by_us_ = true;
        // scancel'ed tasks pass through CANCELLING/COMPLETING for a moment: wait (bounded)
        // until Slurm reports them ended, so that none is left "running" in the archive.
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (collect() > 0 && std::chrono::steady_clock::now() < give_up)
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
        ctx_.summary.stop_reason = "cancelled with autoexp cancel";
        return;
      }
      const int running = collect();
      if (first && cancelled_by_us_) {  // this run resumes a cancelled campaign
        std::error_code ec;
        fs::remove(cancel_marker(ctx_), ec);
        cancelled_by_us_ = false;
      }
      if (ctx_.should_stop()) return;  // SIGINT: queued and running tasks keep going
      const int submitted = submit_unfinished();
      if (running == 0 && submitted == 0) return;
      if (ctx_.o.progress)
        if (auto line = ctx_.progress.line_due()) ctx_.o.progress(*line);
      const auto until = std::chrono::steady_clock::now() + poll;
      while (std::chrono::steady_clock::now() < until && !ctx_.should_stop())
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

 private:
  // Job ids of submissions whose sbatch answer a killed supervisor never stored.
  void recover_submissions() {
    for (const auto& s : ctx_.archive.submissions(ctx_.campaign.id)) {
      std::string id = s.job_id;
      if (id.empty()) {
        id = find_job_by_name(s.job_name);
        if (!id.empty()) ctx_.archive.set_submission_job(s.id, id);
      }
      job_ids_[s.id] = id;
    }
  }

  // Ingests results and concludes attempts whose task ended without one. Returns the
  // number of attempts still running.
  int collect() {
    const auto running = ctx_.archive.running_backend_attempts(ctx_.campaign.id);
    std::map<std::int64_t, std::map<int, std::string>> states;  // per submission, per task
    int still_running = 0;
    for (auto attempt : running) {
      const fs::path file = result_file(ctx_, attempt.attempt_id);
      if (fs::exists(file)) {
        conclude(attempt, read_result(file));
        continue;
      }
      const auto [submission, task] = parse_backend_job(attempt.backend_job);
      const std::string& job = job_ids_[submission];
      if (job.empty()) {
        // Never submitted (the supervisor died before sbatch): run it again, no failure.
        EpisodeResult r;
        r.status = RunStatus::kInterrupted;
        r.failure_detail = "not submitted to Slurm";
        r.started_at = r.ended_at = wall_now();
        conclude(attempt, r);
        continue;
      }
      if (!states.count(submission)) states[submission] = array_task_states(job);
      const auto& tasks = states[submission];
      const auto it = tasks.find(task);
      const std::string state = it == tasks.end() ? "" : it->second;
      if (classify_slurm_state(state) == SlurmState::kActive) {
        ++still_running;
        continue;
      }
      // The task ended; its results are written before it exits, so look once more.
      // `autoexp cancel` writes its marker before it calls scancel: a task seen cancelled
      // after the loop last looked for the marker finds it now.
      if (fs::exists(file)) {
        conclude(attempt, read_result(file));
      } else if (cancelled_by_us_ || fs::exists(cancel_marker(ctx_))) {
        EpisodeResult r;
        r.status = RunStatus::kInterrupted;
        r.started_at = r.ended_at = wall_now();
        conclude(attempt, r);
      } else {
        conclude(attempt, result_from_slurm(job + "_" + std::to_string(task), state));
      }
    }
    return still_running;
  }

  EpisodeResult read_result(const fs::path& file) {
    std::ifstream in(file);
    try {
      return episode_result_from_json(nlohmann::json::parse(in));
    } catch (const std::exception& e) {
      EpisodeResult r;
      r.status = RunStatus::kCrashed;
      r.failure_worker = "slurm";
      r.failure_detail = file.string() + ": unreadable result: " + e.what();
      r.started_at = r.ended_at = wall_now();
      return r;
    }
  }

  void conclude(Archive::RunningAttempt& attempt, const EpisodeResult& result) {
    ctx_.conclude(attempt.episode, attempt.attempt_id, attempt.dir, result);
  }

  // Submits every planned or interrupted episode as one job array. Returns how many.
  int submit_unfinished() {
    auto episodes = ctx_.archive.unfinished_episodes(ctx_.campaign.id);
    const bool any_running =
        std::any_of(episodes.begin(), episodes.end(),
                    [](const EpisodeRecord& e) { return e.status == "running"; });
    std::erase_if(episodes, [](const EpisodeRecord& e) { return e.status == "running"; });
    if (episodes.empty()) return 0;
    // One batch at a time: its models are learned once every earlier episode is final.
    const std::int64_t first = episodes.front().index;
    const bool due =
        ctx_.schedule.needs_build_before(first) || ctx_.schedule.nightly_due(std::time(nullptr));
    if (due) {
      if (any_running) return 0;  // wait for the batch in flight
      ctx_.build_models_if_due(first);
      if (ctx_.should_stop()) return 0;
    }
    const int batch = ctx_.schedule.batch_of(first);
    std::erase_if(episodes,
                  [&](const EpisodeRecord& e) { return ctx_.schedule.batch_of(e.index) != batch; });
    const SlurmSettings& cfg = ctx_.ex.campaign.slurm;
    const int per_task = std::max(1, ctx_.o.episodes_per_task.value_or(cfg.episodes_per_task));
    const int tasks = static_cast<int>((episodes.size() + per_task - 1) / per_task);
    const auto dir = slurm_dir(ctx_);

    // Record the submission and its attempts before sbatch, so that a restart finds both.
    const std::int64_t number = static_cast<std::int64_t>(job_ids_.size()) + 1;
    const std::string name =
        "autoexp-c" + std::to_string(ctx_.campaign.id) + "-s" + std::to_string(number);
    const fs::path manifest_path = dir / (name + ".json");
    const std::int64_t submission =
        ctx_.archive.add_submission(ctx_.campaign.id, name, manifest_path, tasks);
    SlurmManifest manifest;
    manifest.campaign_id = ctx_.campaign.id;
    manifest.experiment_file = ctx_.ex.file;
    manifest.experiment_text = ctx_.ex.text;
    manifest.results_dir = dir / "results";
    manifest.extra_path = ctx_.o.extra_path;
    manifest.grace_period_s = ctx_.o.grace_period_s.value_or(ctx_.ex.campaign.grace_period_s);
    manifest.tasks.resize(static_cast<std::size_t>(tasks));
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      EpisodeRecord& e = episodes[i];
      ctx_.assign_models(e);
      const int attempt = e.attempts + 1;
      SlurmManifest::Episode m;
      m.record = e;
      m.models_dir = ctx_.schedule.models_for(e.index).directory;
      m.attempt = attempt;
      m.dir = ctx_.episode_dir(e.index, attempt);
      std::error_code ec;
      fs::remove_all(m.dir, ec);
      m.attempt_id = ctx_.archive.begin_attempt(e, attempt, m.dir);
      const int task = static_cast<int>(i) / per_task;
      ctx_.archive.set_backend_job(m.attempt_id,
                                   "s" + std::to_string(submission) + ":" + std::to_string(task));
      manifest.tasks[static_cast<std::size_t>(task)].push_back(std::move(m));
    }
    write_manifest(manifest_path, manifest);

    // The job script runs this very program on the compute node.
    const fs::path script = dir / (name + ".sh");
    {
      std::ofstream out(script);
      out << "#!/bin/sh\n# Generated by autoexp: one array task runs its episodes.\n"
          << "exec '" << ctx_.o.autoexp_program.string() << "' slurm-task --manifest '"
          << manifest_path.string() << "' --task \"$SLURM_ARRAY_TASK_ID\"\n";
    }
    fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
    std::vector<std::string> args{"--job-name=" + name,
                                  "--output=" + (dir / (name + "_%a.out")).string()};
    std::string array = "--array=0-" + std::to_string(tasks - 1);
    const int parallel = ctx_.o.array_parallelism.value_or(cfg.array_parallelism);
    if (parallel > 0) array += "%" + std::to_string(parallel);
    args.push_back(array);
    const std::string partition = ctx_.o.partition.value_or(cfg.partition);
    if (!partition.empty()) args.push_back("--partition=" + partition);
    for (const auto& a : cfg.sbatch_args) args.push_back(a);
    for (const auto& a : ctx_.o.sbatch_args) args.push_back(a);
    const std::string job = sbatch(args, script.string());  // throws: attempts resume later
    ctx_.archive.set_submission_job(submission, job);
    job_ids_[submission] = job;
    {
      std::lock_guard lock(ctx_.mutex);
      ctx_.summary.episodes_run += static_cast<int>(episodes.size());
    }
    return static_cast<int>(episodes.size());
  }

  CampaignContext& ctx_;
  std::map<std::int64_t, std::string> job_ids_;  // submission id → Slurm job id ("" unknown)
  bool cancelled_by_us_ = false;
};

}  // namespace

void cancel_slurm_jobs(Archive& archive, std::int64_t campaign_id,
                       const std::filesystem::path& archive_path) {
  const auto dir = fs::absolute(archive_path).parent_path() /
                   ("campaign-" + std::to_string(campaign_id)) / "slurm";
  fs::create_directories(dir);
  std::ofstream(dir / "cancelled") << wall_now() << "\n";
  for (const auto& s : archive.submissions(campaign_id)) {
    std::string job = s.job_id.empty() ? find_job_by_name(s.job_name) : s.job_id;
    if (!job.empty()) run_command({"scancel", job});
  }
}

void run_slurm(CampaignContext& ctx) {
  if (ctx.o.autoexp_program.empty())
    throw std::invalid_argument("the Slurm backend needs the path of the autoexp program");
  SlurmRun(ctx).run();
}

}  // namespace autoexp::experimenter::internal
