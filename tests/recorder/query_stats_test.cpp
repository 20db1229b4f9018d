// Tests of recorder/query.h (task instances with active ancestor parameters) and
// recorder/stats.h (thesis Table 7.2, Equation 7.1).
#include <catch2/catch.hpp>

#include "autoexp/build_info.h"
#include "recorder/episode_data.h"
#include "recorder/ingest.h"
#include "recorder/owl_import.h"
#include "recorder/query.h"
#include "recorder/recorder.h"
#include "recorder/stats.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::ManualClock;
using autoexp::recorder::test::ScratchDir;

namespace {

const std::filesystem::path kCramLog =
    std::filesystem::path(autoexp::kSourceDir) / "tests/recorder/testdata/cram_log.owl";

internal::DbHandle archive_with_cram_log(const ScratchDir& dir) {
  auto db = internal::open_database(dir / "archive.db", internal::OpenMode::kCreate);
  import_owl(db.get(), kCramLog);
  return db;
}

std::string nominal(const ActiveParameter& p) { return std::get<std::string>(p.value); }

}  // namespace

TEST_CASE("recorder query: ancestors hand down the parameters active when a child began",
          "[recorder][query]") {
  ScratchDir dir;
  ManualClock clock;
  {
    RecorderOptions options;
    options.episode_db = dir / "episode.db";
    options.clock = clock.function();
    Recorder rec(std::move(options));
    auto top = rec.begin_context("FETCH");
    top.rtp("object", "cup").argument("table", "kitchen");
    {
      auto search = top.child("SEARCH");
      search.rtp("location", "drawer");
      {
        clock.now = 1;
        auto grasp = search.child("GRASP");
        grasp.rtp("arm", "left");
        grasp.rtp("object", "mug");  // shadows the grandparent's
        clock.now = 3;
        grasp.fail("ManipulationFailure");
      }
      search.rtp("late", 1);  // annotated after GRASP began: not active for it
      {
        clock.now = 4;
        auto grasp = search.child("GRASP");
        clock.now = 4.5;
      }
    }
  }
  auto db = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  TaskQuery query;
  query.task_type = "GRASP";
  const auto grasps = query_task_instances(db.get(), query);
  REQUIRE(grasps.size() == 2);

  const auto& first = grasps[0];
  CHECK(first.path == std::vector<std::string>{"FETCH", "SEARCH", "GRASP"});
  CHECK(first.outcome == "ManipulationFailure");
  CHECK(*first.duration_s == 2.0);
  REQUIRE(first.own.size() == 2);
  CHECK(first.own[0].name == "arm");
  REQUIRE(first.inherited.size() == 2);  // RTPs only: the argument "table" is not asked for
  CHECK(first.inherited[0].name == "location");
  CHECK(first.inherited[0].depth == 1);
  CHECK(first.inherited[0].task_type == "SEARCH");
  CHECK(first.inherited[1].name == "object");
  CHECK(first.inherited[1].depth == 2);
  const auto active = active_parameters(first);
  REQUIRE(active.size() == 3);
  CHECK(active[1].name == "object");
  CHECK(nominal(active[1]) == "mug");
  CHECK(active[2].name == "location");

  const auto& second = grasps[1];
  CHECK(second.outcome == kSuccessOutcome);
  CHECK(*second.duration_s == 0.5);
  REQUIRE(second.inherited.size() == 3);
  CHECK(second.inherited[1].name == "late");

  // Arguments on request.
  query.kinds = {ParameterKind::kRtp, ParameterKind::kArgument};
  const auto with_arguments = query_task_instances(db.get(), query);
  REQUIRE(with_arguments[0].inherited.size() == 3);
  CHECK(with_arguments[0].inherited[2].name == "table");

  // All contexts.
  query.task_type.clear();
  CHECK(query_task_instances(db.get(), query).size() == 4);
  const auto types = list_task_types(db.get());
  REQUIRE(types.size() == 3);
  CHECK(types[1].task_type == "GRASP");
  CHECK(types[1].occurrences == 2);
}

TEST_CASE("recorder query: incomplete memories and open contexts are left out by default",
          "[recorder][query]") {
  ScratchDir dir;
  ManualClock clock;
  RecorderOptions options;
  options.episode_db = dir / "episode.db";
  options.clock = clock.function();
  Recorder rec(std::move(options));
  auto open = rec.begin_context("OPEN");
  { auto done = rec.begin_context("DONE"); }
  rec.flush();  // the memory stays incomplete while the recorder runs
  auto db = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  TaskQuery query;
  CHECK(query_task_instances(db.get(), query).empty());
  query.include_incomplete_episodes = true;
  CHECK(query_task_instances(db.get(), query).size() == 1);
  query.include_open_contexts = true;
  const auto all = query_task_instances(db.get(), query);
  REQUIRE(all.size() == 2);
  CHECK(all[0].outcome.empty());
  CHECK_FALSE(all[0].duration_s);
}

TEST_CASE("recorder query: the thesis memory's PERCEIVE instances with their context",
          "[recorder][query]") {
  ScratchDir dir;
  auto db = archive_with_cram_log(dir);
  TaskQuery query;
  query.task_type = "REPLACEABLE-FUNCTION-PERCEIVE";
  query.kinds = {ParameterKind::kArgument};
  const auto perceive = query_task_instances(db.get(), query);
  REQUIRE(perceive.size() == 16);
  int not_found = 0;
  for (const auto& t : perceive) {
    CHECK(t.path.front() == "FETCH-AND-PLACE");
    REQUIRE(t.own.size() == 2);
    CHECK(t.own[0].name == "OBJECT");
    CHECK(t.own[1].name == "LOCATION");
    // The ancestors' OBJECT arguments are handed down.
    CHECK_FALSE(t.inherited.empty());
    CHECK(t.inherited.front().name == "OBJECT");
    CHECK(nominal(t.inherited.front()) == nominal(t.own[0]));
    not_found += t.outcome == "ObjectNotFound";
    CHECK((t.outcome == "ObjectNotFound" || t.outcome == kSuccessOutcome));
    CHECK(*t.duration_s > 1.0);
  }
  CHECK(not_found == 7);
}

