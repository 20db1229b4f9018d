// Table-setting plans in small scenes of the real MuJoCo kitchen: a cup fetched from a counter
// and placed at its seat, the recorded hierarchy, a context constraint obeyed by plans that
// never received it, a knife from a closed drawer (opened and closed again), an absent object
// (object-not-found, escalated and recorded), a blocked base pose, a dropped cup re-grasped,
// and determinism (the same seed gives a byte-identical task tree).
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "learners/model_version.h"
#include "recorder/episode_data.h"
#include "recorder/export.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/plans/episode.h"
#include "scenario/plans/table_setting.h"
#include "scenario/world/scene_sampler.h"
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

// A bowl for Mary's seat: no test scene has one, so searching for it finds nothing.
Task absent_bowl_task() {
  Task bowl;
  bowl.object = {"bowl", "Bowl"};
  bowl.destination = cup_task().destination;
  return bowl;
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

// The contexts of a type, in order.
std::vector<const recorder::ContextRecord*> contexts_of(const recorder::EpisodeData& data,
                                                        const std::string& type) {
  std::vector<const recorder::ContextRecord*> out;
  for (const auto& c : data.contexts) {
    if (c.task_type == type) out.push_back(&c);
  }
  return out;
}

const KitchenLayout& layout() {
  static const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  static const KitchenLayout l(kb);
  return l;
}

/// An episode with one object (`type`_0, Table 1.1b class `label`) at `at` in
/// `location`, the only place searched, to be put in seat region `region` of the cup task's
/// seat.
EpisodeOptions one_object_episode(const std::filesystem::path& out, std::uint64_t seed,
                                  const std::string& type, const std::string& label,
                                  const std::string& location, const Vec3& at,
                                  const std::string& region) {
  EpisodeOptions options = small_episode(out, seed);
  options.scene = SceneSpec{};
  options.scene->objects.push_back(
      {type + "_0", type, location, at, layout().region(location).yaw, true, "needed"});
  Task task;
  task.object = {type, label};
  task.destination = cup_task().destination;
  task.destination.regions = {region};
  options.tasks = std::vector<Task>{task};
  options.context = {{"search-locations", {location}}};
  return options;
}

/// A milk box on the fridge's top shelf, to go anywhere on the meal table; the robot starts
/// south of the fridge and only the top shelf is searched.
EpisodeOptions fridge_milk_episode(const std::filesystem::path& out) {
  EpisodeOptions options = small_episode(out, 3);
  options.scene = SceneSpec{};
  options.scene->robot_start = {-1.5, 0.6, M_PI};
  options.scene->objects.push_back(
      {"milk_box_0", "milk_box", "fridge_top_shelf", {-2.48, 0.69, 1.14}, 0.3, true, "needed"});
  Task milk;
  milk.object = {"milk_box", "MilkBox"};
  milk.destination = cup_task().destination;
  milk.destination.anywhere = true;
  milk.destination.regions = {};
  options.tasks = std::vector<Task>{milk};
  options.context = {{"search-locations", {"fridge_top_shelf"}}};
  return options;
}

TEST_CASE("table setting: a closed drawer is opened for a knife, searched, and closed again",
          "[plans][episode][drawer]") {
  test::TempDir dir("drawer");
  // Only the drawer is searched (a context constraint), so the test stays small.
  const EpisodeOptions options =
      one_object_episode(dir.path(), 5, "butter_knife", "ButterKnife", "island_drawer_left",
                         layout().region("island_drawer_left").pos, "left");
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto opened = contexts_of(data, "OpeningAContainer");
  const auto closed = contexts_of(data, "ClosingAContainer");
  REQUIRE(!opened.empty());
  CHECK(*opened.front()->success);
  REQUIRE(!closed.empty());
  // Closed again after the knife was taken out, and nothing is left open.
  CHECK(*closed.back()->success);
  CHECK(closed.back()->start_sim >= *opened.front()->end_sim);
  const auto* pick = test::find_context(data, "PickingUpAnObject");
  REQUIRE(pick);
  const auto* state = test::find_parameter(data, pick->id, "container-state");
  REQUIRE(state);
  CHECK(std::get<std::string>(state->value) == "open");
  CHECK(result.open_containers.empty());
  // (Whether the knife then reaches the table depends on the grasps the embodiment finds
  // into the drawer; the outcome is recorded either way.)
  CHECK(data.outcome == result.outcome);
}

/// The task types from the root down to context `c` of `data`, outermost first.
std::vector<std::string> task_chain(const recorder::EpisodeData& data,
                                    const recorder::ContextRecord& c) {
  std::vector<std::string> chain;
  for (const recorder::ContextRecord* at = &c; at;) {
    chain.insert(chain.begin(), at->task_type);
    const recorder::ContextRecord* parent = nullptr;
    for (const auto& p : data.contexts) {
      if (p.id == at->parent_id) parent = &p;
    }
    at = parent;
  }
  return chain;
}

TEST_CASE("table setting: a prototypical-experience strategy leaves the searched drawer open",
          "[plans][episode][drawer][prototypical]") {
  test::TempDir dir("pe-strategy");
  // A spoon in the front half of the sink's top drawer (picked up from above).
  auto spoon_in_drawer = [&](const std::string& out) {
    const KitchenLayout::Frame& inside = layout().region("drawer_sink_top");
    const Vec3 front{inside.pos[0], inside.pos[1] - 0.06, inside.pos[2]};
    return one_object_episode(dir.path() / out, 9, "spoon", "Spoon", "drawer_sink_top", front,
                              "right");
  };
  // Without models the drawer is closed right after the fetch, by an optional step.
  const EpisodeResult closing = run_episode(spoon_in_drawer("heuristic"));
  const recorder::EpisodeData heuristic = load(closing.episode_db);
  INFO(closing.tasks.dump());
  const auto searched = contexts_of(heuristic, kClosingSearchedContainers);
  REQUIRE(searched.size() == 1);
  REQUIRE(!heuristic.contexts.empty());
  // A prototypical experience in which that step is optional and takes time (Table 5.3
  // ranks the path without it first), as `autoexp learn` writes it.
  const std::vector<std::string> chain = task_chain(heuristic, *searched.front());
  nlohmann::json node = {{"node", static_cast<int>(chain.size()) - 1},
                         {"task", chain.back()},
                         {"instances", 3},
                         {"outcomes", {{"Success", 3}}},
                         {"duration-confidence", {6.0, 9.0}},
                         {"optional", true},
                         {"children", nlohmann::json::array()}};
  for (int i = static_cast<int>(chain.size()) - 2; i >= -1; --i) {
    nlohmann::json parent = {{"node", i},
                             {"task", i < 0 ? std::string() : chain[static_cast<std::size_t>(i)]},
                             {"instances", 3},
                             {"outcomes", {{"Success", 3}}},
                             {"duration-confidence", {0.0, 0.0}},
                             {"optional", false}};
    parent["children"] = nlohmann::json::array({node});
    node = parent;
  }
  const std::filesystem::path models = dir.path() / "models" / "v1";
  {
    learners::ModelDirectoryWriter writer(models);
    writer.write_json(
        "prototypical_experience.json",
        {{"format", "autoexp-prototypical-experience"}, {"version", 1}, {"root", node}});
    writer.finish({{"name", "v1"}});
  }
  // With it the drawer stays open until the table is set; the choice is an RTP.
  EpisodeOptions options = spoon_in_drawer("learned");
  options.models = models;
  const EpisodeResult learned = run_episode(options);
  const recorder::EpisodeData data = load(learned.episode_db);
  CHECK(contexts_of(data, kClosingSearchedContainers).empty());
  const auto* fetch = test::find_context(data, "FetchingAnObject");
  REQUIRE(fetch);
  const auto* left = test::find_parameter(data, fetch->id, "searched-containers");
  REQUIRE(left);
  CHECK(std::get<std::string>(left->value) == "left open");
  const auto closed = contexts_of(data, "ClosingAContainer");
  REQUIRE(!closed.empty());
  CHECK(closed.front()->start_sim >= *fetch->end_sim);
  CHECK(learned.open_containers.empty());
  // A context that requires closing wins over the strategy.
  EpisodeOptions required = spoon_in_drawer("required");
  required.models = models;
  required.context["close-containers"] = true;
  const recorder::EpisodeData closed_again = load(run_episode(required).episode_db);
  CHECK(contexts_of(closed_again, kClosingSearchedContainers).size() == 1);
}

TEST_CASE("table setting: a spoon between two knives in a drawer is picked up from above",
          "[plans][episode][drawer][cutlery]") {
  test::TempDir dir("cutlery");
  EpisodeOptions options = small_episode(dir.path(), 9);
  // Side by side, 6 cm apart (2 cm between their edges), in the front half of the sink's top drawer
  // (what comes out of the counter when it is opened).
  const KitchenLayout::Frame& inside = layout().region("drawer_sink_top");
  const Vec3 front{inside.pos[0], inside.pos[1] - 0.06, inside.pos[2]};
  const double yaw = inside.yaw;
  auto beside = [&](double offset) {
    return Vec3{front[0] - std::sin(yaw) * offset, front[1] + std::cos(yaw) * offset, front[2]};
  };
  options.scene = SceneSpec{};
  options.scene->objects.push_back(
      {"spoon_0", "spoon", "drawer_sink_top", front, yaw, true, "needed"});
  options.scene->objects.push_back(
      {"fish_knife_0", "fish_knife", "drawer_sink_top", beside(0.06), yaw, true, "clutter"});
  options.scene->objects.push_back(
      {"fish_knife_1", "fish_knife", "drawer_sink_top", beside(-0.06), yaw, true, "clutter"});
  Task spoon;
  spoon.object = {"spoon", "Spoon"};
  spoon.destination = cup_task().destination;
  spoon.destination.regions = {"right"};
  options.tasks = std::vector<Task>{spoon};
  options.context = {{"search-locations", {"drawer_sink_top"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  std::string failures;
  for (const auto& f : data.failures) failures += f.failure_class + ": " + f.message + "\n";
  INFO(failures);
  // The fingers pass between the knives and stop above the drawer's floor: the first grasp
  // tried succeeds.
  const auto picks = contexts_of(data, "PickingUpAnObject");
  REQUIRE(!picks.empty());
  CHECK(*picks.front()->success);
  for (const auto& f : data.failures) {
    CHECK(f.message.find("touches fish_knife") == std::string::npos);
    CHECK(f.message.find("finger_link touches drawer_sink_top") == std::string::npos);
  }
}

TEST_CASE("table setting: an absent object gives object-not-found, escalated and recorded",
          "[plans][episode][absent]") {
  test::TempDir dir("absent");
  EpisodeOptions options = small_episode(dir.path(), 7);
  Task bowl;
  bowl.object = {"bowl", "Bowl"};
  bowl.destination = cup_task().destination;
  bowl.destination.regions = {"center"};
  options.tasks = std::vector<Task>{bowl};
  options.context = {{"search-locations", {"island_right", "sink_area"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  CHECK(result.outcome == "failed: ObjectNotFound");
  REQUIRE(result.tasks.size() == 1);
  CHECK(result.tasks[0]["failure"] == "ObjectNotFound");
  CHECK(result.tasks_placed == 0);
  const recorder::EpisodeData data = load(result.episode_db);
  CHECK(data.outcome == "failed: ObjectNotFound");
  // Both places were inspected (each looked at twice), nothing was picked up.
  CHECK(test::count_contexts(data, "InspectingLocation") == 2);
  CHECK(test::count_contexts(data, "PickingUpAnObject") == 0);
  // Thrown by perception, rethrown (escalated) by the failure handling of the search and of
  // fetch-and-place, caught and given up by set-table.
  std::map<std::int64_t, const recorder::ContextRecord*> by_id;
  for (const auto& c : data.contexts) by_id[c.id] = &c;
  auto owner = [&](std::int64_t id) {
    const auto* c = by_id.at(id);
    return c->task_type == "WithFailureHandling" ? by_id.at(c->parent_id)->task_type : c->task_type;
  };
  int thrown_by_perception = 0;
  for (const auto& f : data.failures) {
    CHECK(f.failure_class == "ObjectNotFound");
    thrown_by_perception += by_id.at(f.context_id)->task_type == "PerceivingObjects";
  }
  CHECK(thrown_by_perception == 4);
  std::set<std::string> rethrown_by, caught_by;
  for (const auto& h : data.failure_handling) {
    (h.action == recorder::FailureAction::kRethrown ? rethrown_by : caught_by)
        .insert(owner(h.context_id));
  }
  CHECK(rethrown_by.count("FindingObjects"));
  CHECK(rethrown_by.count("FetchAndPlace"));
  CHECK(caught_by.count("SettingATable"));
  const auto* fetch_and_place = test::find_context(data, "FetchAndPlace");
  REQUIRE(fetch_and_place);
  CHECK_FALSE(*fetch_and_place->success);
  CHECK(fetch_and_place->failure_class == "ObjectNotFound");
  CHECK(*test::find_context(data, "SettingATable")->success);
}

TEST_CASE(
    "table setting: a cup not picked up is fetched once more where it was seen, then others "
    "are searched for",
    "[plans][episode][same-instance]") {
  test::TempDir dir("same-instance");
  EpisodeOptions options = small_episode(dir.path(), 3);
  // No arm may grasp (a context constraint): every pick-up fails, quickly.
  options.context = {{"search-locations", {"sink_area"}}, {"valid-arms", {"none"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  CHECK(result.tasks_placed == 0);
  const recorder::EpisodeData data = load(result.episode_db);
  auto searched_in = [&](const recorder::ContextRecord& fetch) {
    for (const auto& c : data.contexts) {
      if (c.task_type == "FindingObjects" && c.parent_id == fetch.id) return true;
    }
    return false;
  };
  std::vector<const recorder::ContextRecord*> fetches;
  for (const auto& c : data.contexts) {
    if (c.task_type == "FetchingAnObject") fetches.push_back(&c);
  }
  REQUIRE(fetches.size() == 3);
  CHECK(searched_in(*fetches[0]));        // found by the search,
  CHECK_FALSE(searched_in(*fetches[1]));  // fetched once more where it was seen,
  CHECK(searched_in(*fetches[2]));        // then another cup looked for: none
  bool only_excluded = false;
  for (const auto& f : data.failures) {
    only_excluded = only_excluded || f.message.find("only excluded instances of cup") == 0;
  }
  CHECK(only_excluded);
  for (const auto* f : fetches) CHECK_FALSE(*f->success);
}

TEST_CASE("table setting: a place looked into once is searched again when the search found nothing",
          "[plans][episode][second-round]") {
  // One look per place (as when learning escalated looking again), and the cup on the sink
  // counter unseen at the first look (its geoms hidden from the camera's rays until the robot
  // has been at the counter and left it). The first round misses it at the counter and at the
  // island; the second round finds it at the counter.
  test::TempDir dir("second-round");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.plan.search_retries = 0;
  options.context = {{"search-locations", {"sink_area", "island_right"}}};
  std::vector<std::pair<int, int>> hidden;  // (geom, its group)
  bool was_near = false, shown = false;
  options.on_step = [&](World& world) {
    mjModel* m = world.model();
    const int body = world.object_body("cup_0");
    if (hidden.empty() && !shown) {
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_bodyid[g] != body && m->body_parentid[m->geom_bodyid[g]] != body) continue;
        hidden.emplace_back(g, m->geom_group[g]);
        m->geom_group[g] = 5;  // no perception ray sees group 5
      }
    }
    const Vec3 base = world.base_pose();
    const Vec3 cup = world.object_pose("cup_0").position;
    const double d = std::hypot(base[0] - cup[0], base[1] - cup[1]);
    was_near = was_near || d < 1.2;
    if (was_near && d > 1.8 && !shown) {
      for (const auto& [g, group] : hidden) m->geom_group[g] = static_cast<mjtByte>(group);
      shown = true;
    }
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  CHECK(shown);
  const recorder::EpisodeData data = load(result.episode_db);
  std::vector<std::string> inspected;
  for (const auto* c : contexts_of(data, "InspectingLocation")) {
    const auto* where = test::find_parameter(data, c->id, "location");
    REQUIRE(where);
    inspected.push_back(std::get<std::string>(where->value) + (*c->success ? "+" : "-"));
  }
  CHECK(inspected == std::vector<std::string>{"sink_area-", "island_right-", "sink_area+"});
  CHECK(test::count_contexts(data, "PickingUpAnObject") >= 1);
}

TEST_CASE("table setting: a drawer that did not open is tried again when the search found nothing",
          "[plans][episode][second-round][drawer]") {
  // The drawer is held shut (its damping raised a thousandfold) until the robot, having
  // failed to open it, has gone on to the sink: the second round comes back to it, opens it
  // and finds the knife.
  test::TempDir dir("second-round-drawer");
  EpisodeOptions options =
      one_object_episode(dir.path(), 5, "butter_knife", "ButterKnife", "island_drawer_left",
                         layout().region("island_drawer_left").pos, "left");
  options.context = {{"search-locations", {"island_drawer_left", "sink_area"}}};
  bool was_near = false, released = false;
  double damping = -1;
  options.on_step = [&](World& world) {
    if (released) return;
    mjModel* m = world.model();
    const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "island_drawer_left_joint")];
    if (damping < 0) {
      damping = m->dof_damping[dof];
      m->dof_damping[dof] = 1000 * damping;
    }
    const Vec3 base = world.base_pose();
    const Vec3 handle = world.site_pose("island_drawer_left_handle_site").position;
    const double d = std::hypot(base[0] - handle[0], base[1] - handle[1]);
    was_near = was_near || d < 1.0;
    released = was_near && d > 2.0;
    if (released) m->dof_damping[dof] = damping;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  CHECK(released);
  const recorder::EpisodeData data = load(result.episode_db);
  std::vector<std::string> inspected;
  for (const auto* c : contexts_of(data, "InspectingLocation")) {
    const auto* where = test::find_parameter(data, c->id, "location");
    REQUIRE(where);
    inspected.push_back(std::get<std::string>(where->value) + (*c->success ? "+" : "-"));
  }
  // (What the fetch makes of the knife then is not this test's.)
  REQUIRE(inspected.size() >= 3);
  inspected.resize(3);
  CHECK(inspected ==
        std::vector<std::string>{"island_drawer_left-", "sink_area-", "island_drawer_left+"});
}

TEST_CASE("table setting: an absent object looked for once per place is looked for twice",
          "[plans][episode][absent][second-round]") {
  test::TempDir dir("absent-once");
  EpisodeOptions options = small_episode(dir.path(), 7);
  options.plan.search_retries = 0;
  options.tasks = std::vector<Task>{absent_bowl_task()};
  options.context = {{"search-locations", {"island_right", "sink_area"}}};
  const EpisodeResult result = run_episode(options);
  CHECK(result.outcome == "failed: ObjectNotFound");
  const recorder::EpisodeData data = load(result.episode_db);
  // Two rounds of one look each, then the search gives up: it does not go round for ever.
  CHECK(test::count_contexts(data, "InspectingLocation") == 4);
  CHECK(test::count_contexts(data, "PerceivingObjects") == 4);
}

TEST_CASE("table setting: a drawer searched in vain is closed with the knife that lies in it",
          "[plans][episode][drawer][riding]") {
  // The knife rides in the drawer: the planning scene must not keep it where it lay, or the
  // closing drawer (and the hand at its handle) runs into it.
  test::TempDir dir("drawer-riding");
  EpisodeOptions options =
      one_object_episode(dir.path(), 5, "butter_knife", "ButterKnife", "drawer_sink_top",
                         layout().region("drawer_sink_top").pos, "left");
  options.tasks = std::vector<Task>{absent_bowl_task()};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto opened = contexts_of(data, "OpeningAContainer");
  const auto closed = contexts_of(data, "ClosingAContainer");
  REQUIRE(!opened.empty());
  REQUIRE(*opened.front()->success);
  REQUIRE(!closed.empty());
  CHECK(*closed.front()->success);
  CHECK(result.open_containers.empty());
}

TEST_CASE("table setting: a fridge door the arm cannot take all the way shuts itself",
          "[plans][episode][fridge][partly-closed]") {
  // Searched in vain for a bowl, the fridge is closed again. Following the door round its
  // hinge the arm cannot take it the last part of the way from where it stands (base against
  // the fridge): without its cam hinge it had to be grasped again from there. Let go below
  // its self-closing degree, it shuts itself: one closing, done.
  test::TempDir dir("fridge-close");
  EpisodeOptions options = fridge_milk_episode(dir.path());
  options.tasks = std::vector<Task>{absent_bowl_task()};
  options.context = {{"search-locations", {"fridge_bottom_shelf"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto closed = contexts_of(data, "ClosingAContainer");
  REQUIRE(closed.size() == 1);
  CHECK(*closed.front()->success);
  for (const auto& f : data.failures) CHECK(f.message.find("close-container") == std::string::npos);
  CHECK(test::count_contexts(data, "CleaningUp") >= 1);
  CHECK(result.open_containers.empty());
}

TEST_CASE("table setting: the bottom drawer's low handle is reached with the torso down",
          "[plans][episode][drawer][low-handle]") {
  // Opened and searched: the cup is seen. (Picking it up from down there is still out of the
  // arm's reach, and a knife lying flat in it is hidden from the camera by the drawer above.)
  test::TempDir dir("low-drawer");
  EpisodeOptions options = one_object_episode(dir.path(), 5, "cup", "Cup", "drawer_sink_bottom",
                                              layout().region("drawer_sink_bottom").pos, "right");
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto opened = contexts_of(data, "OpeningAContainer");
  REQUIRE(!opened.empty());
  CHECK(*opened.front()->success);
  const auto* inspect = test::find_context(data, "InspectingLocation");
  REQUIRE(inspect);
  CHECK(*inspect->success);
}

TEST_CASE("table setting: a knife unseen in an open drawer is looked for from over it",
          "[plans][episode][drawer][look-in]") {
  // Lying flat close behind the drawer's front, a knife is hidden by the front from where the
  // opening left the robot (campaign 13, episode 65: 0.68 m back, no ray reached it). Here it
  // is hidden (its geoms out of the camera's ray groups) while the robot's centre is more than
  // 0.45 m from the handle: the second look, from over the drawer, finds it.
  test::TempDir dir("drawer-look");
  EpisodeOptions options =
      one_object_episode(dir.path(), 5, "butter_knife", "ButterKnife", "island_drawer_left",
                         layout().region("island_drawer_left").pos, "left");
  std::vector<std::pair<int, int>> geoms;  // (geom, its group)
  double nearest = 1e9;
  std::vector<std::pair<double, double>> track;
  options.on_step = [&](World& world) {
    mjModel* m = world.model();
    if (geoms.empty()) {
      const int body = world.object_body("butter_knife_0");
      for (int g = 0; g < m->ngeom; ++g)
        if (m->body_rootid[m->geom_bodyid[g]] == body) geoms.emplace_back(g, m->geom_group[g]);
    }
    const Vec3 base = world.base_pose();
    const Vec3 handle = world.site_pose("island_drawer_left_handle_site").position;
    const double d = std::hypot(base[0] - handle[0], base[1] - handle[1]);
    if (world.is_open("island_drawer_left")) nearest = std::min(nearest, d);
    track.emplace_back(world.time(), d);
    for (const auto& [g, group] : geoms) m->geom_group[g] = d > 0.45 ? 5 : group;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  INFO("nearest to the open drawer's handle: " << nearest);
  const recorder::EpisodeData data = load(result.episode_db);
  const auto looks = contexts_of(data, "PerceivingObjects");
  std::ostringstream seen_from;
  for (const auto* l : looks) {
    double dl = 0;
    for (const auto& [t, d] : track)
      if (t <= l->start_sim) dl = d;
    seen_from << l->start_sim << ": " << dl << (*l->success ? " seen; " : " unseen; ");
  }
  INFO(seen_from.str());
  REQUIRE(looks.size() >= 2);
  CHECK_FALSE(*looks[0]->success);
  CHECK(*looks[1]->success);
  const auto* inspect = test::find_context(data, "InspectingLocation");
  REQUIRE(inspect);
  CHECK(*inspect->success);
}

TEST_CASE("table setting: a blocked base pose is handled by another sample",
          "[plans][episode][blocked]") {
  test::TempDir dir("blocked");
  EpisodeOptions options = small_episode(dir.path(), 3);
  // The task says where to stand to grasp the cup, but a laundry basket (a floor obstacle the
  // semantic map does not know) stands there.
  const ObjectInstance cup = options.scene->objects.front();
  const double bx = cup.position[0], by = cup.position[1] - 0.70;
  options.object_properties = {{"cup", {{"base-pose", {{"x", bx}, {"y", by}}}}}};
  options.scene->objects.push_back({"laundry_basket_0",
                                    "laundry_basket",
                                    "floor",
                                    {bx + 0.45, by, 0.0005},
                                    0.0,
                                    true,
                                    "obstacle"});
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto* fetch = test::find_context(data, "FetchingAnObject");
  REQUIRE(fetch);
  // The first navigation of the fetch went to the task's pose and failed; a later one worked.
  std::vector<const recorder::ContextRecord*> drives;
  std::function<void(std::int64_t)> collect = [&](std::int64_t parent) {
    for (const auto& c : data.contexts) {
      if (c.parent_id != parent) continue;
      if (c.task_type == "FindingObjects") continue;
      if (c.task_type == "Navigate") drives.push_back(&c);
      collect(c.id);
    }
  };
  collect(fetch->id);
  REQUIRE(drives.size() >= 2);
  CHECK_FALSE(*drives.front()->success);
  CHECK(drives.front()->failure_class == "LocationNotReached");
  // Another sample was reached and the fetch went on to pick up from there.
  const auto reached = std::find_if(drives.begin() + 1, drives.end(),
                                    [](const recorder::ContextRecord* c) { return *c->success; });
  REQUIRE(reached != drives.end());
  bool picked_after = false;
  for (const auto& c : data.contexts) {
    picked_after =
        picked_after || (c.task_type == "PickingUpAnObject" && c.start_sim >= *(*reached)->end_sim);
  }
  CHECK(picked_after);
  bool task_source = false;
  for (const auto& p : data.parameters) {
    if (p.name == "base-source" && std::holds_alternative<std::string>(p.value) &&
        std::get<std::string>(p.value) == "task") {
      task_source = true;
    }
  }
  CHECK(task_source);
}

TEST_CASE("table setting: a cup dropped during transport is found and re-grasped",
          "[plans][episode][dropped]") {
  test::TempDir dir("dropped");
  EpisodeOptions options = small_episode(dir.path(), 3);
  // The grasp gives way once, 0.4 m into the drive to the table (a world event).
  std::optional<Vec3> grasped_at;
  bool dropped = false;
  options.on_step = [&](World& world) {
    if (dropped) return;
    mjModel* m = world.model();
    const int cup = mj_name2id(m, mjOBJ_BODY, "cup_0");
    for (int e = 0; e < m->neq; ++e) {
      if (m->eq_type[e] != mjEQ_WELD || !m->eq_active[e]) continue;
      if (m->eq_obj1id[e] != cup && m->eq_obj2id[e] != cup) continue;
      // The hand holds the cup (the embodiment's grasp weld).
      const Vec3 base = world.base_pose();
      if (!grasped_at) grasped_at = base;
      if (std::hypot(base[0] - (*grasped_at)[0], base[1] - (*grasped_at)[1]) > 0.4) {
        m->eq_active[e] = 0;
        dropped = true;
      }
    }
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  REQUIRE(dropped);
  const recorder::EpisodeData data = load(result.episode_db);
  const auto* transport = test::find_context(data, "TransportingAnObject");
  REQUIRE(transport);
  bool lost = false;
  for (const auto& f : data.failures) lost = lost || f.failure_class == "ObjectLost";
  CHECK(lost);
  // The re-grasp is a fetch inside the transport.
  int fetches_inside = 0;
  for (const auto& c : data.contexts) {
    if (c.task_type != "FetchingAnObject") continue;
    for (std::int64_t id = c.parent_id; id != 0;
         id = data.contexts.at(static_cast<std::size_t>(id - 1)).parent_id) {
      if (id == transport->id) ++fetches_inside;
    }
  }
  CHECK(fetches_inside == 1);
  // The re-grasp searched for the cup where it fell (near the robot) before anything else.
  const auto* regrasp = test::find_context(data, "PerceivingObjects");
  for (const auto& c : data.contexts) {
    if (c.task_type == "PerceivingObjects" && c.parent_id != 0 &&
        c.start_sim > transport->start_sim) {
      regrasp = &c;
      break;
    }
  }
  REQUIRE(regrasp);
  CHECK(*regrasp->success);
}

TEST_CASE("table setting: a full episode (Mary, Wednesday breakfast) runs to its end",
          "[plans][episode][full]") {
  test::TempDir dir("full");
  EpisodeOptions options;
  options.seed = 1;
  options.out = dir.path();
  options.variance = {
      {"attendants", {"mary"}}, {"dayoftheweek", "wednesday"}, {"mealtime", "breakfast"}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  CHECK(result.problem["attendants"] == nlohmann::json{"mary"});
  REQUIRE(result.tasks_total >= 2);  // Mary's breakfast: several objects
  REQUIRE(static_cast<int>(result.tasks.size()) == result.tasks_total);
  const recorder::EpisodeData data = load(result.episode_db);
  CHECK(data.complete);
  CHECK(data.outcome == result.outcome);
  // Every task is tried, except by a robot boxed in by doors it could not close again: it
  // gives the rest up untried (location-not-reached). Containers are closed at the end (and
  // before each retry of a boxed-in robot).
  int untried = 0;
  for (const auto& f : data.failures) {
    if (f.message.rfind("boxed in: the task is given up untried", 0) == 0) ++untried;
  }
  CHECK(test::count_contexts(data, "FetchAndPlace") + untried >= result.tasks_total);
  CHECK(test::count_contexts(data, "ClosingContainers") >= 1);
  // Every context ended; the root is set-table; the kitchen is in the metadata.
  for (const auto& c : data.contexts) CHECK(c.end_sim.has_value());
  CHECK(test::find_context(data, "SettingATable")->parent_id == 0);
  bool scene = false;
  for (const auto& [key, value] : data.metadata) scene = scene || key == "scene";
  CHECK(scene);
  for (const auto& t : result.tasks) {
    CHECK(t["placed"].get<bool>() == t["failure"].get<std::string>().empty());
  }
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

TEST_CASE("table setting: a milk box on the fridge's top shelf is seen past the open door",
          "[plans][episode][fridge]") {
  // The door is hinged at its south edge and swings out to the south, where the robot stands
  // to open it; from there the door hides the shelves. Only the top shelf is searched.
  test::TempDir dir("fridge");
  EpisodeOptions options = fridge_milk_episode(dir.path());
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto opened = contexts_of(data, "OpeningAContainer");
  REQUIRE(!opened.empty());
  REQUIRE(*opened.front()->success);
  // Found at the first look after opening: no object-not-found at the fridge.
  const auto seen = contexts_of(data, "PerceivingObjects");
  REQUIRE(!seen.empty());
  CHECK(*seen.front()->success);
  const auto* inspect = test::find_context(data, "InspectingLocation");
  REQUIRE(inspect);
  CHECK(*inspect->success);
}

TEST_CASE("table setting: a drawer left open behind the robot is closed to open the fridge",
          "[plans][episode][fridge][open-drawer]") {
  // The island's left drawer stands pulled out (searched and left open by an earlier task):
  // the robot at the fridge's handle has it at its back, and opening the door, which swings
  // towards the robot, needs the floor the drawer covers. The opening closes the drawer and
  // tries again instead of giving the fridge up — at once, the failure naming the drawer,
  // without first grasping the door again where it stopped (campaign 23: two failed opens).
  test::TempDir dir("fridge-drawer");
  EpisodeOptions options = fridge_milk_episode(dir.path());
  bool opened_drawer = false;
  options.on_step = [&](World& world) {
    if (opened_drawer) return;
    world.set_opening_degree("island_drawer_left", 1.0);
    opened_drawer = true;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto opened = contexts_of(data, "OpeningAContainer");
  // The first time the fridge opens (the milk box may be put back into it later).
  const auto first_open =
      std::find_if(opened.begin(), opened.end(), [](const auto* c) { return *c->success; });
  REQUIRE(first_open != opened.end());
  CHECK(first_open - opened.begin() == 1);
  std::string failures;
  for (const auto& f : data.failures) failures += f.message + "\n";
  CHECK_THAT(failures, Catch::Contains("touches island_drawer_left"));
  const auto* inspect = test::find_context(data, "InspectingLocation");
  REQUIRE(inspect);
  CHECK(*inspect->success);
}

TEST_CASE("table setting: the cup the task names is the one picked up, not its neighbour",
          "[plans][episode][instance]") {
  // Two cups side by side; the task names the second and where it is. From the grasp pose
  // perception sees both (the first one first): the fetch must stay with the named one.
  test::TempDir dir("instance");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.scene->objects.push_back(
      {"cup_1", "cup", "sink_area", {0.75, 2.05, 0.861}, 1.5708, true, "needed"});
  options.object_properties = {
      {"cup",
       {{"name", "cup_1"},
        {"pose", {{"x", 0.75}, {"y", 2.05}, {"z", 0.861}, {"yaw", 1.5708}}},
        {"location", "sink_area"}}}};
  double lifted_0 = 0, lifted_1 = 0;
  options.on_step = [&](World& world) {
    lifted_0 = std::max(lifted_0, world.object_pose("cup_0").position[2] - 0.861);
    lifted_1 = std::max(lifted_1, world.object_pose("cup_1").position[2] - 0.861);
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  REQUIRE(test::find_context(data, "PickingUpAnObject"));
  CHECK(lifted_0 < 0.02);
  CHECK(lifted_1 > 0.05);
}

TEST_CASE("table setting: a cup that cannot go to its seat is set down on the table, not dropped",
          "[plans][episode][set-down]") {
  // A vase stands in the cup's region at seat 0 (right of and behind the plate), and the
  // robot may use only its left arm (the one holding the cup), so it cannot move the vase:
  // NoPlacementPose. The fetch-and-place gives up on this cup, and the robot sets it down
  // free on the table instead of opening its hand where it stands.
  test::TempDir dir("set-down");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.variance["allowed-arms"] = {"left"};
  options.scene->objects.push_back(
      {"vase_0", "vase", "meal_table", {1.435, -1.65, 0.7405}, 0.0, false, "clutter"});
  options.context = {{"search-locations", {"sink_area"}}};
  double lowest = 10;
  bool lifted = false;
  options.on_step = [&](World& world) {
    const double z = world.object_pose("cup_0").position[2];
    lifted = lifted || z > 0.9;
    if (lifted) lowest = std::min(lowest, z);
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  REQUIRE(lifted);
  const recorder::EpisodeData data = load(result.episode_db);
  const auto placing = contexts_of(data, "PlacingAnObject");
  REQUIRE(placing.size() >= 2);
  CHECK(placing.front()->failure_class == "NoPlacementPose");
  CHECK(*placing.back()->success);
  // On the table top (0.74 m), never on the floor; standing.
  CHECK(lowest > 0.7);
  CHECK(result.tasks.at(0).at("placed") == false);
}

TEST_CASE("table setting: a cup whose put-down failed is fetched again, not excluded",
          "[plans][episode][refetch]") {
  // Every put-down counts as failed (a tolerance of zero: "came to rest 0.00x m from its
  // put-down pose", naming the cup, as the knife 2.4 cm off in campaign 18's episode 202).
  // The fetch-and-place's retry finds the cup where it came to rest and takes it again —
  // before, it excluded that instance and searched the kitchen for another, of which there is
  // none.
  test::TempDir dir("refetch");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.process.placement_tolerance = 0.0;
  options.context = {{"search-locations", {"sink_area", "meal_table"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  int fetched = 0;
  for (const auto* c : contexts_of(data, "FetchingAnObject")) fetched += *c->success ? 1 : 0;
  CHECK(fetched == 2);
  for (const auto& f : data.failures) {
    CHECK(f.message.find("only excluded instances") == std::string::npos);
  }
}

TEST_CASE("table setting: a napkin holder in the cup's region is moved out of the way first",
          "[plans][episode][clear-seat]") {
  // The holder stands where the cup goes: the free arm takes it to a free spot on the table
  // outside the seat areas, then the cup is put down in its region.
  test::TempDir dir("clear-seat");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.scene->objects.push_back({"napkin_holder_0",
                                    "napkin_holder",
                                    "meal_table",
                                    {1.435, -1.65, 0.7405},
                                    0.0,
                                    false,
                                    "clutter"});
  options.context = {{"search-locations", {"sink_area"}}};
  std::optional<Vec3> holder_at;  // where the holder is at the last step
  options.on_step = [&](World& world) {
    holder_at = world.object_pose("napkin_holder_0").position;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  bool fetched_holder = false;
  for (const auto& c : data.contexts) {
    if (c.task_type != "FetchingAnObject") continue;
    const auto* type = test::find_parameter(data, c.id, "object-type");
    fetched_holder = fetched_holder ||
                     (type && std::get<std::string>(type->value) == "napkin_holder" && *c.success);
  }
  CHECK(fetched_holder);
  CHECK(result.tasks.at(0).at("placed") == true);
  CHECK(result.tasks.at(0).at("in-region") == true);
  // On the table, away from the seat (seat 0's area: y -1.72 .. -1.32 around x 1.65).
  REQUIRE(holder_at);
  CHECK((*holder_at)[2] > 0.7);
  CHECK(std::hypot((*holder_at)[0] - 1.435, (*holder_at)[1] + 1.65) > 0.15);
}

TEST_CASE("table setting: a cup whose region a newspaper covers is put down on the newspaper",
          "[plans][episode][stand-on]") {
  // The newspaper (1.2 cm thin) lies over the whole of the cup's region at seat 0: it takes
  // no room, the cup stands on it. (Before, the seat counted as full: NoPlacementPose for a
  // tenth of all tasks, and the cup was set down elsewhere.)
  test::TempDir dir("stand-on");
  EpisodeOptions options = small_episode(dir.path(), 3);
  options.scene->objects.push_back(
      {"newspaper_0", "newspaper", "meal_table", {1.44, -1.65, 0.7405}, 0.0, false, "clutter"});
  options.context = {{"search-locations", {"sink_area"}}};
  double newspaper_top = 0;
  std::optional<Vec3> cup_at;  // where the cup is at the last step
  options.on_step = [&](World& world) {
    newspaper_top = world.object_pose("newspaper_0").position[2] + 0.012;
    cup_at = world.object_pose("cup_0").position;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  for (const auto& f : data.failures) CHECK(f.failure_class != "NoPlacementPose");
  CHECK(result.tasks.at(0).at("placed") == true);
  CHECK(result.tasks.at(0).at("in-region") == true);
  // On the newspaper, not pressed into it or beside it.
  REQUIRE(cup_at);
  CHECK((*cup_at)[2] > newspaper_top - 0.003);
  CHECK(std::abs((*cup_at)[0] - 1.44) < 0.15);
  CHECK(std::abs((*cup_at)[1] + 1.65) < 0.11);
}

TEST_CASE("table setting: a spot on the table out of reach from any floor gives way to the next",
          "[plans][episode][placing]") {
  // The milk box goes anywhere free on the meal table, outside the seat areas: spots in the
  // middle of the table lie out of the arm's reach from any free floor. The placing moves on
  // to the next spot instead of failing there.
  test::TempDir dir("anywhere");
  EpisodeOptions options = small_episode(dir.path(), 1);
  options.scene = SceneSpec{};
  options.scene->objects.push_back(
      {"milk_box_0", "milk_box", "island_right", {-0.3, -0.59, 0.9205}, 1.5708, true, "needed"});
  options.scene->chairs = {{1.65, -0.12, 0.0}, {2.35, -0.12, 0.0}};  // pulled out 1 m
  Task milk;
  milk.object = {"milk_box", "MilkBox"};
  milk.destination = cup_task().destination;
  milk.destination.regions = {};
  milk.destination.anywhere = true;
  options.tasks = std::vector<Task>{milk};
  options.context = {{"search-locations", {"island_right"}}};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  const auto placing = contexts_of(data, "PlacingAnObject");
  REQUIRE(placing.size() == 1);
  int passed_over = 0;
  for (const auto& f : data.failures) {
    if (f.failure_class == "SolutionsExhausted" &&
        f.message.find("no base pose to approach") != std::string::npos) {
      ++passed_over;
    }
  }
  CHECK(passed_over >= 1);
  CHECK(*placing.front()->success);
  CHECK(result.tasks.at(0).at("placed") == true);
}

TEST_CASE("table setting: a drawer standing open below the counter is closed to reach the cup",
          "[plans][episode][open-drawer]") {
  // The sink counter's top drawer stands open (left so by an earlier task): it covers the
  // floor from which the cup on the counter above is within reach. The fetch closes it and
  // then finds a base pose, instead of failing with no base pose for the cup.
  test::TempDir dir("open-drawer");
  const KitchenLayout::Frame& counter = layout().region("sink_counter_middle");
  EpisodeOptions options =
      one_object_episode(dir.path(), 3, "cup", "Cup", "sink_counter_middle",
                         {counter.pos[0], counter.pos[1] - 0.05, counter.pos[2]}, "right");
  bool opened = false;
  options.on_step = [&](World& world) {
    if (opened) return;
    world.set_opening_degree("drawer_sink_top", 1.0);
    opened = true;
  };
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  for (const auto& f : data.failures) {
    CHECK_FALSE(f.message.rfind("no base pose for cup", 0) == 0);
  }
  const auto closed = contexts_of(data, "ClosingAContainer");
  REQUIRE(!closed.empty());
  CHECK(*closed.front()->success);
  const auto* pick = test::find_context(data, "PickingUpAnObject");
  REQUIRE(pick);
  CHECK(pick->start_sim > *closed.front()->end_sim);
}

TEST_CASE("table setting: drives that cannot start from where the robot stands count as boxed in",
          "[plans][boxed-in]") {
  Outcome no_path;
  no_path.failure = Failure::kLocationNotReached;
  no_path.motion = planner::MotionStatus::kPlanningFailed;
  no_path.detail = "no path within 20000 RRTConnect iterations";
  CHECK(no_drive_from_here(no_path));
  // An arm that cannot be parked beside an open drawer: every drive from there fails the same
  // way (a replay of campaign 18's episode 543 failed 636 times so, location after location).
  Outcome not_parked = no_path;
  not_parked.failure = Failure::kManipulationFailed;
  not_parked.detail =
      "parking the left arm before driving: goal state in collision: l_elbow_flex_link touches "
      "island_drawer_left (0.002 m)";
  CHECK(no_drive_from_here(not_parked));
  // A cup fallen against the base that escape_contact could not get away from: campaign 20's
  // episode 206 (v2) failed 2405 times so.
  Outcome touching = no_path;
  touching.detail = "start in collision: base_link touches cup_1";
  CHECK(no_drive_from_here(touching));
  // A blocked goal says nothing about the start; a drive that moved is no drive not started.
  Outcome blocked = no_path;
  blocked.detail = "goal blocked: base_link touches fridge_door";
  CHECK_FALSE(no_drive_from_here(blocked));
  Outcome stopped = no_path;
  stopped.motion = planner::MotionStatus::kControlFailed;
  stopped.detail = "base stopped 0.200 m / 0.100 rad from the goal";
  CHECK_FALSE(no_drive_from_here(stopped));
}

// Four laundry baskets around the robot's start leave no way out.
void ring_of_baskets(EpisodeOptions& options) {
  options.scene->robot_start = {0.0, 0.0, 0.0};
  int k = 0;
  for (const auto& [x, y, yaw] : std::vector<std::array<double, 3>>{
           {0.6, 0.0, M_PI / 2}, {-0.6, 0.0, M_PI / 2}, {0.0, 0.6, 0.0}, {0.0, -0.6, 0.0}}) {
    options.scene->objects.push_back({"laundry_basket_" + std::to_string(k++),
                                      "laundry_basket",
                                      "floor",
                                      {x, y, 0.0005},
                                      yaw,
                                      true,
                                      "obstacle"});
  }
}

TEST_CASE("table setting: a robot boxed in stops searching for drives that cannot exist",
          "[plans][episode][boxed-in]") {
  // Baskets it may not push: after a few exhausted path searches from there, drives fail at
  // once instead of each searching again.
  test::TempDir dir("boxed-in");
  EpisodeOptions options = small_episode(dir.path(), 3);
  ring_of_baskets(options);
  options.process.pushable_mass = 0.0;
  options.context = {{"search-locations", {"sink_area", "island_left", "island_right"}}};
  // Three tasks: the two after the first are given up untried, not searched for at every
  // location with drives that fail at once.
  options.tasks = std::vector<Task>{cup_task(), cup_task(), cup_task()};
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  int no_path = 0, boxed_in = 0;
  for (const auto& f : data.failures) {
    no_path += f.message.find("no path within") != std::string::npos;
    boxed_in += f.message.rfind("boxed in:", 0) == 0;
  }
  CHECK(no_path == 6);
  CHECK(boxed_in > 0);
  CHECK(contexts_of(data, "FetchAndPlace").size() == 1);
  REQUIRE(result.tasks.size() == 3);
  for (const auto& task : result.tasks) {
    CHECK(task.at("placed") == false);
    CHECK(task.at("failure") == "LocationNotReached");
  }
}

TEST_CASE("table setting: a robot in a ring of laundry baskets pushes its way out",
          "[plans][episode][boxed-in]") {
  // The same ring; the baskets (3 kg) may be pushed: the first drive plans through one, the
  // robot leaves the ring and sets the cup.
  test::TempDir dir("push-out");
  EpisodeOptions options = small_episode(dir.path(), 3);
  ring_of_baskets(options);
  const EpisodeResult result = run_episode(options);
  INFO(result.tasks.dump());
  const recorder::EpisodeData data = load(result.episode_db);
  int boxed_in = 0;
  for (const auto& f : data.failures) boxed_in += f.message.rfind("boxed in:", 0) == 0;
  CHECK(boxed_in == 0);
  REQUIRE(result.tasks.size() == 1);
  CHECK(result.tasks[0].at("placed") == true);
}

}  // namespace
}  // namespace autoexp::scenario::plans
