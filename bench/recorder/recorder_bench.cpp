// Recorder benchmark (issue 3 goals): enqueue rate and p99 latency of recording calls from
// one plan thread over 1M events; ingest rate (task rows/s) of episode.db files into a
// 10,000-episode archive; time of Table 7.2 statistics on that archive.
// Usage: recorder_bench [--events N] [--episodes N] [--dir DIR] [--keep]
#include <sys/wait.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "autoexp/build_info.h"
#include "learners/random.h"
#include "recorder/episode_data.h"
#include "recorder/ingest.h"
#include "recorder/internal/sqlite.h"
#include "recorder/query.h"
#include "recorder/recorder.h"
#include "recorder/stats.h"

namespace rec = autoexp::recorder;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds used by the calling thread / by the whole process.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The 1-minute load average (other processes compete for the 2 cores).
double load_average() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

double percentile(std::vector<std::uint32_t>& v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// 1. Enqueue: one plan thread records begin, two RTPs, a transform and end per step.
// `capacity` 0 keeps the default queue; otherwise the queue holds that many events.
void bench_enqueue(const std::filesystem::path& dir, long events, std::size_t capacity) {
  double sim = 0;
  rec::RecorderOptions options;
  options.episode_db = dir / "enqueue.db";
  options.clock = [&sim] { return sim; };
  if (capacity > 0) options.queue_capacity = capacity;
  const std::size_t queue = options.queue_capacity;
  std::filesystem::remove(options.episode_db);
  std::vector<std::uint32_t> latency;
  latency.reserve(static_cast<std::size_t>(events));
  const auto timed = [&latency](auto&& call) {
    const auto t0 = Clock::now();
    call();
    const auto t1 = Clock::now();
    latency.push_back(static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count()));
  };

  rec::Recorder recorder(std::move(options));
  auto top = recorder.begin_context("BENCHMARK");
  const long steps = events / 5;
  const double cpu0 = thread_cpu_seconds();
  const double process0 = process_cpu_seconds();
  const auto start = Clock::now();
  for (long i = 0; i < steps; ++i) {
    sim += 0.001;
    std::optional<rec::ContextScope> scope;
    timed([&] { scope.emplace(recorder.begin_context("REPLACEABLE-FUNCTION-NAVIGATE")); });
    timed([&] { scope->rtp("distance", 0.001 * static_cast<double>(i)); });
    timed([&] { scope->rtp("arm", (i & 1) ? "left" : "right"); });
    timed([&] {
      recorder.record_transform(
          "base_link", rec::Pose{"map", 0.0001 * static_cast<double>(i), 0, 0, 0, 0, 0, 1});
    });
    timed([&] { scope->succeed(); });
  }
  const double enqueue_s = seconds_since(start);
  const double plan_cpu_s = thread_cpu_seconds() - cpu0;
  recorder.flush();
  const double committed_s = seconds_since(start);
  const double writer_cpu_s = process_cpu_seconds() - process0 - plan_cpu_s;
  top.succeed();
  recorder.finish();

  const double n = static_cast<double>(latency.size());
  std::printf(
      "enqueue (queue of %zu events): %.0f events from one plan thread in %.3f s = "
      "%.2f M events/s; all committed after %.3f s = %.2f M events/s written\n",
      queue, n, enqueue_s, n / enqueue_s / 1e6, committed_s, n / committed_s / 1e6);
  std::printf(
      "  per CPU second: plan thread %.2f M events/s (%.3f s CPU incl. timing), writer "
      "%.2f M events/s (%.3f s CPU); load average %.1f on %ld cores\n",
      n / plan_cpu_s / 1e6, plan_cpu_s, n / writer_cpu_s / 1e6, writer_cpu_s, load_average(),
      sysconf(_SC_NPROCESSORS_ONLN));
  const double p50 = percentile(latency, 0.50), p99 = percentile(latency, 0.99),
               p999 = percentile(latency, 0.999);
  const double worst = *std::max_element(latency.begin(), latency.end());
  std::printf(
      "enqueue latency: p50 %.0f ns, p99 %.0f ns, p99.9 %.0f ns, max %.0f us "
      "(goal: >= 1M events/s, p99 < 5 us)\n",
      p50, p99, p999, worst / 1000);
}