TEST_CASE("recorder stats: Table 7.2 of the thesis memory", "[recorder][stats]") {
  ScratchDir dir;
  auto db = archive_with_cram_log(dir);
  const auto table = compute_stats(db.get());
  CHECK(table.episodes == 1);
  CHECK(table.contexts == 205);
  CHECK(table.failure_classes == std::vector<std::string>{"ObjectNotFound"});
  REQUIRE(table.rows.size() == 15);
  std::int64_t total = 0;
  for (const auto& row : table.rows) {
    total += row.occurrences;
    CHECK(row.finished == row.occurrences);
    double sum = 0;
    for (const double h : row.histogram) sum += h;
    CHECK(sum == Approx(1.0));
    CHECK(row.histogram[0] > 0);  // the minimum is in the first bar
    CHECK(row.histogram[9] > 0);  // the maximum in the last
    if (row.task_type == "REPLACEABLE-FUNCTION-PERCEIVE") {
      CHECK(row.failures.at("ObjectNotFound") == 7);
    } else {
      CHECK(row.failures.empty());
    }
    if (row.task_type == "REPLACEABLE-FUNCTION-FETCH-AND-PLACE") {
      // Durations the original tool computed from the same file (deduced_experiences.json).
      CHECK(row.min_s == Approx(73.3199999332428).margin(1e-6));
      CHECK(row.max_s == Approx(103.11500000953674).margin(1e-6));
    }
  }
  CHECK(total == 205);
  const auto text = format_stats(table);
  CHECK_THAT(text, Catch::Contains("WITH-FAILURE-HANDLING"));
  CHECK_THAT(text, Catch::Contains("ObjectNotFound"));
  const auto json = stats_to_json(table);
  CHECK(json["tasks"].size() == 15);

  const auto one = compute_stats(db.get(), "REPLACEABLE-FUNCTION-NAVIGATE");
  REQUIRE(one.rows.size() == 1);
  CHECK(one.rows[0].occurrences == 29);
  CHECK(one.contexts == 29);
}

TEST_CASE("recorder stats: summary rows and the task tree give the same table",
          "[recorder][stats]") {
  ScratchDir dir;
  ManualClock clock;
  {
    RecorderOptions options;
    options.episode_db = dir / "episode.db";
    options.clock = clock.function();
    Recorder rec(std::move(options));
    for (int i = 0; i < 20; ++i) {
      auto nav = rec.begin_context("NAVIGATE");
      clock.now += 0.5 + 0.1 * i;
      if (i % 3 == 0) nav.fail(i % 2 ? "LocationNotReached" : "Collision");
    }
  }
  // episode.db has no summary rows (read from em_contexts); the archive has them.
  auto episode = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  auto archive = internal::open_database(dir / "archive.db", internal::OpenMode::kCreate);
  ensure_schema(archive.get());
  ingest_episode(archive.get(), dir / "episode.db", "a");
  ingest_episode(archive.get(), dir / "episode.db", "b");
  const auto direct = compute_stats(episode.get());
  const auto summarized = compute_stats(archive.get());
  REQUIRE(direct.rows.size() == 1);
  REQUIRE(summarized.rows.size() == 1);
  CHECK(direct.rows[0].occurrences == 20);
  CHECK(summarized.rows[0].occurrences == 40);
  CHECK(direct.rows[0].histogram == summarized.rows[0].histogram);
  CHECK(direct.rows[0].min_s == summarized.rows[0].min_s);
  CHECK(direct.rows[0].max_s == summarized.rows[0].max_s);
  CHECK(direct.rows[0].failures ==
        std::map<std::string, std::int64_t>{{"Collision", 4}, {"LocationNotReached", 3}});
  CHECK(summarized.rows[0].failures ==
        std::map<std::string, std::int64_t>{{"Collision", 8}, {"LocationNotReached", 6}});
  CHECK(compute_stats(archive.get(), "NAVIGATE").rows.size() == 1);
  CHECK(compute_stats(archive.get(), "OTHER").rows.empty());
}

TEST_CASE("recorder stats: the histogram follows Equation 7.1", "[recorder][stats]") {
  ScratchDir dir;
  ManualClock clock;
  {
    RecorderOptions options;
    options.episode_db = dir / "episode.db";
    options.clock = clock.function();
    Recorder rec(std::move(options));
    // Durations 0, 1, ..., 10 s: step 1 s, bars 0..8 one each, the last bar 9 and 10.
    for (int d = 0; d <= 10; ++d) {
      auto scope = rec.begin_context("T");
      clock.now += d;
    }
    auto same = rec.begin_context("CONSTANT");
  }
  auto db = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  const auto table = compute_stats(db.get());
  REQUIRE(table.rows.size() == 2);
  const auto& constant = table.rows[0];
  CHECK(constant.task_type == "CONSTANT");
  CHECK(constant.histogram[0] == 1.0);  // max == min: all in bar 0
  const auto& t = table.rows[1];
  CHECK(t.min_s == 0);
  CHECK(t.max_s == 10);
  for (int i = 0; i < 9; ++i) CHECK(t.histogram[static_cast<std::size_t>(i)] == Approx(1.0 / 11));
  CHECK(t.histogram[9] == Approx(2.0 / 11));
}
