// bench_plans: N seeded table-setting episodes (default 20) in this process, one after the
// other (one core): median and max wall time, simulated time, tasks placed, mean failures per
// episode by class, and the episodes per day this machine manages at that median.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <time.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include "learners/random.h"
#include "scenario/plans/episode.h"

int main(int argc, char** argv) {
  CLI::App app{"bench_plans: seeded table-setting episodes, wall/simulated time and failures"};
  int episodes = 20;
  std::uint64_t campaign_seed = 20161119;
  std::string out = "bench-plans-out";
  app.add_option("--episodes", episodes, "number of episodes")->check(CLI::PositiveNumber);
  app.add_option("--seed", campaign_seed, "campaign seed (episode i uses episode_seed(seed, i))");
  app.add_option("--out", out, "scratch directory for the episode files");
  CLI11_PARSE(app, argc, argv);

  // CPU time of this process (the machine is shared: wall time includes others' load).
  auto cpu_now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  std::vector<double> wall, sim, cpu;
  std::map<std::string, double> failures;
  int placed = 0, total = 0, success = 0;
  for (int i = 0; i < episodes; ++i) {
    autoexp::scenario::plans::EpisodeOptions o;
    o.seed = autoexp::episode_seed(campaign_seed, static_cast<std::uint64_t>(i));
    o.out = std::filesystem::path(out) / fmt::format("episode-{}", i);
    const double cpu_start = cpu_now();
    const auto r = autoexp::scenario::plans::run_episode(o);
    cpu.push_back(cpu_now() - cpu_start);
    wall.push_back(r.wall_time);
    sim.push_back(r.simulated_time);
    placed += r.tasks_placed;
    total += r.tasks_total;
    success += r.outcome == "success";
    for (const auto& [cls, n] : r.failures) failures[cls] += n;
    fmt::print("episode {:2}: {:6.1f} s wall {:6.1f} s CPU {:7.1f} s simulated  {}/{} placed  {}\n",
               i, r.wall_time, cpu.back(), r.simulated_time, r.tasks_placed, r.tasks_total,
               r.outcome);
    std::fflush(stdout);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  const double med = median(wall);
  fmt::print(
      "\n{} episodes: wall median {:.1f} s, max {:.1f} s; simulated median {:.1f} s, "
      "max {:.1f} s\n",
      episodes, med, *std::max_element(wall.begin(), wall.end()), median(sim),
      *std::max_element(sim.begin(), sim.end()));
  fmt::print("CPU median {:.1f} s, max {:.1f} s\n", median(cpu),
             *std::max_element(cpu.begin(), cpu.end()));
  fmt::print("tables set {}/{}, tasks placed {}/{}\n", success, episodes, placed, total);
  fmt::print("mean failures per episode by class:\n");
  for (const auto& [cls, n] : failures) fmt::print("  {:32} {:8.2f}\n", cls, n / episodes);
  fmt::print(
      "episodes per day at the median: {:.0f} per core, {:.0f} on 2 cores (wall); "
      "{:.0f} on 2 cores (CPU)\n",
      86400.0 / med, 2 * 86400.0 / med, 2 * 86400.0 / median(cpu));
  return 0;
}
