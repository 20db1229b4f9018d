// Episodes with real child processes (scripts in testdata/workers/): every run status,
// teardown of whole process groups, awkward output, cleaners.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "experimenter/episode_runner.h"
#include "experimenter/worker_process.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::experiment_from;
using autoexp::experimenter::testing::scratch_dir;

namespace {

// A one-worker description with the usual two checklist items.
std::string one_worker(const std::string& script, const std::string& extra = "",
                       const std::string& cleaners = "") {
  return "workers:\n"
         "  - command: workers/" +
         script + "\n" + extra +
         "    checklist:\n"
         "      - {name: ready, matchmode: contains, template: 'worker: ready'}\n"
         "      - {name: done, matchmode: contains, template: 'worker: done'}\n"
         "    quithooks:\n"
         "      - {name: fatal, matchmode: beginswith, template: 'FATAL:'}\n" +
         cleaners;
}

EpisodeResult run(const Experiment& ex, const std::string& name, double grace = 1.0) {
  EpisodeRequest r;
  r.experiment = &ex;
  r.campaign_id = 7;
  r.episode_index = 3;
  r.seed = 12345678901234567890ULL;
  r.variance = {{"b", 2}, {"a", "x"}};
  r.episode_dir = scratch_dir(name) / "episode";
  r.command_dir = ex.file.parent_path();
  r.grace_period_s = grace;
  return run_episode(r);
}

bool tail_contains(const EpisodeResult& r, const std::string& text) {
  for (const auto& line : r.tail)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

double seconds(double a, double b) { return b - a; }

}  // namespace

TEST_CASE("a worker that completes its checklist gives completed", "[runner]") {
  const auto r = run(experiment_from(one_worker("ok.sh")), "ok");
  CHECK(r.status == RunStatus::kCompleted);
  REQUIRE(r.workers.size() == 1);
  CHECK(r.workers[0].status == "completed");
  CHECK(r.workers[0].exit_code == 0);
  CHECK(r.workers[0].checklist_times.size() == 2);
  CHECK(r.workers[0].missing.empty());
}

TEST_CASE("the environment contract and append-variance", "[runner]") {
  const auto ex = experiment_from(
      "workers:\n  - command: workers/env.sh\n    parameters: [first]\n    append-variance: true\n"
      "    checklist: [{name: done, matchmode: match, template: 'worker: done'}]\n");
  const auto r = run(ex, "env");
  REQUIRE(r.status == RunStatus::kCompleted);
  CHECK(tail_contains(r, "AUTOEXP_CAMPAIGN=7"));
  CHECK(tail_contains(r, "AUTOEXP_EPISODE=3"));
  CHECK(tail_contains(r, "AUTOEXP_SEED=12345678901234567890"));
  CHECK(tail_contains(r, "AUTOEXP_VARIANCE={\"a\":\"x\",\"b\":2}"));
  CHECK(tail_contains(r, "AUTOEXP_MODELS="));
  CHECK(tail_contains(r, "last-arg={\"a\":\"x\",\"b\":2}"));
  CHECK(tail_contains(r, "/episode"));
  CHECK(r.workers[0].argv == std::vector<std::string>{"first", "{\"a\":\"x\",\"b\":2}"});
}

TEST_CASE("a quit hook fires even after the checklist completed", "[runner]") {
  const auto ex = experiment_from(
      one_worker("quithook.sh") +
      "  - command: workers/hang.sh\n"
      "    checklist: [{name: never, matchmode: contains, template: 'never printed'}]\n");
  const auto r = run(ex, "quithook");
  CHECK(r.status == RunStatus::kQuithook);
  CHECK(r.workers[0].quithook == "fatal");
  CHECK(r.failure_worker == "worker 0 (workers/quithook.sh)");
  CHECK(r.failure_detail.find("FATAL: simulator died") != std::string::npos);
  CHECK(seconds(r.started_at, r.ended_at) < 10);  // did not wait for the 30 s sleep
}

TEST_CASE("timeout bounds the time to complete the checklist", "[runner]") {
  const auto r = run(experiment_from(one_worker("hang.sh", "    timeout: 0.5\n")), "timeout");
  CHECK(r.status == RunStatus::kTimeout);
  CHECK(r.failure_detail.find("missing: done") != std::string::npos);
  CHECK(r.workers[0].missing == std::vector<std::string>{"done"});
  CHECK(seconds(r.started_at, r.ended_at) < 5);
}

TEST_CASE("death by signal, non-zero exit and exit 0 before the checklist", "[runner]") {
  const auto crash = run(experiment_from(one_worker("crash.sh")), "crash");
  CHECK(crash.status == RunStatus::kCrashed);
  CHECK(crash.workers[0].signal == SIGSEGV);
  CHECK(crash.failure_detail.find("killed by signal 11") != std::string::npos);

  const auto nonzero = run(experiment_from(one_worker("exit_nonzero.sh")), "nonzero");
  CHECK(nonzero.status == RunStatus::kCrashed);
  CHECK(nonzero.workers[0].exit_code == 3);
  CHECK(tail_contains(nonzero, "[worker 0 err] worker: cannot open display"));

  const auto early = run(experiment_from(one_worker("early_exit.sh")), "early");
  CHECK(early.status == RunStatus::kSetupFailed);
  CHECK(early.failure_detail.find(
            "exited with status 0 before its checklist completed; missing: done") !=
        std::string::npos);
}

TEST_CASE("a command that does not exist is setup-failed and later workers never start",
          "[runner]") {
  const auto ex = experiment_from(
      "workers:\n  - command: no-such-program-autoexp\n"
      "  - command: workers/ok.sh\n");
  const auto r = run(ex, "notfound");
  CHECK(r.status == RunStatus::kSetupFailed);
  CHECK(r.failure_detail.find("command not found") != std::string::npos);
  REQUIRE(r.workers.size() == 2);
  CHECK(r.workers[1].status == "not-started");
}

TEST_CASE("without a checklist a worker is ready when it exits with 0", "[runner]") {
  const auto r = run(experiment_from("workers:\n  - command: /bin/true\n  - command: /bin/false\n"),
                     "nochecklist");
  CHECK(r.status == RunStatus::kCrashed);
  CHECK(r.failure_worker == "worker 1 (/bin/false)");
  CHECK(r.workers[0].status == "completed");
}

TEST_CASE("a grandchild left running is killed with its group", "[runner]") {
  const auto ex = experiment_from(one_worker("grandchild.sh"));
  EpisodeRequest req;
  req.experiment = &ex;
  req.episode_dir = scratch_dir("grandchild") / "episode";
  req.command_dir = ex.file.parent_path();
  req.grace_period_s = 1;
  const auto r = run_episode(req);
  CHECK(r.status == RunStatus::kCompleted);
  std::ifstream in(req.episode_dir / "grandchild.pid");
  int pid = 0;
  in >> pid;
  REQUIRE(pid > 0);
  // Dead (or a zombie nobody reaps on these machines): no running process left.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const bool running = !line.empty() && line.substr(line.rfind(')') + 2, 1) != "Z";
  CHECK_FALSE(running);
}

TEST_CASE("SIGKILL follows SIGTERM after the grace period", "[runner]") {
  const auto ex = experiment_from(one_worker("ignore_term.sh", "") +
                                  "  - command: workers/crash.sh\n");  // fails → teardown
  const auto r = run(ex, "ignoreterm", 0.5);
  CHECK(r.status == RunStatus::kCrashed);
  CHECK(r.workers[0].signal == SIGKILL);
  CHECK(seconds(r.started_at, r.ended_at) < 5);
}

TEST_CASE("awkward output: no final newline, a 10 MB burst, binary, interleaving", "[runner]") {
  SECTION("last line without newline") {
    CHECK(run(experiment_from(one_worker("no_newline.sh")), "nonl").status ==
          RunStatus::kCompleted);
  }
  SECTION("10 MB burst") {
    const auto r = run(experiment_from(one_worker("burst.sh", "    timeout: 60\n")), "burst");
    CHECK(r.status == RunStatus::kCompleted);
    CHECK(r.tail.size() == 250);
  }
  SECTION("binary garbage on stdout") {
    CHECK(run(experiment_from(one_worker("garbage.sh", "    timeout: 30\n")), "garbage").status ==
          RunStatus::kCompleted);
  }
  SECTION("stdout and stderr interleaved") {
    const auto ex = experiment_from(one_worker("interleave.sh", "    timeout: 30\n"));
    EpisodeRequest req;
    req.experiment = &ex;
    req.episode_dir = scratch_dir("interleave") / "episode";
    req.command_dir = ex.file.parent_path();
    CHECK(run_episode(req).status == RunStatus::kCompleted);
    // Every line of both streams is in the episode log, in its stream's order.
    std::ifstream log(req.episode_dir / "episode.log");
    int out_lines = 0, err_lines = 0, last_out = -1;
    bool ordered = true;
    for (std::string line; std::getline(log, line);) {
      if (auto p = line.find("[worker 0 out] out line "); p != std::string::npos) {
        const int n = std::stoi(line.substr(p + 24));
        ordered = ordered && n == last_out + 1;
        last_out = n;
        ++out_lines;
      }
      if (line.find("[worker 0 err] err line ") != std::string::npos) ++err_lines;
    }
    CHECK(out_lines == 2000);
    CHECK(err_lines == 2000);
    CHECK(ordered);
  }
}

TEST_CASE("cleaners run after every episode and are checked", "[runner]") {
  const std::string ok_cleaner =
      "cleaners:\n  - command: workers/cleaner_ok.sh\n"
      "    checklist: [{name: clean, matchmode: match, template: cleanup done}]\n";
  const std::string bad_cleaner =
      "cleaners:\n  - command: workers/cleaner_fail.sh\n"
      "    checklist: [{name: clean, matchmode: match, template: cleanup done}]\n";
  const auto after_crash = run(experiment_from(one_worker("crash.sh", "", ok_cleaner)), "cleanok");
  CHECK(after_crash.status == RunStatus::kCrashed);
  CHECK(after_crash.cleaners_ok);
  REQUIRE(after_crash.workers.size() == 2);
  CHECK(after_crash.workers[1].role == "cleaner");
  CHECK(after_crash.workers[1].status == "completed");
  CHECK(after_crash.workers[1].exit_code == 0);  // exited by itself, not torn down

  const auto failing = run(experiment_from(one_worker("ok.sh", "", bad_cleaner)), "cleanbad");
  CHECK(failing.status == RunStatus::kCompleted);
  CHECK_FALSE(failing.cleaners_ok);
  CHECK(failing.cleaner_failure.find("cleaner 0 (workers/cleaner_fail.sh)") == 0);
}

TEST_CASE("a stop request tears the episode down as interrupted", "[runner]") {
  const auto ex = experiment_from(one_worker("hang.sh"));
  std::atomic<bool> stop{false};
  EpisodeRequest req;
  req.experiment = &ex;
  req.episode_dir = scratch_dir("stop") / "episode";
  req.command_dir = ex.file.parent_path();
  req.stop = &stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  const auto r = run_episode(req);
  stopper.join();
  CHECK(r.status == RunStatus::kInterrupted);
  CHECK(r.workers[0].status == "stopped");
}

TEST_CASE("process_group_alive ignores zombies and empty groups", "[runner]") {
  CHECK_FALSE(process_group_alive(999999));
  CHECK(process_group_alive(::getpgrp()));
}