// A synthetic table-setting memory: `runs` fetch-and-place subtrees of 20 contexts each,
// three parameters per context, a failure caught in every other run, one designator per
// run. Seeded, so every file of the same seed is the same.
void record_episode(const std::filesystem::path& file, std::uint64_t seed, int runs) {
  autoexp::Rng rng(seed);
  double sim = 0;
  rec::RecorderOptions options;
  options.episode_db = file;
  options.clock = [&sim] { return sim; };
  rec::Recorder recorder(std::move(options));
  const char* objects[] = {"cup", "plate", "spoon", "bowl", "milk"};
  for (int r = 0; r < runs; ++r) {
    auto run = recorder.begin_context("FETCH-AND-PLACE");
    run.argument("object", objects[rng.uniform_int(0, 4)]).rtp("seat", rng.uniform_int(0, 3));
    run.rtp("meal", "breakfast");
    auto handler = run.child("WITH-FAILURE-HANDLING", "WithFailureHandling");
    for (int k = 0; k < 6; ++k) {
      auto step = recorder.begin_context(k % 2 ? "PERCEIVE" : "NAVIGATE",
                                         k % 2 ? "CRAMAction" : "BaseMovement");
      step.rtp("x", rng.uniform(-2, 2))
          .rtp("y", rng.uniform(-2, 2))
          .rtp("arm", k % 3 ? "left" : "right");
      for (int m = 0; m < 2; ++m) {
        sim += rng.uniform(0.1, 2.0);
        auto motion = step.child("MOTION-PLANNING");
        motion.rtp("attempts", rng.uniform_int(1, 5)).rtp("length", rng.uniform(0, 3));
        motion.rtp("planner", "RRTConnect");
      }
      if (k == 3 && r % 2 == 0) {
        auto failing = step.child("GRASP");
        failing.rtp("grasp", "top").rtp("force", 20.0).rtp("distance", rng.uniform(0.3, 0.9));
        const auto f = failing.fail("ManipulationPoseUnreachable");
        handler.catch_failure(f);
      }
      if (k == 1) step.add_designator({{"type", "cup"}, {"at", "table"}}, "perceptionRequest");
      sim += rng.uniform(0.1, 1.0);
    }
  }
}

