// Campaigns against a real archive: the pool, retries, resume after SIGKILL and SIGINT of
// the real `autoexp` program, and refusal to resume a changed description.
#include <catch2/catch.hpp>

#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "experimenter/campaign.h"
#include "experimenter/experiment_parser.h"
#include "experimenter/progress.h"
#include "test_support.h"

extern char** environ;

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::autoexp_binary;
using autoexp::experimenter::testing::experiment_from;
using autoexp::experimenter::testing::scratch_dir;
using autoexp::experimenter::testing::testdata;

namespace {

// `marker` appears in every worker's command line, so that a test can look for its own
// processes while other tests run in parallel.
std::string campaign_yaml(int episodes, double work_seconds, const std::string& marker) {
  return "workers:\n"
         "  - command: " +
         (testdata() / "workers" / "episode_work.sh").string() +
         "\n"
         "    parameters: ['" +
         std::to_string(work_seconds) + "', '" + marker +
         "']\n"
         "    append-variance: true\n"
         "    checklist:\n"
         "      - {name: ready, matchmode: contains, template: 'worker: ready'}\n"
         "      - {name: done, matchmode: contains, template: 'worker: done'}\n"
         "    timeout: 20\n"
         "cleaners:\n"
         "  - command: " +
         (testdata() / "workers" / "cleaner_ok.sh").string() +
         "\n"
         "    checklist: [{name: clean, matchmode: match, template: cleanup done}]\n"
         "task-variances:\n"
         "  meal:\n"
         "    label: Meal\n"
         "    value-type: [choice]\n"
         "    items: [[B, breakfast], [L, lunch], [D, dinner]]\n"
         "    default: [lunch]\n"
         "campaign:\n"
         "  episodes: " +
         std::to_string(episodes) +
         "\n"
         "  jobs: 2\n"
         "  seed: 99\n"
         "  grace-period: 1\n";
}

// Runs a SQL query returning one integer.
std::int64_t query_int(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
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
  std::vector<std::string> argv_strings{autoexp_binary().string()};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(db) && query_int(db, sql) >= at_least) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL("timed out waiting for: " << sql);
}

// No process of the test's workers is still running (grandchildren included).
int live_workers(const std::string& marker) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    if (line.empty() || line.substr(line.rfind(')') + 2, 1) == "Z") continue;
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(cmdline)), {});
    if (cmd.find(marker) != std::string::npos) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("a campaign with --jobs 2 runs every episode once", "[campaign]") {
  const auto dir = scratch_dir("jobs");
  const Experiment ex = experiment_from(campaign_yaml(8, 0.1, "jobs"));
  RunOptions o;
  o.archive = dir / "archive.db";
  const RunSummary s = run_campaign(ex, o);
  CHECK(s.status.episodes == 8);
  CHECK(count_of(s.status.by_status, "completed") == 8);
  CHECK(s.status.attempts == 8);
  CHECK(s.status.duplicates == 0);
  CHECK(s.status.campaign.state == "finished");
  // Two at a time: some attempts overlap in wall time.
  CHECK(query_int(*o.archive,
                  "SELECT count(*) FROM episode_attempts a JOIN episode_attempts b "
                  "ON a.id < b.id AND a.started_at < b.ended_at AND b.started_at < "
                  "a.ended_at") >= 1);
  // Each episode dir has its log; variance stored per episode.
  CHECK(std::filesystem::exists(dir / "campaign-1" / "episode-000007.a1" / "episode.log"));
  CHECK(query_int(*o.archive, "SELECT count(DISTINCT variance_json) FROM episodes") >= 2);
  // Rerunning a finished campaign does nothing.
  const RunSummary again = run_campaign(ex, o);
  CHECK(again.already_finished);
  CHECK(query_int(*o.archive, "SELECT count(*) FROM episode_attempts") == 8);
}

TEST_CASE("infrastructure failures are retried with the same seed but quit hooks are not",
          "[campaign]") {
  const auto dir = scratch_dir("retries");
  const Experiment ex = experiment_from(
      "workers:\n  - command: workers/crash.sh\n"
      "    checklist: [{name: done, matchmode: contains, template: 'worker: done'}]\n"
      "campaign: {episodes: 2, retries: 2, seed: 5}\n");
  RunOptions o;
  o.archive = dir / "archive.db";
  const RunSummary s = run_campaign(ex, o);
  CHECK(count_of(s.status.by_status, "crashed") == 2);
  CHECK(s.status.attempts == 6);
  CHECK(query_int(*o.archive,
                  "SELECT count(*) FROM episode_attempts a JOIN episodes e ON "
                  "e.id = a.episode_id WHERE e.episode_index = 0") == 3);

  const Experiment quit = experiment_from(
      "workers:\n  - command: workers/quithook.sh\n"
      "    quithooks: [{name: fatal, matchmode: beginswith, template: 'FATAL:'}]\n"
      "    checklist: [{name: never, matchmode: contains, template: never}]\n"
      "campaign: {episodes: 1, retries: 3}\n");
  RunOptions q;
  q.archive = dir / "quit.db";
  const RunSummary qs = run_campaign(quit, q);
  CHECK(count_of(qs.status.by_status, "quithook") == 1);
  CHECK(qs.status.attempts == 1);
}

