// Supervisor overhead: N episodes (default 1,000) of a trivial worker (/bin/echo printing
// its checklist line) with --jobs 2 into a fresh archive. Prints episodes/s and the
// supervisor's own CPU time per episode (getrusage of this process: workers excluded).
// Usage: bench_experimenter [EPISODES] [JOBS]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "experimenter/campaign.h"
#include "experimenter/experiment_parser.h"

using namespace autoexp::experimenter;

namespace {
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  const auto dir = std::filesystem::temp_directory_path() / "autoexp-bench-experimenter";
  std::filesystem::remove_all(dir);
  const Experiment ex = parse_experiment(
      "workers:\n"
      "  - command: /bin/echo\n"
      "    parameters: ['worker: done']\n"
      "    append-variance: true\n"
      "    checklist: [{name: done, matchmode: beginswith, template: 'worker: done'}]\n"
      "    timeout: 10\n"
      "task-variances:\n"
      "  meal: {label: Meal, value-type: [choice], items: [[B, b], [L, l]], default: [b]}\n"
      "campaign: {seed: 1}\n",
      dir / "bench.yaml");
  RunOptions o;
  o.archive = dir / "archive.db";
  o.episodes = episodes;
  o.jobs = jobs;
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary s = run_campaign(ex, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  std::printf("episodes %d (completed %d), jobs %d\n", s.status.episodes,
              s.status.by_status.count("completed") ? s.status.by_status.at("completed") : 0, jobs);
  std::printf("wall %.2f s, %.1f episodes/s\n", wall, episodes / wall);
  std::printf("supervisor CPU %.2f s, %.2f ms per episode (goal <= 5 ms)\n", cpu,
              1000.0 * cpu / episodes);
  std::filesystem::remove_all(dir);
  return 0;
}
