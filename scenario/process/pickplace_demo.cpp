// Pick-and-place in the full kitchen: cup from the sink counter to the meal table.
#include "scenario/process/pickplace_demo.h"

#include <cmath>

#include "autoexp/build_info.h"
#include "planner/mujoco_ptr.h"
#include "scenario/process/embodiment.h"
#include "scenario/process/snapshot.h"

namespace autoexp::scenario {
using planner::Pose;

namespace {

// Overview picture of the kitchen from the north-east, above the island.
SnapshotView kitchen_view() {
  SnapshotView view;
  view.lookat[0] = 0.6;
  view.lookat[1] = 0.1;
  view.lookat[2] = 0.6;
  view.distance = 5.2;
  view.azimuth = 200.0;
  view.elevation = -42.0;
  view.width = 1024;
  view.height = 768;
  return view;
}

}  // namespace

PickPlaceDemoResult run_pickplace_demo(const PickPlaceDemoOptions& options) {
  const std::string model_path = options.model.empty()
                                     ? std::string(kSourceDir) + "/scenario/models/kitchen.xml"
                                     : options.model;
  const std::string robot_path = options.robot.empty()
                                     ? std::string(kSourceDir) + "/scenario/process/pr2_robot.yaml"
                                     : options.robot;
  planner::ModelPtr model = planner::load_model(model_path);
  planner::DataPtr data = planner::make_data(model.get());
  const planner::RobotConfig robot = planner::load_robot_config(robot_path);
  mjModel* m = model.get();
  mjData* d = data.get();

  // Scene set-up: the cup stands on the sink counter, the arms are parked.
  const int cup_body = planner::require_id(m, mjOBJ_BODY, options.object, "demo object");
  const int cup_qpos = m->jnt_qposadr[m->body_jntadr[cup_body]];
  // Handle pointing away from the robot (+y), which will stand south of the counter.
  const Pose cup_start = planner::make_pose_rpy(Eigen::Vector3d(0.55, 2.05, 0.861), 0, 0, M_PI / 2);
  planner::pose_to_mj(cup_start, d->qpos + cup_qpos, d->qpos + cup_qpos + 3);
  {
    const planner::RobotModel r(m, robot);
    for (int a = 0; a < r.arm_count(); ++a) r.set_arm_positions(d, a, r.arm(a).park);
  }
  mj_forward(m, d);

  Embodiment body(planner::Physics{m, d, {}}, robot, options.seed);
  body.controller().wait(0.5);
  PickPlaceDemoResult result;
  std::unique_ptr<Snapshotter> camera;
  if (!options.before_png.empty() || !options.after_png.empty())
    camera = std::make_unique<Snapshotter>(m);
  if (!options.before_png.empty()) camera->write_png(d, kitchen_view(), options.before_png);

  auto run = [&](const Outcome& o) { return o.ok(); };
  const int left = body.arm("left");
  // The cup is perceived where it stands (perception is the world's job; here: the truth).
  body.sync();
  body.scene().register_object(options.object);
  body.scene().add_object(options.object, body.true_pose(options.object));
  // Side grasp 6 cm up the cup, approached from the robot (world +y, towards the handle's
  // far side) and 0.5 rad from above so that the forearm clears the counter; fingers close
  // horizontally across the cup.
  const Pose cup_now = body.true_pose(options.object);
  const double approach_yaw = M_PI / 2;  // world direction of the approach
  const Pose object_to_grasp = planner::make_pose_rpy(Eigen::Vector3d(0, 0, 0.06), 0, 0.5,
                                                      approach_yaw - planner::yaw_of(cup_now));

  bool ok = run(body.navigate(planner::BasePose{0.75, 1.38, M_PI / 2}));
  ok = ok && run(body.move_torso(0.3));
  ok = ok && run(body.look_at(cup_now.translation()));
  ok = ok && run(body.pick(left, options.object, object_to_grasp));
  const planner::BasePose carry_start = body.robot().base_pose(d);
  const planner::BasePose at_table{0.88, -1.75, 0.0};
  ok = ok && run(body.navigate(at_table));
  if (ok) {
    const planner::BasePose carry_end = body.robot().base_pose(d);
    result.carried_distance = std::hypot(carry_end.x - carry_start.x, carry_end.y - carry_start.y);
    result.in_hand_displacement = body.in_hand_displacement(left);
  }
  const Pose target = planner::make_pose_rpy(Eigen::Vector3d(1.55, -1.55, 0.741), 0, 0, 0.0);
  ok = ok && run(body.look_at(target.translation()));
  if (ok)
    result.in_hand_displacement =
        std::max(result.in_hand_displacement, body.in_hand_displacement(left));
  ok = ok && run(body.put_down(left, target));
  body.controller().wait(0.5);

  const Pose placed = body.true_pose(options.object);
  result.placement_error = (placed.translation() - target.translation()).norm();
  result.tilt = std::acos(std::clamp(placed.linear()(2, 2), -1.0, 1.0));
  result.success = ok;
  result.outcomes = body.log();
  result.simulated_time = d->time;
  if (!options.after_png.empty()) camera->write_png(d, kitchen_view(), options.after_png);
  return result;
}

}  // namespace autoexp::scenario
