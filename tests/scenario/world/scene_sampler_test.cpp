// Tests of scenario/world/scene_sampler.h: instance counts follow the availability factor,
// objects start at usual places with noise and sometimes at unusual ones, clutter and
// obstacles appear, nothing overlaps, sampling is reproducible, sampled scenes load into a
// World without interpenetration and everything lies where the scene says.
#include "scenario/world/scene_sampler.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "scenario/world/world.h"

using namespace autoexp::scenario;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

const KitchenLayout& layout() {
  static const KitchenLayout instance(kb());
  return instance;
}

const Problem kMary{{"mary"}, "wednesday", "breakfast", "meal_table"};

SceneSpec scene(const Problem& p, const nlohmann::json& variance, std::uint64_t seed,
                int* unplaced = nullptr) {
  autoexp::Rng rng(seed);
  return sample_scene(kb(), layout(), p, tasks_for(kb(), p), SceneVariance::from_json(variance),
                      rng, unplaced);
}

std::map<std::string, int> count_roles(const SceneSpec& s, const std::string& type) {
  std::map<std::string, int> out;
  for (const auto& o : s.objects) {
    if (o.type == type) ++out[o.role];
  }
  return out;
}

}  // namespace

TEST_CASE("world: the availability factor scales the needed instances", "[world][scene]") {
  // Mary's breakfast needs one plate, one butter knife, one cup
  for (const auto& [factor, expected] :
       std::vector<std::pair<double, int>>{{0.0, 0}, {0.4, 0}, {1.0, 1}, {1.6, 2}, {3.0, 3}}) {
    INFO("factor " << factor);
    int unplaced = 0;
    const SceneSpec s = scene(kMary, {{"object-availability-factor", factor}}, 11, &unplaced);
    auto roles = count_roles(s, "plate");
    CHECK(roles["distractor"] == 0);
    CHECK(roles["needed"] + roles["extra"] == expected);
    CHECK(unplaced == 0);
  }
  // two guests at a weekend breakfast need two bowls and one (shared) milk box
  const Problem both{{"mary", "tim"}, "sunday", "breakfast", "meal_table"};
  const SceneSpec s = scene(both, {{"object-availability-factor", 2.0}}, 5);
  CHECK(count_roles(s, "bowl")["needed"] == 2);
  CHECK(count_roles(s, "bowl")["extra"] == 2);
  CHECK(count_roles(s, "milk_box")["needed"] == 1);
  CHECK(count_roles(s, "milk_box")["extra"] == 1);
}

// True when the household keeps objects of `type` at `location` (household.yaml).
bool kept_at(const std::string& type, const std::string& location) {
  for (const auto& e : kb().household_locations(type)) {
    if (e.location == location) return true;
  }
  return false;
}

TEST_CASE("world: objects start where the household keeps them, not where the robot expects",
          "[world][scene]") {
  std::map<std::string, int> cups;
  int total = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    for (const auto& o : scene(kMary, {{"object-availability-factor", 1.0}}, seed).objects) {
      if (o.type != "cup" || o.role != "needed") continue;
      ++cups[o.location];
      ++total;
    }
  }
  REQUIRE(total > 100);
  // The household: sink area 0.7, the counter beside it 0.3 (then 15% anywhere else); the robot's
  // residence.yaml puts the cupboard's top shelf first.
  CHECK(kb().usual_locations("cup").front().location == "cupboard_top_shelf");
  CHECK(static_cast<double>(cups["sink_area"] + cups["sink_counter_middle"]) / total > 0.75);
  CHECK(static_cast<double>(cups["cupboard_top_shelf"]) / total < 0.1);
  // A type the household file does not name is kept where the robot's knowledge says.
  CHECK(kb().household_locations("vase").front().location ==
        kb().usual_locations("vase").front().location);
}

