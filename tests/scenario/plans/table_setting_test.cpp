// Table-setting plans in small scenes of the real MuJoCo kitchen: a cup fetched from a counter
// and placed at its seat, the recorded hierarchy, a context constraint obeyed by plans that
// never received it, and determinism (the same seed gives a byte-identical task tree).
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "recorder/episode_data.h"
#include "recorder/export.h"
#include "scenario/plans/episode.h"
#include "test_episode.h"

namespace autoexp::scenario::plans {
namespace {

// The kitchen with one cup on the sink counter and the robot at the origin.
SceneSpec cup_on_counter() {
  SceneSpec spec;
  spec.objects.push_back(
      {"cup_0", "cup", "sink_area", {0.55, 2.05, 0.861}, 1.5708, true, "needed"});
  return spec;
}

// Mary's cup: to the right of and behind her plate, at seat 0 of the meal table.
Task cup_task(const std::string& at = "sink_area") {
  Task t;
  t.object = {"cup", "Cup"};
  t.destination.table = "meal_table";
  t.destination.seat = "meal_table_seat_0";
  t.destination.person = "mary";
  t.destination.regions = {"right", "behind"};
  (void)at;
  return t;
}

recorder::EpisodeData load(const std::filesystem::path& file) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open_v2(file.string().c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db(raw, sqlite3_close);
  const auto episodes = recorder::list_episodes(db.get());
  REQUIRE(episodes.size() == 1);
  return recorder::load_episode(db.get(), episodes.front().id);
}

EpisodeOptions small_episode(const std::filesystem::path& out, std::uint64_t seed) {
  EpisodeOptions o;
  o.seed = seed;
  o.out = out;
  o.variance = {{"attendants", {"mary"}}, {"dayoftheweek", "wednesday"}, {"mealtime", "breakfast"}};
  o.scene = cup_on_counter();
  o.tasks = std::vector<Task>{cup_task()};
  return o;
}

TEST_CASE("table setting: a cup is fetched from a counter and placed at its seat",
          "[plans][episode]") {
  test::TempDir dir("cup");
  EpisodeOptions options = small_episode(dir.path(), 3);
  // Only the left arm: a constraint of set-table that fetch and pick-up never receive.
  options.variance["allowed-arms"] = {"left"};
  std::vector<std::string> lines;
  options.progress = [&](const std::string& l) { lines.push_back(l); };
  const EpisodeResult result = run_episode(options);
  CHECK(lines == std::vector<std::string>{"world ready", "running"});
  INFO(result.tasks.dump());
  CHECK(result.outcome == "success");
  CHECK(result.tasks_placed == 1);
  const recorder::EpisodeData data = load(result.episode_db);
  CHECK(data.complete);
  CHECK(data.outcome == "success");
  // The hierarchy of Figure 7.5: set table > fetch and place > fetch (find, pick up) >
  // transport > place (put down).
  auto parent_type = [&](const recorder::ContextRecord& c) {
    for (const auto& p : data.contexts) {
      if (p.id == c.parent_id) return p.task_type;
    }
    return std::string();
  };
  auto ancestor = [&](const recorder::ContextRecord& c, const std::string& type) {
    std::int64_t id = c.parent_id;
    while (id != 0) {
      const auto& p = data.contexts.at(static_cast<std::size_t>(id - 1));
      if (p.task_type == type) return true;
      id = p.parent_id;
    }
    return false;
  };
  REQUIRE(test::find_context(data, "SettingATable"));
  CHECK(test::find_context(data, "SettingATable")->parent_id == 0);
  for (const auto& c : data.contexts) {
    if (c.task_type == "FetchAndPlace") CHECK(ancestor(c, "SettingATable"));
    if (c.task_type == "FetchingAnObject") CHECK(ancestor(c, "FetchAndPlace"));
    if (c.task_type == "FindingObjects") CHECK(parent_type(c) == "FetchingAnObject");
    if (c.task_type == "PickingUpAnObject") CHECK(ancestor(c, "FetchingAnObject"));
    if (c.task_type == "PuttingDownAnObject") CHECK(ancestor(c, "PlacingAnObject"));
    if (c.task_type == "TransportingAnObject") CHECK(ancestor(c, "FetchAndPlace"));
  }
  const auto* pick = test::find_context(data, "PickingUpAnObject");
  REQUIRE(pick);
  // The constraint was obeyed: every pick-up used the left arm, and recorded why it chose.
  for (const auto& p : data.parameters) {
    if (p.name == "arm" && p.kind == recorder::ParameterKind::kRtp) {
      CHECK(std::get<std::string>(p.value) == "left");
    }
  }
  for (const char* rtp :
       {"object-type", "arm", "grasp-type", "robot-object-distance", "robot-object-angle",
        "base-x-in-object", "torso-height", "container-state"}) {
    INFO(rtp);
    CHECK(test::find_parameter(data, pick->id, rtp));
  }
  const auto* place = test::find_context(data, "PlacingAnObject");
  REQUIRE(place);
  for (const auto& c : data.contexts) {
    if (c.task_type == "PlacingAnObject" && *c.success) place = &c;
  }
  CHECK(test::find_parameter(data, place->id, "placement-x"));
  // The failure taxonomy was written next to the episode.
  CHECK(std::filesystem::exists(dir.path() / "failure_taxonomy.json"));
}

TEST_CASE("table setting: the same seed gives a byte-identical task tree", "[plans][episode]") {
  test::TempDir a("det-a"), b("det-b");
  const EpisodeResult first = run_episode(small_episode(a.path(), 11));
  const EpisodeResult second = run_episode(small_episode(b.path(), 11));
  const std::string dot_a = recorder::export_dot(load(first.episode_db));
  const std::string dot_b = recorder::export_dot(load(second.episode_db));
  CHECK(dot_a.size() > 1000);
  CHECK(dot_a == dot_b);
  CHECK(first.outcome == second.outcome);
}

}  // namespace
}  // namespace autoexp::scenario::plans
