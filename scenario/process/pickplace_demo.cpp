// Pick-and-place in the full kitchen (scenario::World): cup from the sink counter to the meal
// table.
#include "scenario/process/pickplace_demo.h"

#include <cmath>

#include "autoexp/build_info.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/process/embodiment.h"
#include "scenario/process/grasp_choice.h"
#include "scenario/process/snapshot.h"
#include "scenario/world/scene.h"
#include "scenario/world/world.h"

namespace autoexp::scenario {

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
  const std::string robot_path = options.robot.empty()
                                     ? std::string(kSourceDir) + "/scenario/process/pr2_robot.yaml"
                                     : options.robot;
  const planner::RobotConfig robot = planner::load_robot_config(robot_path);
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());

  // The world's default scene (one object of each type at a usual place, the robot at the
  // origin with its arms parked), except that the cup stands on the sink counter with its
  // handle pointing away from the robot (+y), which will stand south of the counter.
  SceneSpec spec = default_scene_spec();
  bool found = false;
  for (ObjectInstance& o : spec.objects) {
    if (o.name != options.object) continue;
    o.location = "sink_area";
    o.position = {0.55, 2.05, 0.861};
    o.yaw = M_PI / 2;
    found = true;
  }
  if (!found) throw std::runtime_error("demo object '" + options.object + "' is not in the scene");
  World::Options world_options;
  if (!options.models_dir.empty()) world_options.models_dir = options.models_dir;
  World world(kb, spec, world_options);
  mjModel* m = world.model();
  mjData* d = world.data();

  // The embodiment steps the world (gravity counterbalance, sleeping objects) and fixes grasped
  // objects through the world's grasp fixation, so that World::attached() knows what is held.
  auto world_arm = [&robot](int a) {
    return robot.arms.at(static_cast<std::size_t>(a)).name == "left" ? Arm::kLeft : Arm::kRight;
  };
  planner::Physics physics(m, d, [&world] { world.step(); });
  physics.attach = [&](int a, const std::string& object) {
    return world.object_index(object) >= 0 && world.attach(world_arm(a), object, true);
  };
  physics.detach = [&](int a) { world.detach(world_arm(a)); };
  Embodiment body(physics, robot, options.seed);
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
  // The knowledge base's side grasp of a cup, the variant approaching from the robot's side,
  // tipped 0.5 rad down so that the forearm clears the counter edge.
  const Grasp* side = nullptr;
  const std::string type = options.object.substr(0, options.object.rfind('_'));
  for (const Grasp& g : kb.grasps(type))
    if (g.name == "side") side = &g;
  if (side == nullptr) throw std::runtime_error("knowledge base: " + type + " has no 'side' grasp");
  const planner::Pose cup_now = body.true_pose(options.object);
  const planner::BasePose stand{0.75, 1.38, M_PI / 2};
  const planner::Pose object_to_grasp =
      choose_grasp_frame(*side, cup_now, Eigen::Vector3d(stand.x, stand.y, 0.0), 0.5);

  bool ok = run(body.navigate(stand));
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
    result.world_fixation = world.attached(world_arm(left)) == options.object;
  }
  const planner::Pose target =
      planner::make_pose_rpy(Eigen::Vector3d(1.55, -1.55, 0.741), 0, 0, 0.0);
  ok = ok && run(body.look_at(target.translation()));
  if (ok)
    result.in_hand_displacement =
        std::max(result.in_hand_displacement, body.in_hand_displacement(left));
  ok = ok && run(body.put_down(left, target));
  body.controller().wait(0.5);

  const planner::Pose placed = body.true_pose(options.object);
  result.placement_error = (placed.translation() - target.translation()).norm();
  result.tilt = std::acos(std::clamp(placed.linear()(2, 2), -1.0, 1.0));
  result.world_fixation = result.world_fixation && !world.attached(world_arm(left));
  result.success = ok;
  result.outcomes = body.log();
  result.simulated_time = d->time;
  if (!options.after_png.empty()) camera->write_png(d, kitchen_view(), options.after_png);
  return result;
}

}  // namespace autoexp::scenario
