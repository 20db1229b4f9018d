// Tests of recorder/ingest.h: copying episode.db into an archive, idempotence, atomicity
// with the caller's transaction, and clear errors for bad files.
#include "recorder/ingest.h"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <fstream>

#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/recorder.h"
#include "recorder/stats.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::ManualClock;
using autoexp::recorder::test::query_int;
using autoexp::recorder::test::query_text;
using autoexp::recorder::test::ScratchDir;

namespace {

// Records a small memory with every kind of row into `file`.
void record_sample(const std::filesystem::path& file, const std::string& outcome) {
  ManualClock clock;
  RecorderOptions options;
  options.episode_db = file;
  options.clock = clock.function();
  Recorder rec(std::move(options));
  auto top = rec.begin_context("SET-TABLE");
  top.argument("meal", "breakfast");
  {
    clock.now = 1;
    auto nav = top.child("NAVIGATE", "BaseMovement");
    nav.rtp("goal", Pose{"map", 1, 2, 0, 0, 0, 0, 1});
    const auto f = nav.add_failure("LocationNotReached");
    top.catch_failure(f);
  }
  {
    auto perceive = rec.begin_context("PERCEIVE");
    perceive.add_designator({{"type", "cup"}}, "perceptionRequest");
    perceive.add_object("cup_1", "Cup");
    perceive.add_image("a.png", "head");
    rec.record_transform("base_link", Pose{"map", 0, 0, 0, 0, 0, 0, 1});
    clock.now = 2;
  }
  rec.set_outcome(outcome);
}

// A connection to a fresh archive file with the EM tables.
internal::DbHandle make_archive(const std::filesystem::path& file) {
  auto db = internal::open_database(file, internal::OpenMode::kCreate);
  internal::exec(db.get(), "PRAGMA journal_mode = WAL");
  ensure_schema(db.get());
  return db;
}

}  // namespace

TEST_CASE("recorder ingest: copies a memory with all its rows and is idempotent",
          "[recorder][ingest]") {
  ScratchDir dir;
  record_sample(dir / "episode.db", "success");
  auto archive = make_archive(dir / "archive.db");

  const auto first = ingest_episode(archive.get(), dir / "episode.db", "campaign 1 episode 0");
  CHECK_FALSE(first.already_present);
  CHECK(first.task_count == 3);
  CHECK(first.complete);
  CHECK(first.outcome == "success");

  const auto stored = load_episode(archive.get(), first.em_episode_id);
  CHECK(stored.source_key == "campaign 1 episode 0");
  CHECK(stored.contexts.size() == 3);
  CHECK(stored.parameters.size() == 2);
  CHECK(stored.failures.size() == 1);
  CHECK(stored.failure_handling.size() == 1);
  CHECK(stored.designators.size() == 1);
  CHECK(stored.objects.size() == 1);
  CHECK(stored.images.size() == 1);
  CHECK(stored.transforms.size() == 1);
  CHECK(stored.contexts[1].owl_class == "BaseMovement");

  const auto again = ingest_episode(archive.get(), dir / "episode.db", "campaign 1 episode 0");
  CHECK(again.already_present);
  CHECK(again.em_episode_id == first.em_episode_id);
  CHECK(again.task_count == 3);
  CHECK(again.outcome == "success");
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_episodes") == 1);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 3);

  // A second episode under another key gets its own id; local ids stay the same.
  const auto other = ingest_episode(archive.get(), dir / "episode.db", "campaign 1 episode 1");
  CHECK(other.em_episode_id != first.em_episode_id);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 6);
}

TEST_CASE("recorder ingest: rolls back with the caller's enclosing transaction",
          "[recorder][ingest]") {
  ScratchDir dir;
  record_sample(dir / "episode.db", "failed");
  auto archive = make_archive(dir / "archive.db");
  internal::exec(archive.get(), "BEGIN");
  const auto result = ingest_episode(archive.get(), dir / "episode.db", "k");
  CHECK(result.task_count == 3);
  internal::exec(archive.get(), "ROLLBACK");
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_episodes") == 0);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 0);

  internal::exec(archive.get(), "BEGIN");
  ingest_episode(archive.get(), dir / "episode.db", "k");
  internal::exec(archive.get(), "COMMIT");
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 3);
}

