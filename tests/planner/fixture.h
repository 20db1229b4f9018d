// Shared test set-up: the stand-in kitchen (testdata/kitchen_robot.xml) with its robot
// configuration (testdata/robot.yaml), a world mjData and a planning scene synced to it.
#pragma once

#include <string>

#include "autoexp/build_info.h"
#include "planner/ik.h"
#include "planner/mujoco_ptr.h"
#include "planner/planning_scene.h"
#include "planner/robot_config.h"

namespace autoexp::planner::testing {

inline std::string testdata(const std::string& name) {
  return std::string(kSourceDir) + "/tests/planner/testdata/" + name;
}

/// IK options without the collision check (to construct colliding states on purpose).
inline IkOptions unchecked_ik() {
  IkOptions options;
  options.check_collisions = false;
  return options;
}

/// World model and data with both arms parked, plus a planning scene mirroring it.
struct Kitchen {
  ModelPtr model = load_model(testdata("kitchen_robot.xml"));
  DataPtr data = make_data(model.get());
  RobotConfig config = load_robot_config(testdata("robot.yaml"));
  PlanningScene scene{model.get(), config};

  Kitchen() {
    const RobotModel& robot = scene.robot();
    for (int a = 0; a < robot.arm_count(); ++a)
      robot.set_arm_positions(data.get(), a, robot.arm(a).park);
    mj_forward(model.get(), data.get());
    scene.sync(data.get());
  }
  /// Moves the world robot's base (and torso lift, m) and re-syncs the scene.
  void place_base(double x, double y, double yaw, double torso = 0.0) {
    scene.robot().set_base_pose(data.get(), BasePose{x, y, yaw});
    data->qpos[scene.robot().torso().qpos] = torso;
    mj_forward(model.get(), data.get());
    scene.sync(data.get());
  }
};

}  // namespace autoexp::planner::testing
