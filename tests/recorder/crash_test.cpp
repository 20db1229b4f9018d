// Crash safety: a child process that records in a loop is SIGKILLed; its episode.db must
// open, pass PRAGMA integrity_check, be flagged incomplete and still ingest.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "recorder/episode_data.h"
#include "recorder/ingest.h"
#include "recorder/recorder.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::query_int;
using autoexp::recorder::test::query_text;
using autoexp::recorder::test::ScratchDir;

namespace {

// The child: records nested contexts forever (until killed).
[[noreturn]] void record_forever(const std::filesystem::path& file) {
  double t = 0;
  RecorderOptions options;
  options.episode_db = file;
  options.clock = [&t] { return t; };
  options.commit_period = std::chrono::milliseconds(10);
  Recorder rec(std::move(options));
  auto episode = rec.begin_context("EPISODE");  // open in every committed state
  for (long i = 0;; ++i) {
    auto outer = rec.begin_context("OUTER");
    outer.rtp("i", static_cast<double>(i));
    for (int j = 0; j < 10; ++j) {
      t += 0.01;
      auto inner = rec.begin_context("INNER");
      inner.rtp("j", j).rtp("label", "inner step");
      rec.record_transform("base", Pose{"map", t, 0, 0, 0, 0, 0, 1});
    }
    if (i % 100 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

TEST_CASE("recorder crash: a SIGKILLed recorder leaves a readable, incomplete episode.db",
          "[recorder][crash]") {
  ScratchDir dir;
  const auto file = dir / "episode.db";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      record_forever(file);
    } catch (...) {
      ::_exit(3);
    }
  }
  // Let it record until a few hundred contexts are committed (however busy the machine
  // is), then kill it without warning.
  const auto committed = [&file] {
    try {
      auto db = internal::open_database(file, internal::OpenMode::kReadOnly);
      return query_int(db.get(), "SELECT count(*) FROM em_contexts");
    } catch (const std::exception&) {
      return 0LL;  // not created yet
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (committed() < 300 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(::kill(child, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);

  {
    auto db = internal::open_database(file, internal::OpenMode::kReadWrite);
    CHECK(query_text(db.get(), "PRAGMA integrity_check") == "ok");
    CHECK(query_int(db.get(), "SELECT complete FROM em_episodes") == 0);
    const auto contexts = query_int(db.get(), "SELECT count(*) FROM em_contexts");
    INFO("contexts recorded before the kill: " << contexts);
    CHECK(contexts >= 300);
    // Some contexts were open when the process died.
    CHECK(query_int(db.get(), "SELECT count(*) FROM em_contexts WHERE end_sim IS NULL") >= 1);
  }

  // The supervisor can still ingest what is there, flagged incomplete.
  auto archive = internal::open_database(dir / "archive.db", internal::OpenMode::kCreate);
  ensure_schema(archive.get());
  const auto result = ingest_episode(archive.get(), file, "campaign 1 episode 0");
  CHECK_FALSE(result.complete);
  CHECK(result.task_count >= 300);
}
