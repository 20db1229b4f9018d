// Embodiment: picking up and putting down objects (thesis Figure 4.8a/b, section 4.3.3).
#include <fmt/format.h>

#include <algorithm>

#include "scenario/process/embodiment.h"
#include "scenario/process/grasp_fixation.h"

namespace autoexp::scenario {
using planner::MotionStatus;
using planner::Pose;

Pose Embodiment::grasp_tcp(const std::string& object, const Pose& object_to_grasp,
                           const Pose& tcp_to_grasp) {
  // The planning scene's belief of the object (a perceived pose if the plans added one).
  sync();
  const Pose world_object = planner::body_pose(scene_.data(), scene_.body_id(object));
  return planner::tcp_pose_for_handle(world_object, object_to_grasp, tcp_to_grasp);
}

Outcome Embodiment::reach_for_approach(int arm, const Pose& pre, const Pose& at,
                                       const std::vector<std::string>& ignore,
                                       const std::string& primitive, const std::string& object) {
  Outcome o = begin(primitive, arm, object);
  o.pose = pre;
  sync();
  const Eigen::VectorXd start = robot().arm_positions(data(), arm);
  std::string last;
  planner::MotionStatus last_status = MotionStatus::kNoIkSolution;
  for (int attempt = 0; attempt < config_.approach_attempts; ++attempt) {
    planner::IkOptions ik = config_.ik;
    ik.seed = next_seed();
    const planner::IkResult solution = arm_planner_.ik().solve(arm, pre, start, ik);
    if (!solution.success) {
      last = solution.detail;
      continue;
    }
    // Only the straight approach may touch the ignored objects; the way to the pre-pose
    // avoids them like everything else.
    planner::ArmPlanResult approach;
    {
      auto scope = scene_.without_objects(ignore);
      const double saved = scene_.set_padding(config_.approach_padding);
      approach = arm_planner_.plan_linear(arm, solution.q, at, config_.linear, config_.ik);
      scene_.set_padding(saved);
    }
    if (approach.status != MotionStatus::kSuccess) {
      last = "approach from the pre-pose: " + approach.detail;
      last_status = approach.status;
      continue;
    }
    planner::ArmPlannerOptions options = config_.arm_planning;
    options.seed = next_seed();
    return execute_arm(o, arm_planner_.plan_to_joints(arm, start, solution.q, options));
  }
  o.motion = last_status;
  o.failure = manipulation_failure(last_status);
  o.detail = last;
  return finish(o);
}

Outcome Embodiment::pregrasp(int arm, const std::string& object, const Pose& object_to_grasp,
                             double width) {
  const planner::ArmConfig& ac = robot().config().arms.at(static_cast<std::size_t>(arm));
  // A finger's travel is half the gap between the pads.
  const double opening = width > 0.0
                             ? std::min(ac.gripper.open, 0.5 * width + config_.pregrasp_clearance)
                             : ac.gripper.open;
  controller_.set_gripper(arm, opening);
  controller_.wait_gripper(arm, 0.5);
  const Pose offset = planner::make_pose(Eigen::Vector3d(config_.pregrasp_distance, 0.0, 0.0),
                                         Eigen::Quaterniond::Identity());
  return reach_for_approach(arm, grasp_tcp(object, object_to_grasp, offset),
                            grasp_tcp(object, object_to_grasp), {object}, "pre-grasp", object);
}

Outcome Embodiment::grasp(int arm, const std::string& object, const Pose& object_to_grasp) {
  const double saved = scene_.set_padding(config_.approach_padding);
  Outcome o = move_linear(arm, grasp_tcp(object, object_to_grasp), "grasp", true, {object}, object);
  scene_.set_padding(saved);
  return o;
}

Outcome Embodiment::enclose(int arm, const std::string& object) {
  Outcome o = begin("enclose", arm, object);
  const planner::ArmModel& a = robot().arm(arm);
  const planner::ArmConfig& ac = robot().config().arms.at(static_cast<std::size_t>(arm));
  const int body = scene_.body_id(object);
  controller_.set_gripper(arm, ac.gripper.closed);
  const Eigen::VectorXd fingers = controller_.wait_gripper(arm, 1.5);
  const FingerContacts touch = finger_contacts(model(), data(), a, body);
  if (!touch.all()) {
    controller_.set_gripper(arm, ac.gripper.open);
    controller_.wait_gripper(arm, 0.5);
    o.failure = Failure::kManipulationFailed;
    o.detail = fmt::format("{} of {} fingers touch {} (gripper closed to {:.3f} m)", touch.touching,
                           touch.fingers, object, fingers.size() > 0 ? fingers[0] : 0.0);
    return finish(o);
  }
  // Physics: weld the object to the hand (through the world when it manages the object).
  // Planning scene: attach it to the same hand.
  const planner::Physics& physics = controller_.physics();
  if (!physics.attach || !physics.attach(arm, object)) weld_to_hand(model(), data(), a, body);
  sync();
  if (!scene_.is_registered(object)) scene_.register_object(object);
  scene_.attach_object(object, arm);
  Held& h = held_.at(static_cast<std::size_t>(arm));
  h.object = object;
  h.body = body;
  h.monitor = std::make_unique<InHandMonitor>(model(), data(), a, body, config_.slip_distance,
                                              config_.slip_angle);
  return finish(o);
}

Outcome Embodiment::lift(int arm) {
  sync();
  Pose target = planner::site_pose(data(), robot().arm(arm).tcp_site);
  target.translation().z() += config_.lift_height;
  // Collisions are not checked: the object may sit slightly inside its support (4.3.1).
  return move_linear(arm, target, "lift", false);
}

Outcome Embodiment::pick(int arm, const std::string& object, const Pose& object_to_grasp) {
  Outcome whole = begin("pick", arm, object);
  Outcome o = pregrasp(arm, object, object_to_grasp);
  if (o.ok()) o = grasp(arm, object, object_to_grasp);
  if (o.ok()) o = enclose(arm, object);
  if (o.ok()) o = lift(arm);
  if (o.ok()) o = carry(arm);
  // The composite carries the failing part's class and says which part failed.
  whole.failure = o.failure;
  whole.motion = o.motion;
  whole.pose = o.pose;
  if (!o.ok()) whole.detail = o.primitive + ": " + o.detail;
  return finish(whole);
}

// TCP pose that puts the held object's body frame at `object_pose`.
static Pose tcp_for_object(const planner::PlanningScene& scene, const planner::ArmModel& a,
                           const std::string& object, const Pose& object_pose) {
  const Pose tcp_to_object = a.hand_to_tcp.inverse() * scene.attached_offset(object);
  return object_pose * tcp_to_object.inverse();
}

Outcome Embodiment::pre_putdown(int arm, const Pose& object_pose) {
  const std::string object = held_object(arm);
  if (object.empty()) {
    Outcome o = begin("pre-putdown", arm, "");
    o.failure = Failure::kManipulationFailed;
    o.detail = "the hand holds nothing";
    return finish(o);
  }
  Pose above = object_pose;
  above.translation().z() += config_.putdown_clearance;
  return reach(arm, tcp_for_object(scene_, robot().arm(arm), object, above), "pre-putdown");
}

Outcome Embodiment::putdown(int arm, const Pose& object_pose) {
  const std::string object = held_object(arm);
  const Pose tcp = tcp_for_object(scene_, robot().arm(arm), object, object_pose);
  return move_linear(arm, tcp, "putdown", false);
}

Outcome Embodiment::release(int arm) {
  Held& h = held_.at(static_cast<std::size_t>(arm));
  Outcome o = begin("release", arm, h.object);
  const planner::ArmConfig& ac = robot().config().arms.at(static_cast<std::size_t>(arm));
  if (controller_.physics().detach) controller_.physics().detach(arm);
  release_weld(model(), robot().arm(arm));
  controller_.set_gripper(arm, ac.gripper.open);
  controller_.wait_gripper(arm, 1.0);
  sync();
  if (!h.object.empty() && scene_.attached_arm(h.object)) scene_.detach_object(h.object);
  h = Held{};
  return finish(o);
}

Outcome Embodiment::retract(int arm) {
  sync();
  const Pose tcp = planner::site_pose(data(), robot().arm(arm).tcp_site);
  const double side = robot().config().arms.at(static_cast<std::size_t>(arm)).side;
  const double yaw = robot().base_pose(data()).yaw;
  std::vector<Pose> moves;
  for (const double along : {-0.12, 0.10}) {
    moves.push_back(
        tcp * planner::make_pose(Eigen::Vector3d(along, 0, 0), Eigen::Quaterniond::Identity()));
  }
  for (const Eigen::Vector3d& offset :
       {Eigen::Vector3d(0, 0, 0.10),
        Eigen::Vector3d(-std::sin(yaw) * side * 0.10, std::cos(yaw) * side * 0.10, 0)}) {
    Pose p = tcp;
    p.translation() += offset;
    moves.push_back(p);
  }
  Outcome last;
  for (const Pose& target : moves) {
    last = move_linear(arm, target, "retract", false);
    if (!last.ok()) continue;
    last = park(arm);
    if (last.ok()) return last;
  }
  return last;
}

Outcome Embodiment::unhand(int arm, const std::string& object) {
  Outcome o = begin("unhand", arm, object);
  sync();
  const Pose tcp = planner::site_pose(data(), robot().arm(arm).tcp_site);
  // Straight back along the approach axis; if the arm is folded too far for that, half of
  // it, then straight up (the first of these that is free and reachable is executed).
  const double d = config_.unhand_distance;
  std::vector<Pose> targets{
      tcp * planner::make_pose(Eigen::Vector3d(-d, 0, 0), Eigen::Quaterniond::Identity()),
      tcp * planner::make_pose(Eigen::Vector3d(-d / 2, 0, 0), Eigen::Quaterniond::Identity())};
  targets.push_back(tcp);
  targets.back().translation().z() += d / 2;
  std::vector<std::string> ignore;
  if (!object.empty()) ignore.push_back(object);
  auto scope = scene_.without_objects(ignore);
  const Eigen::VectorXd start = robot().arm_positions(data(), arm);
  planner::ArmPlanResult plan;
  // The way back out passes as close to the support and the neighbours as the way in did.
  const double saved = scene_.set_padding(config_.approach_padding);
  for (const Pose& target : targets) {
    o.pose = target;
    plan = arm_planner_.plan_linear(arm, start, target, config_.linear, config_.ik);
    if (plan.status == MotionStatus::kSuccess) break;
  }
  scene_.set_padding(saved);
  return execute_arm(o, plan);
}

Outcome Embodiment::put_down(int arm, const Pose& object_pose) {
  const std::string object = held_object(arm);
  Outcome whole = begin("put-down", arm, object);
  whole.pose = object_pose;
  Outcome o = pre_putdown(arm, object_pose);
  if (o.ok()) o = putdown(arm, object_pose);
  if (o.ok()) o = release(arm);
  if (o.ok()) o = unhand(arm, object);
  if (o.ok()) o = park(arm);
  if (!o.ok()) {
    whole.failure = o.failure;
    whole.motion = o.motion;
    whole.detail = o.primitive + ": " + o.detail;
    return finish(whole);
  }
  // Where did it end up? (The plans check this as "object placed at".)
  controller_.wait(0.3);
  const Pose placed = true_pose(object);
  const double error = (placed.translation() - object_pose.translation()).norm();
  if (error > config_.placement_tolerance) {
    whole.failure = Failure::kManipulationFailed;
    whole.detail = fmt::format("{} came to rest {:.3f} m from its put-down pose", object, error);
  } else {
    whole.detail = fmt::format("placed within {:.4f} m", error);
  }
  return finish(whole);
}

}  // namespace autoexp::scenario
