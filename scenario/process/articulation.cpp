// Container articulation: opening trajectories from joint knowledge, IK-checked samples,
// base following and door evasion, whole-body execution with the hand welded to the handle.
#include "scenario/process/articulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "planner/mujoco_ptr.h"
#include "planner/trajectory.h"

namespace autoexp::scenario {
using planner::MotionStatus;
using planner::Pose;

namespace {

// Motion of the joint frame for joint value q: rotation or translation along its z axis.
Pose joint_motion(const ContainerJoint& c, double q) {
  if (c.type == ContainerJoint::Type::kRevolute)
    return planner::make_pose(Eigen::Vector3d::Zero(),
                              Eigen::Quaterniond(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ())));
  return planner::make_pose(Eigen::Vector3d(0, 0, q), Eigen::Quaterniond::Identity());
}

// A frame whose z axis is `axis` at `origin` (x chosen perpendicular, fixed).
Pose frame_on_axis(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (helper - helper.dot(z) * z).normalized();
  Pose frame = Pose::Identity();
  frame.linear().col(0) = x;
  frame.linear().col(1) = z.cross(x);
  frame.linear().col(2) = z;
  frame.translation() = origin;
  return frame;
}

// Base offsets (robot frame: forward, left, yaw) tried when the arm alone cannot follow.
std::vector<Eigen::Vector3d> base_offsets(int count) {
  std::vector<Eigen::Vector3d> out;
  for (double r : {0.03, 0.06, 0.1, 0.15}) {
    out.push_back({-r, 0, 0});
    out.push_back({-r, r, 0});
    out.push_back({-r, -r, 0});
    out.push_back({0, r, 0});
    out.push_back({0, -r, 0});
    out.push_back({r, 0, 0});
    out.push_back({-r, 0, 0.15});
    out.push_back({-r, 0, -0.15});
  }
  if (static_cast<int>(out.size()) > count) out.resize(static_cast<std::size_t>(count));
  return out;
}

}  // namespace