TEST_CASE("repeated cleaner failure stops the campaign", "[campaign]") {
  const auto dir = scratch_dir("cleanerstop");
  const Experiment ex = experiment_from(
      "workers:\n  - command: workers/ok.sh\n"
      "cleaners:\n  - command: workers/cleaner_fail.sh\n"
      "    checklist: [{name: clean, matchmode: match, template: cleanup done}]\n"
      "campaign: {episodes: 10, max-cleaner-failures: 2}\n");
  RunOptions o;
  o.archive = dir / "archive.db";
  const RunSummary s = run_campaign(ex, o);
  CHECK(s.stopped_by_cleaners);
  CHECK(s.stop_reason.find("2 consecutive cleaner failures") == 0);
  CHECK(count_of(s.status.by_status, "completed") == 2);
  CHECK(count_of(s.status.by_status, "planned") == 8);
  CHECK(s.status.campaign.state == "stopped");
}

TEST_CASE("a changed description refuses to resume an unfinished campaign", "[campaign]") {
  const auto dir = scratch_dir("conflict");
  const Experiment first = experiment_from(
      "workers:\n  - command: workers/ok.sh\n"
      "cleaners:\n  - command: workers/cleaner_fail.sh\n"
      "    checklist: [{name: clean, matchmode: match, template: cleanup done}]\n"
      "campaign: {episodes: 5, max-cleaner-failures: 1}\n");
  RunOptions o;
  o.archive = dir / "archive.db";
  REQUIRE(run_campaign(first, o).stopped_by_cleaners);
  const Experiment changed =
      experiment_from("workers:\n  - command: workers/ok.sh\ncampaign: {episodes: 5}\n");
  CHECK_THROWS_WITH(run_campaign(changed, o),
                    Catch::Contains("is unfinished and cannot be resumed: it was started from a "
                                    "different experiment description") &&
                        Catch::Contains("--new-campaign"));
  RunOptions fresh = o;
  fresh.new_campaign = true;
  const RunSummary s = run_campaign(changed, fresh);
  CHECK(s.campaign_id == 2);
  CHECK(count_of(s.status.by_status, "completed") == 5);
}

TEST_CASE("SIGKILL of the supervisor mid-campaign, then resume: 0 lost, 0 duplicated",
          "[campaign][resume]") {
  const auto dir = scratch_dir("sigkill");
  const auto file = dir / "kill.yaml";
  std::ofstream(file) << campaign_yaml(20, 0.25, dir.string());
  const auto archive = dir / "archive.db";
  const pid_t first = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  // Kill while episodes are running: some final, some running.
  wait_for(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'", 5);
  wait_for(archive, "SELECT count(*) FROM episodes WHERE status = 'running'", 1);
  ::kill(first, SIGKILL);
  wait_exit(first);
  const auto completed_before =
      query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'");
  CHECK(completed_before < 20);

  const pid_t second = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  CHECK(wait_exit(second) == 0);
  CHECK(query_int(archive, "SELECT count(*) FROM campaigns") == 1);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes") == 20);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'") == 20);
  CHECK(query_int(archive, "SELECT count(DISTINCT episode_index) FROM episodes") == 20);
  // Exactly one completed attempt per episode; the killed ones are marked interrupted.
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'completed'") ==
        20);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'interrupted'") >=
        1);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'running'") == 0);
  // Re-run episodes kept their seed and variance: the variance passed matches the stored one.
  CHECK(query_int(archive,
                  "SELECT count(*) FROM worker_runs w JOIN episode_attempts a ON a.id = "
                  "w.attempt_id JOIN episodes e ON e.id = a.episode_id WHERE w.role = "
                  "'worker' AND a.status = 'completed' AND json_extract(w.argv_json, "
                  "'$[2]') = e.variance_json") == 20);
  CHECK(live_workers(dir.string()) == 0);
}

TEST_CASE("SIGINT stops cleanly with exit 130 and the rerun resumes", "[campaign][resume]") {
  const auto dir = scratch_dir("sigint");
  const auto file = dir / "int.yaml";
  std::ofstream(file) << campaign_yaml(12, 0.3, dir.string());
  const auto archive = dir / "archive.db";
  const pid_t first = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  wait_for(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'", 2);
  ::kill(first, SIGINT);
  CHECK(wait_exit(first) == 130);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'running'") == 0);
  CHECK(query_int(archive, "SELECT state = 'stopped' FROM campaigns") == 1);
  CHECK(live_workers(dir.string()) == 0);
  const pid_t second = spawn_autoexp({"run", file.string(), "--archive", archive.string()});
  CHECK(wait_exit(second) == 0);
  CHECK(query_int(archive, "SELECT count(*) FROM episodes WHERE status = 'completed'") == 12);
  CHECK(query_int(archive, "SELECT count(*) FROM episode_attempts WHERE status = 'completed'") ==
        12);
}

TEST_CASE("autoexp validate and status exit codes", "[campaign][cli]") {
  const auto dir = scratch_dir("cli");
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << "workers:\n  - command: x\n    quithook: []\n";
  CHECK(wait_exit(spawn_autoexp({"validate", bad.string()})) == 2);
  CHECK(wait_exit(spawn_autoexp(
            {"validate", (testdata() / "original-tablesetting-experiment.yaml").string()})) == 0);
  CHECK(wait_exit(spawn_autoexp({"status", "--archive", (dir / "none.db").string()})) == 2);
  CHECK_FALSE(std::filesystem::exists(dir / "none.db"));
}
