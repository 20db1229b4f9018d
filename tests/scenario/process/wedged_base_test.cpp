// Navigation from a base left pressed into something light on the floor, in the world's
// kitchen (a scenario::World: the laundry baskets are scene objects, not part of kitchen.xml).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "autoexp/build_info.h"
#include "planner/robot_model.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/process/embodiment.h"
#include "scenario/world/scene.h"
#include "scenario/world/world.h"

using namespace autoexp::scenario;
using autoexp::planner::BasePose;

TEST_CASE("process: a base wedged against a laundry basket at the island pushes its way on",
          "[navigate]") {
  // Campaign 25: a learned robot's first drive stalled pushing a laundry basket and a
  // cardboard box aside; its base was left pressed into the basket, no short move backed it out
  // of contact, and no drive could be planned from there with them in the scene: every later
  // drive of the episode failed. Here the base is pressed 1 cm into a basket lying against the
  // island's front (y -0.40), a second basket 1.5 cm from its other side: a short move out of
  // the first runs into the second (without pushing: "start in collision" at every drive).
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  SceneSpec spec;
  spec.robot_start = {-1.1, 0.29, 0.0};  // base y -0.04 .. 0.62, clear of both
  for (const auto& [name, y] :
       std::vector<std::pair<std::string, double>>{{"laundry_basket_0", -0.219},  // -0.40 .. -0.04
                                                   {"laundry_basket_1", 0.801}}) {  // 0.62 .. 0.98
    spec.objects.push_back(
        {name, "laundry_basket", "floor", {-1.1, y, 0.0005}, 0.0, true, "obstacle"});
  }
  World world(kb, spec);
  const autoexp::planner::RobotConfig config = autoexp::planner::load_robot_config(
      std::string(autoexp::kSourceDir) + "/scenario/process/pr2_robot.yaml");
  const autoexp::planner::RobotModel robot(world.model(), config);
  for (int a = 0; a < robot.arm_count(); ++a)
    robot.set_arm_positions(world.data(), a, robot.arm(a).park);
  const BasePose pressed{-1.1, 0.28, 0.0};  // base y -0.05 .. 0.61: into the first basket
  robot.set_base_pose(world.data(), pressed);
  for (const auto* j : {&robot.base_x(), &robot.base_y(), &robot.base_yaw()}) {
    if (j->actuator >= 0) world.data()->ctrl[j->actuator] = world.data()->qpos[j->qpos];
  }
  mj_forward(world.model(), world.data());
  autoexp::planner::Physics physics(world.model(), world.data(), [&world] { world.step(); });
  Embodiment body(physics, config, 1);
  body.sync();
  const Outcome o = body.navigate({0.5, 0.6, 0.0});
  INFO(to_json(o).dump());
  CHECK(o.ok());
  const BasePose at = body.robot().base_pose(world.data());
  CHECK(std::hypot(at.x - 0.5, at.y - 0.6) < 0.05);
}