ContainerJoint articulation_from_model(const mjModel* m, const mjData* d, const std::string& joint,
                                       const std::string& handle_site, const Pose& grasp,
                                       const std::string& container) {
  ContainerJoint c;
  const int j = planner::require_id(m, mjOBJ_JOINT, joint, "container joint");
  const int site = planner::require_id(m, mjOBJ_SITE, handle_site, "container handle site");
  const int type = m->jnt_type[j];
  if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
    throw std::invalid_argument(
        fmt::format("container joint '{}' must be a hinge or slide", joint));
  c.joint = joint;
  c.body = mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[j]);
  c.container = container.empty() ? c.body : container;
  c.type = type == mjJNT_HINGE ? ContainerJoint::Type::kRevolute : ContainerJoint::Type::kPrismatic;
  c.lower = m->jnt_range[2 * j];
  c.upper = m->jnt_range[2 * j + 1];
  c.grasp = grasp;
  const double q = d->qpos[m->jnt_qposadr[j]];
  const Eigen::Vector3d axis(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
  Eigen::Vector3d anchor(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
  if (c.type == ContainerJoint::Type::kPrismatic)
    anchor -= axis.normalized() * q;  // frame at q = 0
  c.axis_frame = frame_on_axis(anchor, axis);
  c.handle = joint_motion(c, q).inverse() * c.axis_frame.inverse() * planner::site_pose(d, site);
  return c;
}

ContainerJoint container_joint(const Container& k) {
  ContainerJoint c;
  c.container = k.name;
  c.joint = k.joint;
  c.body = k.body;
  c.type = k.kind == Container::Kind::kRevolute ? ContainerJoint::Type::kRevolute
                                                : ContainerJoint::Type::kPrismatic;
  c.lower = k.range.first;
  c.upper = k.range.second;
  const Eigen::Vector3d axis(k.axis[0], k.axis[1], k.axis[2]);
  c.axis_frame = frame_on_axis(Eigen::Vector3d(k.anchor[0], k.anchor[1], k.anchor[2]), axis);
  const Eigen::Vector3d x =
      Eigen::Vector3d(k.handle_approach[0], k.handle_approach[1], k.handle_approach[2])
          .normalized();
  const Eigen::Vector3d y =
      Eigen::Vector3d(k.handle_closing[0], k.handle_closing[1], k.handle_closing[2]).normalized();
  Pose handle = Pose::Identity();
  handle.linear().col(0) = x;
  handle.linear().col(1) = y;
  handle.linear().col(2) = x.cross(y);
  handle.translation() =
      Eigen::Vector3d(k.handle_position[0], k.handle_position[1], k.handle_position[2]);
  // The knowledge describes the closed state (joint at its lower limit).
  c.handle = joint_motion(c, c.lower).inverse() * c.axis_frame.inverse() * handle;
  c.grasp = Pose::Identity();
  c.self_closing_degree = k.self_closing_degree;
  return c;
}

double joint_value(const ContainerJoint& c, double degree) {
  return c.lower + std::clamp(degree, 0.0, 1.0) * (c.upper - c.lower);
}

double opening_degree(const ContainerJoint& c, double q) {
  return c.upper > c.lower ? (q - c.lower) / (c.upper - c.lower) : 0.0;
}

Pose handle_pose(const ContainerJoint& c, double q) {
  return c.axis_frame * joint_motion(c, q) * c.handle;
}

Outcome articulate(Embodiment& body, int arm, const ContainerJoint& c, double degree,
                   const ArticulationOptions& options) {
  const char* name = degree > 0.0 ? "open-container" : "close-container";
  Outcome whole = body.begin(name, arm, c.container);
  mjModel* m = body.model();
  mjData* d = body.data();
  const int j = planner::require_id(m, mjOBJ_JOINT, c.joint, "container joint");
  const int joint_qpos = m->jnt_qposadr[j];
  // Objects lying in a drawer slide with it. The planning scene would keep them where they
  // lie and run the drawer (and the hand at its handle) into them: they are left out of its
  // checks, and afterwards believed where the drawer took them.
  std::vector<std::string> riding;
  if (c.type == ContainerJoint::Type::kPrismatic) riding = body.objects_resting_on(c.body);
  std::optional<planner::PlanningScene::IgnoreScope> riding_ignored;
  riding_ignored.emplace(body.scene().without_objects(riding));
  auto finish = [&]() -> Outcome {
    riding_ignored.reset();
    for (const auto& object : riding) {
      if (body.scene().is_registered(object))
        body.scene().add_object(object, body.true_pose(object));
    }
    return body.finish(whole);
  };
  auto fail = [&](Failure failure, MotionStatus motion, std::string detail) -> Outcome {
    whole.failure = failure;
    whole.motion = motion;
    whole.detail = std::move(detail);
    return finish();
  };
  // The last part of a self-closing door's swing needs no hand: let go there and it shuts.
  auto closed_by_itself = [&]() {
    const double from = opening_degree(c, d->qpos[joint_qpos]);
    if (degree > 0.0 || from >= c.self_closing_degree) return false;
    body.controller().wait(1.5);
    const double now = opening_degree(c, d->qpos[joint_qpos]);
    if (now > options.degree_tolerance) return false;
    whole.failure = Failure::kNone;
    whole.motion = MotionStatus::kSuccess;
    whole.detail =
        fmt::format("degree {:.2f}: the {} shut itself from degree {:.2f}", now, c.container, from);
    return true;
  };
  const double q0 = d->qpos[joint_qpos];
  const double q1 = joint_value(c, degree);
  if (std::abs(opening_degree(c, q0) - degree) <= options.degree_tolerance / 2) {
    whole.detail = fmt::format("already at degree {:.2f}", opening_degree(c, q0));
    return finish();
  }

  // Grasp the handle: pre-grasp (approach-aware), linear approach, enclose (weld).
  const Pose tcp_at = handle_pose(c, q0) * c.grasp;
  whole.pose = tcp_at;
  const Pose pre =
      tcp_at * planner::make_pose(Eigen::Vector3d(-body.config().pregrasp_distance, 0, 0),
                                  Eigen::Quaterniond::Identity());
  const planner::ArmConfig& ac = body.robot().config().arms.at(static_cast<std::size_t>(arm));
  body.controller().set_gripper(arm, ac.gripper.open);
  body.controller().wait_gripper(arm, 0.5);
  Outcome step = body.reach_for_approach(arm, pre, tcp_at, {c.body}, "pre-grasp", c.container);
  if (step.failure == Failure::kManipulationPoseUnreachable) {
    // Too close or too far (e.g. right after opening): stand in front of the handle, facing
    // along the approach, and try once more.
    const Eigen::Vector3d approach = tcp_at.linear().col(0);
    const double yaw = std::atan2(approach.y(), approach.x());
    const double standoff = options.standoff;
    const planner::BasePose stand{tcp_at.translation().x() - standoff * std::cos(yaw),
                                  tcp_at.translation().y() - standoff * std::sin(yaw), yaw};
    const Outcome moved = body.navigate(stand);
    if (!moved.ok())
      return fail(moved.failure, moved.motion, "approaching the handle: " + moved.detail);
    step = body.reach_for_approach(arm, pre, tcp_at, {c.body}, "pre-grasp", c.container);
  }
  if (step.ok()) step = body.move_linear(arm, tcp_at, "grasp", true, {c.body}, c.container);
  if (step.ok()) step = body.enclose(arm, c.body);
  if (!step.ok()) return fail(step.failure, step.motion, step.primitive + ": " + step.detail);

  // Opening trajectory: handle poses sampled along the joint, each checked by IK; where the
  // arm alone cannot follow (or the robot would touch the door) the base moves.
  planner::PlanningScene& scene = body.scene();
  planner::IkSolver& ik = body.arm_planner().ik();
  const planner::RobotModel& robot = body.robot();
  body.sync();
  planner::PlanningScene::StateScope keep(scene);
  const double radius =
      c.type == ContainerJoint::Type::kRevolute
          ? Eigen::Vector2d(c.handle.translation().x(), c.handle.translation().y()).norm()
          : 1.0;
  const int samples =
      std::max(1, static_cast<int>(std::ceil(std::abs(q1 - q0) * radius / options.step)));
  planner::BasePose base = robot.base_pose(d);
  const planner::BasePose base_start = base;
  Eigen::VectorXd q = robot.arm_positions(d, arm);
  std::vector<Eigen::VectorXd> waypoints;
  const auto n_arm = q.size();
  auto waypoint = [&]() {
    Eigen::VectorXd w(3 + n_arm);
    w << base.x, base.y, base.yaw, q;
    return w;
  };
  waypoints.push_back(waypoint());
  // Blocked if a non-hand robot link (or the base) touches anything, the held container
  // included: what touches what, or "" when free.
  auto blocked = [&]() -> std::string {
    if (!scene.in_collision()) return {};
    for (const auto& hit : scene.collisions()) {
      const int b = scene.body_id(hit.body1);
      if (robot.is_robot_body(b)) return hit.body1 + " touches " + hit.body2;
    }
    return {};
  };
  // Whole-body execution of planned waypoints: base and arm together, the container dragged
  // along by the weld; then the hand lets go, backs off and parks.
  auto execute = [&](const std::vector<Eigen::VectorXd>& path) -> Outcome {
    Outcome o = body.begin("articulation-trajectory", arm, c.container);
    std::vector<planner::JointRef> joints{robot.base_x(), robot.base_y(), robot.base_yaw()};
    const planner::ArmModel& a = robot.arm(arm);
    joints.insert(joints.end(), a.joints.begin(), a.joints.end());
    const planner::BaseConfig& bc = robot.config().base;
    Eigen::VectorXd vmax(3 + n_arm);
    Eigen::VectorXd amax(3 + n_arm);
    vmax << 0.5 * bc.max_speed, 0.5 * bc.max_speed, 0.5 * bc.max_yaw_rate, 0.5 * a.max_velocity;
    amax << bc.max_acceleration, bc.max_acceleration, bc.max_yaw_acceleration, a.max_acceleration;
    const auto trajectory = planner::Trajectory::from_path(path, vmax, amax, M_PI);
    planner::TrackingOptions tracking = body.config().arm_tracking;
    tracking.settle_time = 3.0;
    const planner::ExecutionResult run = body.controller().follow(joints, trajectory, tracking);
    body.release(arm);
    const Outcome retreat = body.unhand(arm, c.body);
    Outcome parked = retreat.ok() ? body.park(arm) : retreat;
    // The hand may still touch the container after backing off (a door tilted towards it).
    if (!parked.ok()) parked = body.retract(arm);
    if (run.status != MotionStatus::kSuccess) {
      o.failure = Failure::kControlFailed;
      o.motion = run.status;
      o.detail = "opening trajectory: " + run.detail;
    } else if (!parked.ok()) {
      o.failure = parked.failure;
      o.motion = parked.motion;
      o.detail = parked.primitive + " after articulating: " + parked.detail;
    }
    return o;
  };
  const auto offsets = base_offsets(options.base_candidates);
  const Pose back_off = planner::make_pose(Eigen::Vector3d(-body.config().unhand_distance, 0, 0),
                                           Eigen::Quaterniond::Identity());
  Pose previous_handle = handle_pose(c, q0);
  for (int k = 1; k <= samples; ++k) {
    const double qk = q0 + (q1 - q0) * k / samples;
    const Pose handle = handle_pose(c, qk);
    const Pose target = handle * c.grasp;
    // Candidates: stay; move rigidly with the handle (a door's rotation carries the base
    // round its hinge, keeping the arm's posture); follow the handle's translation only;
    // then fixed offsets from the rigidly moved pose and from the current one.
    planner::BasePose rigid;
    {
      const double turn = planner::yaw_of(handle) - planner::yaw_of(previous_handle);
      const Eigen::Vector2d h0(previous_handle.translation().x(),
                               previous_handle.translation().y());
      const Eigen::Vector2d h1(handle.translation().x(), handle.translation().y());
      const Eigen::Vector2d rel = Eigen::Rotation2Dd(turn) * (Eigen::Vector2d(base.x, base.y) - h0);
      rigid = {h1.x() + rel.x(), h1.y() + rel.y(), base.yaw + turn};
    }
    const Eigen::Vector3d moved = handle.translation() - previous_handle.translation();
    std::vector<planner::BasePose> candidates{
        base, rigid, {base.x + moved.x(), base.y + moved.y(), base.yaw}};
    for (const planner::BasePose& from : {rigid, base}) {
      const double cy = std::cos(from.yaw);
      const double sy = std::sin(from.yaw);
      for (const auto& o : offsets)
        candidates.push_back(
            {from.x + cy * o.x() - sy * o.y(), from.y + sy * o.x() + cy * o.y(), from.yaw + o.z()});
    }
    bool found = false;
    std::string why = "no IK solution";
    for (const auto& candidate : candidates) {
      if (std::hypot(candidate.x - base_start.x, candidate.y - base_start.y) >
          options.max_base_shift)
        continue;
      scene.set_base(candidate);
      const planner::IkResult r = ik.solve_local(arm, target, q);
      if (!r.success || (r.q - q).cwiseAbs().maxCoeff() > 0.3) continue;
      // Keep a reserve: the hand must still be able to back off the handle from here.
      if (!ik.solve_local(arm, target * back_off, r.q).success) continue;
      scene.set_arm(arm, r.q);
      // Name what is in the way: an open drawer behind the robot, not only the container.
      if (const std::string hit = blocked(); !hit.empty()) {
        why = "every reachable pose collides (" + hit + ")";
        continue;
      }
      base = candidate;
      q = r.q;
      found = true;
      break;
    }
    if (!found) {
      const double planned =
          std::abs(opening_degree(c, qk - (q1 - q0) / samples) - opening_degree(c, q0));
      if (planned < options.min_partial_degree) {
        // Let go of the handle before reporting.
        body.release(arm);
        body.unhand(arm, c.body);
        if (closed_by_itself()) return finish();
        return fail(
            Failure::kManipulationPoseUnreachable, MotionStatus::kNoIkSolution,
            fmt::format("degree {:.2f} of the {}: {}", opening_degree(c, qk), c.container, why));
      }
      // Move the door as far as planned: a later grasp from another stand can go on from there.
      const Outcome moved = execute(waypoints);
      if (!moved.ok()) {
        if (closed_by_itself()) return finish();
        return fail(moved.failure, moved.motion, moved.detail);
      }
      body.controller().wait(0.3);
      if (closed_by_itself()) return finish();
      return fail(Failure::kManipulationPoseUnreachable, MotionStatus::kNoIkSolution,
                  fmt::format("degree {:.2f} of the {}: {}; stopped at degree {:.2f}",
                              opening_degree(c, qk), c.container, why,
                              opening_degree(c, d->qpos[joint_qpos])));
    }
    previous_handle = handle;
    waypoints.push_back(waypoint());
  }

  const Outcome executed = execute(waypoints);
  body.controller().wait(0.3);
  const double reached = opening_degree(c, d->qpos[joint_qpos]);
  const bool arrived = std::abs(reached - degree) <= options.degree_tolerance;
  // An arm that did not settle exactly at the end does not matter once the container is
  // where it should be and the hand is back out of the way.
  if (!executed.ok() && !(arrived && executed.detail.rfind("opening trajectory:", 0) == 0))
    return fail(executed.failure, executed.motion, executed.detail);
  if (!arrived && closed_by_itself()) return finish();
  if (!arrived)
    return fail(Failure::kManipulationFailed, MotionStatus::kSuccess,
                fmt::format("the {} stopped at degree {:.2f} instead of {:.2f}", c.container,
                            reached, degree));
  whole.detail = fmt::format("degree {:.2f} (base moved {:.2f} m)", reached,
                             std::hypot(base.x - base_start.x, base.y - base_start.y));
  return finish();
}

}  // namespace autoexp::scenario