TEST_CASE("recorder ingest: bad episode files are named and change nothing", "[recorder][ingest]") {
  ScratchDir dir;
  record_sample(dir / "episode.db", "success");
  auto archive = make_archive(dir / "archive.db");
  ingest_episode(archive.get(), dir / "episode.db", "good");

  SECTION("missing file") {
    try {
      ingest_episode(archive.get(), dir / "missing.db", "x");
      FAIL("no error");
    } catch (const RecorderError& e) {
      CHECK(e.file() == (dir / "missing.db").string());
      CHECK_THAT(e.what(), Catch::Contains("does not exist"));
    }
  }
  SECTION("truncated file") {
    const auto size = std::filesystem::file_size(dir / "episode.db");
    std::filesystem::copy_file(dir / "episode.db", dir / "truncated.db");
    std::filesystem::resize_file(dir / "truncated.db", size / 2);
    try {
      ingest_episode(archive.get(), dir / "truncated.db", "x");
      FAIL("no error");
    } catch (const RecorderError& e) {
      CHECK(e.file() == (dir / "truncated.db").string());
      INFO(e.what());
      CHECK(std::string(e.what()).size() > e.file().size() + 10);
    }
  }
  SECTION("not a database") {
    std::ofstream(dir / "text.db") << "this is not sqlite\n";
    CHECK_THROWS_WITH(ingest_episode(archive.get(), dir / "text.db", "x"),
                      Catch::Contains("text.db"));
  }
  SECTION("a database without the EM tables") {
    {
      auto other = internal::open_database(dir / "other.db", internal::OpenMode::kCreate);
      internal::exec(other.get(), "CREATE TABLE t (x)");
    }
    CHECK_THROWS_WITH(ingest_episode(archive.get(), dir / "other.db", "x"),
                      Catch::Contains("not an autoexp archive"));
  }
  SECTION("inconsistent rows") {
    std::filesystem::copy_file(dir / "episode.db", dir / "bad.db");
    {
      auto bad = internal::open_database(dir / "bad.db", internal::OpenMode::kReadWrite);
      internal::exec(bad.get(), "UPDATE em_parameters SET context_id = 99");
    }
    CHECK_THROWS_WITH(ingest_episode(archive.get(), dir / "bad.db", "x"),
                      Catch::Contains("no context 99"));
  }
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_episodes") == 1);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 3);
  CHECK(query_text(archive.get(), "SELECT source_key FROM em_episodes") == "good");
}

TEST_CASE("recorder ingest: ensure_schema is idempotent and checks the version",
          "[recorder][ingest]") {
  ScratchDir dir;
  auto archive = make_archive(dir / "archive.db");
  ensure_schema(archive.get());
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_schema") == 1);
  internal::exec(archive.get(), "UPDATE em_schema SET version = 999");
  CHECK_THROWS_WITH(ensure_schema(archive.get()), Catch::Contains("version 999"));
}

TEST_CASE("recorder ingest: ensure_schema upgrades a version-1 archive", "[recorder][ingest]") {
  ScratchDir dir;
  record_sample(dir / "episode.db", "success");
  {
    // A version-1 archive holding one memory, as the first release wrote it.
    auto old = make_archive(dir / "archive.db");
    ingest_episode(old.get(), dir / "episode.db", "old");
    internal::exec(old.get(),
                   "DROP TABLE em_task_summary; ALTER TABLE em_episodes DROP COLUMN summarized; "
                   "UPDATE em_schema SET version = 1;");
  }
  {
    // Read-only users still read it, statistics from the task tree.
    auto ro = internal::open_database(dir / "archive.db", internal::OpenMode::kReadOnly);
    CHECK(compute_stats(ro.get()).contexts == 3);
    CHECK(list_episodes(ro.get()).size() == 1);
  }
  auto archive = internal::open_database(dir / "archive.db", internal::OpenMode::kReadWrite);
  ensure_schema(archive.get());
  CHECK(query_int(archive.get(), "SELECT version FROM em_schema") == 2);
  ingest_episode(archive.get(), dir / "episode.db", "new");
  const auto table = compute_stats(archive.get());
  CHECK(table.episodes == 2);
  CHECK(table.contexts == 6);
  CHECK(query_int(archive.get(), "SELECT summarized FROM em_episodes WHERE source_key = 'old'") ==
        0);
}

TEST_CASE("recorder ingest: large memories are copied row for row", "[recorder][ingest]") {
  ScratchDir dir;
  {
    ManualClock clock;
    RecorderOptions options;
    options.episode_db = dir / "episode.db";
    options.clock = clock.function();
    Recorder rec(std::move(options));
    // 37 contexts, 111 parameters, 37 transforms: several multi-row statements plus a rest.
    for (int i = 0; i < 37; ++i) {
      clock.now += 0.5;
      auto c = rec.begin_context(i % 2 ? "A" : "B");
      c.rtp("pose", Pose{"map", 1.0 * i, 2, 3, 0, 0, 0, 1}).rtp("name", fmt::format("n{}", i));
      c.argument("flag", i % 3 == 0);
      rec.record_transform("base", Pose{"map", 0.1 * i, 0, 0, 0, 0, 0, 1});
    }
  }
  auto archive = make_archive(dir / "archive.db");
  const auto r = ingest_episode(archive.get(), dir / "episode.db", "big");
  auto episode = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  const auto original = load_episode(episode.get(), 1);
  const auto copy = load_episode(archive.get(), r.em_episode_id);
  REQUIRE(copy.contexts.size() == 37);
  REQUIRE(copy.parameters.size() == 111);
  REQUIRE(copy.transforms.size() == 37);
  for (std::size_t i = 0; i < copy.contexts.size(); ++i) {
    CHECK(copy.contexts[i].task_type == original.contexts[i].task_type);
    CHECK(copy.contexts[i].start_sim == original.contexts[i].start_sim);
    CHECK(copy.contexts[i].end_sim == original.contexts[i].end_sim);
    CHECK(copy.contexts[i].start_wall == original.contexts[i].start_wall);
  }
  for (std::size_t i = 0; i < copy.parameters.size(); ++i) {
    CHECK(copy.parameters[i].seq == original.parameters[i].seq);
    CHECK(copy.parameters[i].name == original.parameters[i].name);
    CHECK(copy.parameters[i].value == original.parameters[i].value);
    CHECK(copy.parameters[i].context_id == original.parameters[i].context_id);
  }
  for (std::size_t i = 0; i < copy.transforms.size(); ++i) {
    CHECK(copy.transforms[i].pose == original.transforms[i].pose);
    CHECK(copy.transforms[i].time_sim == original.transforms[i].time_sim);
  }
}
