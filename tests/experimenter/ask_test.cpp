// `autoexp ask` on a real campaign archive of the deterministic test worker, whose rules are
// known: Milk is only ever in the fridge, cups never in drawers, grasps work from 0.45-0.8 m.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <unistd.h>

#include <set>

#include "experimenter/ask.h"
#include "experimenter/ask_cluster.h"
#include "morning_support.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::autoexp_binary;
using autoexp::experimenter::testing::morning_archive;
using autoexp::experimenter::testing::run_program;

namespace {

std::int64_t sql_int(const AskArchive& a, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  REQUIRE(sqlite3_prepare_v2(a.db(), sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(s) == SQLITE_ROW);
  const auto v = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  return v;
}

EpisodeInfo first_episode(const AskArchive& a, bool success) {
  for (const auto& e : a.episodes(a.campaign(std::nullopt).id))
    if (e.success == success && e.em_episode_id) return e;
  FAIL("no episode with success=" << success);
  return {};
}

}  // namespace

TEST_CASE("where-found: the fridge for milk, never a drawer for cups", "[ask]") {
  const AskArchive a(morning_archive());
  const auto milk = ask_where_found(a, {}, "Milk");
  REQUIRE(milk["found"].get<int>() > 0);
  REQUIRE(milk["locations"].size() == 1);
  CHECK(milk["locations"][0]["location"] == "fridge");
  CHECK(milk["task"] == "search-at-location");
  CHECK(milk["by_context"].contains("mealtime"));
  const auto cup = ask_where_found(a, {}, "cup");  // case-insensitive
  std::set<std::string> places;
  for (const auto& l : cup["locations"]) places.insert(l["location"]);
  CHECK_FALSE(places.count("drawer"));
  CHECK_FALSE(places.count("fridge"));
  CHECK(format_answer(cup).find("Where cup was found") != std::string::npos);
}

TEST_CASE("unknown objects and locations list the known ones", "[ask]") {
  const AskArchive a(morning_archive());
  try {
    ask_where_found(a, {}, "Teapot");
    FAIL("no error");
  } catch (const AskError& e) {
    const std::string m = e.what();
    CHECK(m.find("Teapot") != std::string::npos);
    CHECK(m.find("Cup") != std::string::npos);
    CHECK(m.find("Plate") != std::string::npos);
  }
  try {
    ask_where_to_stand(a, {}, "Cup", std::string("garage"));
    FAIL("no error");
  } catch (const AskError& e) {
    CHECK(std::string(e.what()).find("cupboard") != std::string::npos);
  }
  const auto r = run_program({autoexp_binary().string(), "ask", "--archive",
                              morning_archive().string(), "where-to-stand", "--object", "Teapot"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("known object types: ") != std::string::npos);
}

TEST_CASE("where-to-stand: clustered spots, the best within reach", "[ask]") {
  const AskArchive a(morning_archive());
  const auto answer = ask_where_to_stand(a, {}, "Plate", std::nullopt);
  CHECK(answer["task"] == "pick-up");
  CHECK(answer["frame"] == "object");
  const auto& spots = answer["clusters"];
  REQUIRE(!spots.empty());
  std::int64_t attempts = 0;
  for (const auto& s : spots) attempts += s["attempts"].get<std::int64_t>();
  CHECK(attempts == answer["overall"]["attempts"].get<std::int64_t>());
  // The worker's rule: 0.45..0.8 m works; the best spot is there and beats the average.
  const double best = spots[0]["distance"];
  CHECK(best > 0.4);
  CHECK(best < 0.85);
  CHECK(spots[0]["success_rate"].get<double>() >= answer["overall"]["success_rate"].get<double>());
  CHECK(format_answer(answer).find("spot") != std::string::npos);
}

TEST_CASE("hardest: failure rates by object, location and arm add up", "[ask]") {
  const AskArchive a(morning_archive());
  const auto answer = ask_hardest(a, {}, {"object", "location", "arm"});
  const auto& groups = answer["groups"];
  REQUIRE(groups.size() > 3);
  std::int64_t attempts = 0, failures = 0;
  double previous = 2;
  for (const auto& g : groups) {
    attempts += g["attempts"].get<std::int64_t>();
    failures += g["failures"].get<std::int64_t>();
    CHECK(g["failure_rate"].get<double>() <= previous);
    previous = g["failure_rate"];
  }
  CHECK(attempts == answer["attempts"].get<std::int64_t>());
  const auto campaign = a.campaign(std::nullopt).id;
  CHECK(failures == sql_int(a,
                            "SELECT count(*) FROM em_contexts WHERE task_type = 'pick-up' AND "
                            "success = 0 AND episode_id IN (SELECT em_episode_id FROM episodes "
                            "WHERE campaign_id = " +
                                std::to_string(campaign) + ")"));
  CHECK_THROWS_AS(ask_hardest(a, {}, {"colour"}), AskError);
}

TEST_CASE("what-happened tells every task in order, why-failed gives the chain", "[ask]") {
  const AskArchive a(morning_archive());
  const auto failed = first_episode(a, false);
  const auto story = ask_what_happened(a, failed.id);
  REQUIRE(story["steps"].size() == static_cast<std::size_t>(failed.task_count));
  CHECK(story["steps"][0]["task"] == "set-table");
  const std::string text = format_answer(story);
  CHECK(text.find("fetch-and-place") != std::string::npos);
  CHECK(text.find("FAILED") != std::string::npos);

  const auto why = ask_why_failed(a, failed.id);
  bool top = false;
  for (const auto& chain : why["failed_tasks"])
    if (!chain["recovered"].get<bool>()) {
      top = true;
      CHECK(chain["task"] == "set-table");
      CHECK(chain["thrown_here"][0]["class"] == "TableNotSet");
      CHECK(!chain["failed_subtasks"].empty());
    }
  CHECK(top);
  CHECK(format_answer(why).find("Failure chain") != std::string::npos);

  const auto ok = ask_why_failed(a, first_episode(a, true).id);
  CHECK(format_answer(ok).find("No task failed without being recovered") != std::string::npos);
  CHECK_THROWS_AS(ask_what_happened(a, 99999), AskError);
}

TEST_CASE("every question has --json on the command line", "[ask]") {
  const std::string archive = morning_archive().string();
  const std::string id = std::to_string(first_episode(AskArchive(archive), false).id);
  for (const std::vector<std::string>& q :
       {std::vector<std::string>{"where-to-stand", "--object", "Cup", "--location", "cupboard"},
        {"hardest", "--by", "object,arm"},
        {"where-found", "--object", "Knife"},
        {"what-happened", "--episode", id},
        {"why-failed", "--episode", id}}) {
    std::vector<std::string> argv = {autoexp_binary().string(), "ask", "--archive", archive};
    argv.insert(argv.end(), q.begin(), q.end());
    argv.push_back("--json");
    const auto r = run_program(argv);
    INFO(q[0] << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["question"] == q[0]);
  }
}

TEST_CASE("k-means picks separated clusters and is deterministic", "[ask]") {
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 10; ++i) {
    points.push_back({0.01 * i, 0, 0});
    points.push_back({5 + 0.01 * i, 5, 0});
  }
  const auto c = cluster_points(points, 5);
  CHECK(c.k == 2);
  CHECK(c.labels[0] != c.labels[1]);
  CHECK(cluster_points(points, 5).labels == c.labels);
}

TEST_CASE("an episode whose worker reported a failed outcome is not successful", "[ask]") {
  // The tablesetter ends set-table normally even when it gave tasks up; its verdict by ground
  // truth is the memory's outcome, which the supervisor stores as episodes.task_outcome.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autoexp-ask-outcome-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto copy = dir / "archive.db";
  {
    const AskArchive original(morning_archive());
    REQUIRE(sqlite3_exec(original.db(), ("VACUUM INTO '" + copy.string() + "'").c_str(), nullptr,
                         nullptr, nullptr) == SQLITE_OK);
  }
  std::int64_t target = 0;
  {
    const AskArchive a(copy);
    target = first_episode(a, true).id;
  }
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(copy.c_str(), &raw) == SQLITE_OK);
  const std::string sql = "UPDATE episodes SET task_outcome = 'failed: NotInRegion' WHERE id = " +
                          std::to_string(target);
  CHECK(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
  const AskArchive a(copy);
  for (const auto& e : a.episodes(a.campaign(std::nullopt).id)) {
    if (e.id == target) CHECK_FALSE(e.success);
    if (e.task_outcome == "success") CHECK(e.success);
  }
  std::filesystem::remove_all(dir);
}