TEST_CASE("world: objects are usually, not always, where they belong", "[world][scene]") {
  int objects = 0, unusual = 0, clutter = 0, clutter_in_seat = 0, obstacles = 0, chairs_out = 0;
  std::map<std::string, int> locations;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const SceneSpec s = scene(kMary, {{"object-availability-factor", 1.0}}, seed);
    for (const auto& o : s.objects) {
      if (o.role == "needed" || o.role == "extra" || o.role == "distractor") {
        ++objects;
        unusual += !o.usual;
        CHECK(o.usual == kept_at(o.type, o.location));
        CHECK(kb().fits(o.type, o.location));
        ++locations[o.location];
      } else if (o.role == "clutter") {
        ++clutter;
        const auto& seat = layout().seat("meal_table_seat_0");
        const auto& seat1 = layout().seat("meal_table_seat_1");
        for (const auto* f : {&seat, &seat1}) {
          if (std::abs(o.position[0] - f->pos[0]) < 0.3 &&
              std::abs(o.position[1] - f->pos[1]) < 0.2) {
            ++clutter_in_seat;
          }
        }
      } else if (o.role == "obstacle") {
        ++obstacles;
        const double d =
            std::hypot(o.position[0] - s.robot_start[0], o.position[1] - s.robot_start[1]);
        CHECK(d > kb().scene_config().keep_clear_radius);
      }
    }
    REQUIRE(s.chairs.size() == 2);
    chairs_out += s.chairs[0].y > layout().chairs()[0].y + 0.1;
  }
  CHECK(static_cast<double>(unusual) / objects ==
        Approx(kb().scene_config().unusual_place_probability).margin(0.03));
  CHECK(locations.size() > 10);  // spread over most of the kitchen
  CHECK(clutter > 200);
  CHECK(clutter_in_seat > 40);
  CHECK(obstacles > 200);
  CHECK(chairs_out > 100);
}

TEST_CASE("world: scene sampling is reproducible from the seed", "[world][scene]") {
  const SceneSpec a = scene(kMary, nlohmann::json::object(), 99);
  const SceneSpec b = scene(kMary, nlohmann::json::object(), 99);
  REQUIRE(a.objects.size() == b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    CHECK(a.objects[i].name == b.objects[i].name);
    CHECK(a.objects[i].position == b.objects[i].position);
    CHECK(a.objects[i].yaw == b.objects[i].yaw);
  }
  const auto e1 = sample_episode(kb(), layout(), nlohmann::json::object(), 1234);
  const auto e2 = sample_episode(kb(), layout(), nlohmann::json::object(), 1234);
  CHECK(to_json(e1.problem, e1.tasks) == to_json(e2.problem, e2.tasks));
  CHECK(build_scene_xml(kb(), e1.scene) == build_scene_xml(kb(), e2.scene));
}

TEST_CASE("world: sampled scenes load without interpenetration and stay put", "[world][scene]") {
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    INFO("seed " << seed);
    const auto e = sample_episode(kb(), layout(), {{"object-availability-factor", 2.0}}, seed);
    World w(kb(), e.scene);  // throws when anything starts interpenetrating
    w.step(250);
    for (const auto& o : w.objects()) {
      INFO(o.name << " at " << o.location);
      const Pose p = w.object_pose(o.name);
      CHECK(std::hypot(p.position[0] - o.position[0], p.position[1] - o.position[1]) < 0.005);
      CHECK(std::abs(p.position[2] - o.position[2]) < 0.005);
      CHECK(w.location_at(p.position) == o.location);
    }
  }
}

TEST_CASE("world: bad scene variance names the field", "[world][scene]") {
  CHECK_THROWS_WITH(SceneVariance::from_json({{"object-availability-factor", "many"}}),
                    Catch::Contains("variance.object-availability-factor"));
  CHECK_THROWS_WITH(SceneVariance::from_json({{"object-availability-factor", 12.0}}),
                    Catch::Contains("out of range"));
  CHECK_THROWS_WITH(SceneVariance::from_json({{"floor-obstacles", 1.5}}),
                    Catch::Contains("variance.floor-obstacles"));
}

TEST_CASE("world: objects in drawers lie within the arm's reach of the drawer's front",
          "[world][scene]") {
  // The robot stands in front of a pulled-out drawer; top grasps reach about 0.7 m from the
  // base (0.5-0.8 of them succeed from 0.60-0.70 m, 0.02 from 0.80 m), so objects lie in the
  // front 0.28 m of a drawer (its handle ~0.05 m in front of that).
  int in_drawers = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (const auto& o : scene(kMary, nlohmann::json::object(), seed).objects) {
      if (o.location.empty() || o.location == "floor") continue;
      const Container* c = kb().container_of(o.location);
      if (c == nullptr || c->kind != Container::Kind::kPrismatic) continue;
      ++in_drawers;
      // Depth behind the handle along the drawer's opening axis (horizontal).
      const double depth = std::abs((o.position[0] - c->handle_position[0]) * c->axis[0] +
                                    (o.position[1] - c->handle_position[1]) * c->axis[1]);
      INFO(o.name << " in " << o.location << ": " << depth << " m behind the handle");
      CHECK(depth <= 0.045 + 0.28);
    }
  }
  CHECK(in_drawers > 20);
}