// 2 and 3. Ingest into a 10,000-episode archive, then statistics on it.
void bench_archive(const std::filesystem::path& dir, int episodes) {
  // A few distinct episode files, ingested round-robin under distinct keys.
  constexpr int kFiles = 8;
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < kFiles; ++i) {
    files.push_back(dir / ("episode" + std::to_string(i) + ".db"));
    std::filesystem::remove(files.back());
    record_episode(files.back(), autoexp::episode_seed(42, static_cast<std::uint64_t>(i)), 10);
  }
  const auto archive_file = dir / "archive.db";
  std::filesystem::remove(archive_file);
  std::filesystem::remove(archive_file.string() + "-wal");
  std::filesystem::remove(archive_file.string() + "-shm");
  auto archive = rec::internal::open_database(archive_file, rec::internal::OpenMode::kCreate);
  rec::internal::exec(archive.get(), "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
  rec::ensure_schema(archive.get());

  std::int64_t contexts = 0, rows = 0;
  {
    // Rows per file, for the total-rows figure.
    for (const auto& f : files) {
      auto db = rec::internal::open_database(f, rec::internal::OpenMode::kReadOnly);
      const auto d = rec::load_episode(db.get(), rec::list_episodes(db.get()).front().id);
      rows += static_cast<std::int64_t>(
          d.contexts.size() + d.parameters.size() + d.failures.size() + d.failure_handling.size() +
          d.designators.size() + d.designator_uses.size() + d.transforms.size() + 1);
    }
  }
  const double cpu0 = process_cpu_seconds();
  const auto start = Clock::now();
  for (int e = 0; e < episodes; ++e) {
    // As the supervisor does: ingest and mark final in one transaction.
    rec::internal::exec(archive.get(), "BEGIN IMMEDIATE");
    const auto r = rec::ingest_episode(archive.get(), files[static_cast<std::size_t>(e % kFiles)],
                                       "campaign 1 episode " + std::to_string(e));
    rec::internal::exec(archive.get(), "COMMIT");
    contexts += r.task_count;
  }
  const double ingest_s = seconds_since(start);
  const double ingest_cpu_s = process_cpu_seconds() - cpu0;
  const double rows_per_file = static_cast<double>(rows) / kFiles;
  std::printf(
      "ingest: %d episodes, %lld task rows in %.2f s = %.0f task rows/s "
      "(%.0f rows/s over all tables; %.2f ms per episode) (goal: >= 100k task rows/s)\n",
      episodes, static_cast<long long>(contexts), ingest_s,
      static_cast<double>(contexts) / ingest_s, rows_per_file * episodes / ingest_s,
      1000 * ingest_s / episodes);
  std::printf("  per CPU second: %.0f task rows/s (%.2f s CPU); load average %.1f\n",
              static_cast<double>(contexts) / ingest_cpu_s, ingest_cpu_s, load_average());
  rec::internal::exec(archive.get(), "PRAGMA wal_checkpoint(TRUNCATE)");
  archive.reset();
  std::printf("archive: %.0f MB\n",
              static_cast<double>(std::filesystem::file_size(archive_file)) / 1e6);

  // Statistics through the library, on a fresh read-only connection.
  {
    auto db = rec::internal::open_database(archive_file, rec::internal::OpenMode::kReadOnly);
    const auto t0 = Clock::now();
    const auto table = rec::compute_stats(db.get());
    std::printf(
        "stats (library): %.3f s for %lld contexts in %lld episodes, %zu task types "
        "(goal: < 2 s)\n",
        seconds_since(t0), static_cast<long long>(table.contexts),
        static_cast<long long>(table.episodes), table.rows.size());
    const auto t1 = Clock::now();
    rec::TaskQuery query;
    query.task_type = "GRASP";
    const auto grasps = rec::query_task_instances(db.get(), query);
    std::printf("query: %zu GRASP instances with inherited RTPs in %.3f s\n", grasps.size(),
                seconds_since(t1));
    const auto t2 = Clock::now();
    query.task_type = "MOTION-PLANNING";
    const auto motions = rec::query_task_instances(db.get(), query);
    std::printf("query: %zu MOTION-PLANNING instances with inherited RTPs in %.3f s\n",
                motions.size(), seconds_since(t2));
  }

  // The `autoexp stats` command itself, as a user runs it.
  const auto program = std::filesystem::path(autoexp::kBuildDir) / "bin" / "autoexp";
  if (std::filesystem::exists(program)) {
    std::fflush(stdout);
    const auto t0 = Clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      ::execl(program.c_str(), "autoexp", "stats", "--archive", archive_file.c_str(), nullptr);
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::printf("stats (`autoexp stats --archive`): %.3f s, exit status %d (goal: < 2 s)\n",
                seconds_since(t0), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  long events = 1000000;
  int episodes = 10000;
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "autoexp-recorder-bench";
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--events" && i + 1 < argc) {
      events = std::stol(argv[++i]);
    } else if (arg == "--episodes" && i + 1 < argc) {
      episodes = std::stoi(argv[++i]);
    } else if (arg == "--dir" && i + 1 < argc) {
      dir = argv[++i];
    } else if (arg == "--keep") {
      keep = true;
    } else {
      std::fprintf(stderr, "usage: %s [--events N] [--episodes N] [--dir DIR] [--keep]\n", argv[0]);
      return 2;
    }
  }
  std::filesystem::create_directories(dir);
  try {
    // A burst the queue can hold (what a plan thread pays per call), then the default
    // queue, where the plan thread waits whenever the writer falls behind.
    bench_enqueue(dir, events, static_cast<std::size_t>(events) + 16);
    bench_enqueue(dir, events, 0);
    if (episodes > 0) bench_archive(dir, episodes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "recorder_bench: %s\n", e.what());
    return 1;
  }
  if (!keep) std::filesystem::remove_all(dir);
  return 0;
}
