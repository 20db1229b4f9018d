// The Slurm backend on a real single-node Slurm (scripts/slurm-local, started by the CTest
// fixture): a 20-episode campaign through job arrays with a supervisor kill and resume, and
// an array task cancelled with scancel mid-run. Exactly-once is checked in the archive.
#include <catch2/catch.hpp>

#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "experimenter/slurm_client.h"
#include "test_support.h"

extern char** environ;

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::autoexp_binary;
using autoexp::experimenter::testing::scratch_dir;
using autoexp::experimenter::testing::testdata;

namespace {

std::int64_t query_int(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(raw);
    return -1;
  }
  sqlite3_busy_timeout(raw, 5000);
  sqlite3_stmt* stmt = nullptr;
  std::int64_t value = -1;
  if (sqlite3_prepare_v2(raw, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW)
    value = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
  return value;
}

pid_t spawn_autoexp(const std::vector<std::string>& args) {
  std::vector<std::string> strings{autoexp_binary().string()};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void wait_for(const std::filesystem::path& db, const std::string& sql, std::int64_t at_least) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(db) && query_int(db, sql) >= at_least) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  FAIL("timed out waiting for: " << sql);
}

std::string slurm_yaml(int episodes, double work, int per_task, int retries) {
  return "workers:\n"
         "  - command: " +
         (testdata() / "workers" / "episode_work.sh").string() +
         "\n"
         "    parameters: ['" +
         std::to_string(work) +
         "']\n"
         "    append-variance: true\n"
         "    checklist:\n"
         "      - {name: ready, matchmode: contains, template: 'worker: ready'}\n"
         "      - {name: done, matchmode: contains, template: 'worker: done'}\n"
         "task-variances:\n"
         "  meal: {label: Meal, value-type: [choice], items: [[B, b], [L, l]], default: [b]}\n"
         "campaign:\n"
         "  episodes: " +
         std::to_string(episodes) +
         "\n"
         "  seed: 11\n"
         "  retries: " +
         std::to_string(retries) +
         "\n"
         "  backend: slurm\n"
         "  slurm: {episodes-per-task: " +
         std::to_string(per_task) + ", array-parallelism: 2, poll-interval: 0.3}\n";
}

void ensure_slurm_conf() {
  if (!std::getenv("SLURM_CONF")) ::setenv("SLURM_CONF", "/tmp/autoexp-slurm/slurm.conf", 1);
}

}  // namespace

TEST_CASE("a 20-episode campaign through Slurm survives a supervisor kill", "[slurm]") {
  ensure_slurm_conf();
  const auto dir = scratch_dir("slurm20");
  const auto file = dir / "slurm20.yaml";
  std::ofstream(file) << slurm_yaml(20, 0.5, 2, 0);
  const auto archive = dir / "archive.db";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t first = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  wait_for(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'", 4);
  ::kill(first, SIGKILL);
  wait_exit(first);
  // Array tasks keep running and writing results while no supervisor watches.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const pid_t second = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  CHECK(wait_exit(second) == 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(query_int(archive, "SELECT count(*) FROM episodes") == 20);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'") == 20);
  // Exactly once: the kill lost nothing and re-ran nothing.
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts") == 20);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'completed'") ==
        20);
  CHECK(query_int(archive, "SELECT count(DISTINCT backend_job) FROM episode_attempts") == 10);
  CHECK(query_int(archive, "SELECT count(*) FROM slurm_submissions") == 1);
  // Each worker got the variance stored for its episode.
  CHECK(query_int(archive,
                  "SELECT count(*) FROM worker_runs w JOIN episode_attempts a ON a.id = "
                  "w.attempt_id JOIN episodes e ON e.id = a.episode_id WHERE "
                  "json_extract(w.argv_json, '$[1]') = e.variance_json") == 20);
  std::printf(
      "slurm 20-episode campaign: wall %.1f s, 10 array tasks of 2 episodes, all completed\n",
      wall);
}

TEST_CASE("a Slurm array task cancelled with scancel is retried with the same seed", "[slurm]") {
  ensure_slurm_conf();
  const auto dir = scratch_dir("slurmcancel");
  const auto file = dir / "cancel.yaml";
  std::ofstream(file) << slurm_yaml(4, 3.0, 1, 1);
  const auto archive = dir / "archive.db";
  const pid_t supervisor = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  wait_for(archive, "SELECT count(*) FROM slurm_submissions WHERE job_id IS NOT NULL", 1);
  // Wait until task 0 runs, then cancel just that task.
  const auto job =
      std::to_string(query_int(archive, "SELECT CAST(job_id AS INTEGER) FROM slurm_submissions"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto states = array_task_states(job);
    if (states.count(0) && states.at(0) == "RUNNING") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  REQUIRE(run_command({"scancel", job + "_0"}).exit_code == 0);
  CHECK(wait_exit(supervisor) == 0);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'") == 4);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts") == 5);
  CHECK(query_int(archive,
                  "SELECT count(*) FROM episode_attempts WHERE status = 'crashed' AND "
                  "failure_detail LIKE '%CANCELLED%'") == 1);
  CHECK(query_int(archive, "SELECT count(*) FROM slurm_submissions") == 2);
  // The retry ran the same seed and variance (same episode row, attempt 2).
  CHECK(query_int(archive, "SELECT max(attempts) FROM episodes") == 2);
}

TEST_CASE("autoexp cancel stops a Slurm campaign and run resumes it", "[slurm]") {
  ensure_slurm_conf();
  const auto dir = scratch_dir("slurmstop");
  const auto file = dir / "stop.yaml";
  std::ofstream(file) << slurm_yaml(6, 2.0, 1, 0);
  const auto archive = dir / "archive.db";
  const pid_t supervisor = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  wait_for(archive, "SELECT count(*) FROM slurm_submissions WHERE job_id IS NOT NULL", 1);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  CHECK(wait_exit(spawn_autoexp({"cancel", "--archive", archive.string()})) == 0);
  CHECK(wait_exit(supervisor) == 0);
  CHECK(query_int(archive,
                  "SELECT count(*) FROM episodes WHERE status IN ('completed', 'interrupted')") ==
        6);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'interrupted'") >= 1);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'crashed'") == 0);
  CHECK(wait_exit(spawn_autoexp({"run", file.string(), "--archive", archive.string()})) == 0);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'") == 6);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'completed'") ==
        6);
}
