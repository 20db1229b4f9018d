// The local backend: `jobs` runner threads take the campaign's unfinished episodes in index
// order and run them on this machine.
#include <signal.h>

#include <condition_variable>
#include <ctime>
#include <deque>
#include <exception>
#include <thread>

#include "experimenter/internal/campaign_context.h"
#include "experimenter/signals.h"
#include "experimenter/worker_process.h"

namespace autoexp::experimenter::internal {

namespace {

// Kills what a killed supervisor left behind, before its episodes run again.
void kill_stale_groups(const std::vector<int>& groups) {
  for (int pgid : groups)
    if (process_group_alive(pgid)) ::kill(-pgid, SIGKILL);
}

}  // namespace

void run_local_pool(CampaignContext& ctx) {
  kill_stale_groups(ctx.archive.recover_interrupted(ctx.campaign.id));
  std::deque<EpisodeRecord> queue;
  for (auto& e : ctx.archive.unfinished_episodes(ctx.campaign.id)) queue.push_back(std::move(e));
  std::condition_variable changed;
  int running_threads = 0;
  int active_episodes = 0;  // episodes being run now (a learner runs only when none is)
  bool learning = false;
  std::atomic<bool> runner_stop{false};  // tells running episodes to tear down
  std::exception_ptr fatal;              // an I/O error stops the campaign and is rethrown

  // One episode: attempts until it is final (retries) or the campaign stops.
  const auto run_one = [&](EpisodeRecord e) {
    int attempt = e.attempts;
    for (;;) {
      ++attempt;
      const auto dir = ctx.episode_dir(e.index, attempt);
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);  // fresh and empty, whatever an earlier run left
      const std::int64_t attempt_id = ctx.archive.begin_attempt(e, attempt, dir);
      EpisodeRequest request = ctx.request_for(e, dir);
      request.stop = &runner_stop;
      std::vector<int> live;
      request.on_process_groups = [&](const std::vector<int>& groups) {
        for (int g : live) unregister_process_group(g);
        for (int g : groups) register_process_group(g);
        live = groups;
        ctx.archive.set_process_groups(attempt_id, groups);
      };
      const EpisodeResult result = run_episode(request);
      for (int g : live) unregister_process_group(g);
      const bool final = ctx.conclude(e, attempt_id, dir, result);
      if (final || result.status == RunStatus::kInterrupted || ctx.should_stop()) return;
    }
  };

  std::vector<std::thread> threads;
  for (int j = 0; j < ctx.jobs; ++j) {
    {
      std::lock_guard lock(ctx.mutex);
      ++running_threads;
    }
    threads.emplace_back([&] {
      for (;;) {
        EpisodeRecord e;
        {
          std::unique_lock lock(ctx.mutex);
          // Takes the next episode; first builds its models when a new batch (or the
          // nightly time) needs them, once every earlier episode has finished.
          bool have = false;
          while (!have && !queue.empty() && !ctx.should_stop() && !fatal) {
            const std::int64_t next = queue.front().index;
            const bool due = ctx.schedule.needs_build_before(next) ||
                             ctx.schedule.nightly_due(std::time(nullptr));
            if (due && (active_episodes > 0 || learning)) {
              changed.wait_for(lock, std::chrono::milliseconds(200));
              continue;
            }
            if (due) {
              learning = true;
              lock.unlock();
              try {
                ctx.build_models_if_due(next);
              } catch (...) {
                lock.lock();
                learning = false;
                if (!fatal) fatal = std::current_exception();
                ctx.stop_pool = true;
                break;
              }
              lock.lock();
              learning = false;
              changed.notify_all();
              continue;
            }
            e = std::move(queue.front());
            queue.pop_front();
            ctx.assign_models(e);
            ++active_episodes;
            ++ctx.summary.episodes_run;
            have = true;
          }
          if (!have) break;
        }
        try {
          run_one(std::move(e));
        } catch (...) {
          std::lock_guard lock(ctx.mutex);
          if (!fatal) fatal = std::current_exception();
          ctx.stop_pool = true;
        }
        std::lock_guard lock(ctx.mutex);
        --active_episodes;
        changed.notify_all();
      }
      std::lock_guard lock(ctx.mutex);
      --running_threads;
      changed.notify_all();
    });
  }

  // This thread watches for stop requests and reports progress.
  {
    std::unique_lock lock(ctx.mutex);
    while (running_threads > 0) {
      changed.wait_for(lock, std::chrono::milliseconds(200));
      if (ctx.should_stop()) runner_stop = true;
      if (ctx.o.progress)
        if (auto line = ctx.progress.line_due()) ctx.o.progress(*line);
    }
  }
  for (auto& t : threads) t.join();
  if (fatal) std::rethrow_exception(fatal);
}

}  // namespace autoexp::experimenter::internal
