// `autoexp replay`: one episode (--episode) or a determinism audit (--sample K).
#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "experimenter/internal/sqlite.h"
#include "experimenter/replay.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

namespace {

std::string own_bin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

void add_replay_command(CLI::App& app) {
  struct Args {
    std::string archive, out, frames, seed = "1";
    std::int64_t episode = 0, campaign = 0;
    int sample = 0, jobs = 1;
    bool json = false, keep = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Re-run archived episodes bit for bit and report identical or the first divergence");
  cmd->add_option("--archive", a->archive, "Campaign archive")->required();
  auto* episode = cmd->add_option("--episode", a->episode, "Episode id (episodes.id)");
  auto* sample = cmd->add_option("--sample", a->sample, "Replay K randomly chosen episodes")
                     ->check(CLI::PositiveNumber);
  episode->excludes(sample);
  cmd->add_option("--campaign", a->campaign, "--sample: campaign id (default: the latest)");
  cmd->add_option("--seed", a->seed, "--sample: seed of the random choice (default 1)");
  auto* jobs = cmd->add_option("--jobs", a->jobs, "--sample: replays at once (default 1)")
                   ->check(CLI::PositiveNumber);
  cmd->add_option("--frames", a->frames,
                  "Directory for PNG frames of the replay (--sample: one sub-directory per "
                  "episode); the workers get it as AUTOEXP_FRAMES_DIR and render into it")
      ->excludes(jobs);
  cmd->add_option("--out", a->out,
                  "Directory for the replay (--sample: one sub-directory per episode; default: "
                  "a temporary directory, removed after identical replays)");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a, episode, sample] {
    if (episode->count() == 0 && sample->count() == 0) {
      std::fprintf(stderr, "autoexp replay: give --episode ID or --sample K\n");
      throw CLI::RuntimeError(2);
    }
    std::vector<ReplayResult> results;
    try {
      const AskArchive archive(a->archive);
      std::vector<std::int64_t> ids;
      if (episode->count()) {
        ids.push_back(a->episode);
        archive.episode(a->episode);  // checks that it exists
      } else {
        std::uint64_t seed = 0;
        try {
          seed = std::stoull(a->seed);
        } catch (const std::exception&) {
          throw AskError("--seed " + a->seed + ": expected an unsigned 64-bit integer");
        }
        ids = sample_episodes(archive, a->campaign > 0 ? std::optional(a->campaign) : std::nullopt,
                              a->sample, seed);
        if (ids.empty())
          throw AskError(a->archive + ": no finished episode with a memory to replay");
      }
      results.resize(ids.size());
      std::atomic<std::size_t> next{0};
      std::mutex print;
      std::exception_ptr error;
      auto work = [&] {
        // Each thread has its own read-only connection.
        const AskArchive mine(a->archive);
        for (std::size_t i = next++; i < ids.size(); i = next++) {
          ReplayOptions o;
          o.extra_path = {own_bin_dir()};
          if (!a->out.empty())
            o.out = ids.size() == 1 && episode->count()
                        ? std::filesystem::path(a->out)
                        : std::filesystem::path(a->out) / ("episode-" + std::to_string(ids[i]));
          if (!a->frames.empty())
            o.frames =
                ids.size() == 1 && episode->count()
                    ? std::filesystem::path(a->frames)
                    : std::filesystem::path(a->frames) / ("episode-" + std::to_string(ids[i]));
          try {
            results[i] = replay_episode(mine, ids[i], o);
          } catch (...) {
            std::lock_guard lock(print);
            if (!error) error = std::current_exception();
            return;
          }
          if (a->out.empty() && results[i].identical) {
            std::error_code ec;
            std::filesystem::remove_all(results[i].episode_dir, ec);
          }
          if (!a->json) {
            std::lock_guard lock(print);
            std::printf("%s\n", format_replay(results[i]).c_str());
            if (!results[i].identical)
              std::printf("  replay kept in %s\n", results[i].episode_dir.c_str());
            if (!results[i].frames_dir.empty())
              std::printf(
                  "  frames: %lld PNG files in %s%s\n",
                  static_cast<long long>(results[i].frame_count), results[i].frames_dir.c_str(),
                  results[i].frame_count == 0 ? " (the workers do not honour AUTOEXP_FRAMES_DIR)"
                                              : "");
            std::fflush(stdout);
          }
        }
      };
      std::vector<std::thread> threads;
      for (int t = 1; t < std::min<int>(a->jobs, static_cast<int>(ids.size())); ++t)
        threads.emplace_back(work);
      work();
      for (auto& t : threads) t.join();
      if (error) std::rethrow_exception(error);
    } catch (const AskError& e) {
      std::fprintf(stderr, "autoexp replay: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const recorder::RecorderError& e) {
      std::fprintf(stderr, "autoexp replay: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const internal::SqliteError& e) {
      std::fprintf(stderr, "autoexp replay: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    int identical = 0;
    for (const auto& r : results) identical += r.identical ? 1 : 0;
    if (a->json) {
      nlohmann::json all = nlohmann::json::array();
      for (const auto& r : results) all.push_back(replay_to_json(r));
      std::printf(
          "%s\n",
          nlohmann::json{{"replayed", results.size()}, {"identical", identical}, {"episodes", all}}
              .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              .c_str());
    } else if (results.size() > 1 || sample->count()) {
      std::printf("%d/%zu identical\n", identical, results.size());
    }
    if (identical != static_cast<int>(results.size())) throw CLI::RuntimeError(1);
  });
}

}  // namespace autoexp::experimenter
