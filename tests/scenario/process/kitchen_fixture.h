// Shared test set-up: the world's kitchen (scenario/models/kitchen.xml) with the PR2-like robot
// (scenario/process/pr2_robot.yaml), arms parked, and an Embodiment on it.
#pragma once

#include <memory>
#include <string>

#include "autoexp/build_info.h"
#include "planner/mujoco_ptr.h"
#include "scenario/process/embodiment.h"

namespace autoexp::scenario::testing {

struct Kitchen {
  planner::ModelPtr model =
      planner::load_model(std::string(kSourceDir) + "/scenario/models/kitchen.xml");
  planner::DataPtr data = planner::make_data(model.get());
  planner::RobotConfig config =
      planner::load_robot_config(std::string(kSourceDir) + "/scenario/process/pr2_robot.yaml");
  std::unique_ptr<Embodiment> body;

  /// `hooks` may carry the world's attach/detach (model and data are filled in here).
  explicit Kitchen(std::uint64_t seed = 1, planner::Physics hooks = {}) {
    const planner::RobotModel robot(model.get(), config);
    for (int a = 0; a < robot.arm_count(); ++a)
      robot.set_arm_positions(data.get(), a, robot.arm(a).park);
    mj_forward(model.get(), data.get());
    hooks.model = model.get();
    hooks.data = data.get();
    body = std::make_unique<Embodiment>(std::move(hooks), config, seed);
    body->controller().wait(0.2);
  }
  /// Puts a free body at `pose` (and zero velocity).
  void place(const std::string& name, const planner::Pose& pose) {
    const int b = mj_name2id(model.get(), mjOBJ_BODY, name.c_str());
    const int j = model->body_jntadr[b];
    planner::pose_to_mj(pose, data->qpos + model->jnt_qposadr[j],
                        data->qpos + model->jnt_qposadr[j] + 3);
    for (int k = 0; k < 6; ++k) data->qvel[model->jnt_dofadr[j] + k] = 0.0;
    mj_forward(model.get(), data.get());
    body->sync();
  }
};

}  // namespace autoexp::scenario::testing
