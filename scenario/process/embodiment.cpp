// Embodiment core: planning-scene bookkeeping, navigation, torso, head and free arm motions.
#include "scenario/process/embodiment.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "learners/random.h"

namespace autoexp::scenario {
using planner::MotionStatus;
using planner::Pose;

Embodiment::Embodiment(planner::Physics physics, const planner::RobotConfig& robot,
                       std::uint64_t seed, ProcessConfig config)
    : config_(std::move(config)),
      controller_(std::move(physics), robot),
      scene_(controller_.model(), robot, config_.scene),
      arm_planner_(scene_),
      held_(static_cast<std::size_t>(controller_.robot().arm_count())),
      seed_(seed) {
  scene_.sync(data());
  base_planner_ = std::make_unique<planner::BasePlanner>(scene_);
}

const std::string& Embodiment::arm_name(int arm) const {
  return robot().config().arms.at(static_cast<std::size_t>(arm)).name;
}

const std::string& Embodiment::held_object(int arm) const {
  return held_.at(static_cast<std::size_t>(arm)).object;
}

double Embodiment::in_hand_displacement(int arm) const {
  const Held& h = held_.at(static_cast<std::size_t>(arm));
  return h.monitor ? h.monitor->max_displacement() : 0.0;
}

std::uint64_t Embodiment::next_seed() {
  return stream_seed(seed_, fmt::format("motion{}", queries_++));
}

bool Embodiment::base_pose_free(const planner::BasePose& goal) {
  sync();
  planner::PlanningScene::StateScope keep(scene_);
  std::vector<std::string> held;
  for (int a = 0; a < robot().arm_count(); ++a) {
    if (held_object(a).empty()) {
      scene_.set_arm(a, robot().arm(a).park);
    } else {
      held.push_back(held_object(a));
    }
  }
  const double padding = config_.base_planning.padding;
  if (base_planner_->blocked(goal, padding)) return false;
  if (held.empty()) return true;
  // Once what it holds is put down there, the arm parks: that must fit as well (a base under
  // a table top carries the object over it, but cannot park the arm afterwards).
  auto without_held = scene_.without_objects(held);
  for (int a = 0; a < robot().arm_count(); ++a) scene_.set_arm(a, robot().arm(a).park);
  return !base_planner_->blocked(goal, padding);
}

Outcome Embodiment::begin(const std::string& primitive, int arm, const std::string& object) const {
  Outcome o;
  o.primitive = primitive;
  if (arm >= 0) o.arm = arm_name(arm);
  o.object = object;
  o.start_time = controller_.time();
  return o;
}

Outcome& Embodiment::finish(Outcome& outcome) {
  outcome.end_time = controller_.time();
  log_.push_back(outcome);
  return outcome;
}

Pose Embodiment::true_pose(const std::string& body) {
  return planner::body_pose(data(), scene_.body_id(body));
}

std::vector<std::string> Embodiment::objects_resting_on(const std::string& body) {
  // From poses, not contacts: the world freezes resting objects, so they touch nothing. An
  // object lies on the body when its origin is inside the outline of the body's boxes (body
  // frame) and at most 0.15 m above their top.
  const mjModel* m = model();
  const mjData* d = data();
  const int support = scene_.body_id(body);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int g = m->body_geomadr[support]; g < m->body_geomadr[support] + m->body_geomnum[support];
       ++g) {
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> pos(m->geom_pos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> size(m->geom_size + 3 * g);
    lo = lo.cwiseMin(pos - size);
    hi = hi.cwiseMax(pos + size);
  }
  std::vector<std::string> out;
  if (lo.x() > hi.x()) return out;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->xmat + 9 * support);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> origin(d->xpos + 3 * support);
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != b || robot().is_robot_body(b) || m->body_jntnum[b] == 0 ||
        m->jnt_type[m->body_jntadr[b]] != mjJNT_FREE)
      continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name || (scene_.is_registered(name) && scene_.attached_arm(name))) continue;
    const Eigen::Vector3d local =
        rot.transpose() * (Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>>(d->xpos + 3 * b) - origin);
    if (local.x() >= lo.x() && local.x() <= hi.x() && local.y() >= lo.y() && local.y() <= hi.y() &&
        local.z() >= lo.z() && local.z() <= hi.z() + 0.15)
      out.emplace_back(name);
  }
  return out;
}

planner::Monitor Embodiment::transport_monitor() {
  return [this]() -> std::optional<std::string> {
    for (auto& h : held_)
      if (h.monitor)
        if (auto reason = h.monitor->check()) return fmt::format("{}: {}", h.object, *reason);
    return std::nullopt;
  };
}

Outcome Embodiment::execute_arm(Outcome outcome, const planner::ArmPlanResult& plan,
                                const planner::TrackingOptions& tracking) {
  outcome.motion = plan.status;
  if (plan.status != MotionStatus::kSuccess) {
    outcome.failure = manipulation_failure(plan.status);
    outcome.detail = plan.detail;
    return finish(outcome);
  }
  const planner::ArmModel& a = robot().arm(plan.path.arm);
  const auto trajectory =
      planner::Trajectory::from_path(plan.path.waypoints, a.max_velocity, a.max_acceleration);
  const auto result =
      controller_.follow_arm(plan.path.arm, trajectory, tracking, transport_monitor());
  outcome.motion = result.status;
  if (result.aborted) {
    outcome.failure = Failure::kObjectLost;
    outcome.detail = result.detail;
  } else if (result.status != MotionStatus::kSuccess) {
    outcome.failure = Failure::kControlFailed;
    outcome.detail = result.detail;
  }
  return finish(outcome);
}

Outcome Embodiment::reach(int arm, const Pose& tcp, const std::string& primitive,
                          const std::string& object) {
  Outcome o = begin(primitive, arm, object.empty() ? held_object(arm) : object);
  o.pose = tcp;
  sync();
  planner::ArmPlannerOptions options = config_.arm_planning;
  options.seed = next_seed();
  planner::IkOptions ik = config_.ik;
  const Eigen::VectorXd start = robot().arm_positions(data(), arm);
  return execute_arm(o, arm_planner_.plan_to_pose(arm, start, tcp, options, ik));
}

Outcome Embodiment::reach_joints(int arm, const Eigen::VectorXd& q, const std::string& primitive) {
  return move_to_joints(arm, q, primitive, config_.arm_tracking);
}

Outcome Embodiment::move_to_joints(int arm, const Eigen::VectorXd& q, const std::string& primitive,
                                   const planner::TrackingOptions& tracking) {
  Outcome o = begin(primitive, arm, held_object(arm));
  sync();
  planner::ArmPlannerOptions options = config_.arm_planning;
  options.seed = next_seed();
  const Eigen::VectorXd start = robot().arm_positions(data(), arm);
  planner::ArmPlanResult plan = arm_planner_.plan_to_joints(arm, start, q, options);
  // An object resting against the arm or lying on the robot is pushed aside, not planned
  // around: re-plan without it.
  if (plan.status != MotionStatus::kSuccess &&
      (plan.start_in_collision || plan.goal_in_collision)) {
    std::vector<std::string> loose = loose_objects_on_robot();
    // An object believed where the arm already is cannot be there (a stale pose).
    if (plan.start_in_collision) {
      for (const auto& name : registered_objects_colliding(arm, start))
        if (std::find(loose.begin(), loose.end(), name) == loose.end()) loose.push_back(name);
    }
    if (!loose.empty()) {
      auto scope = scene_.without_objects(loose);
      plan = arm_planner_.plan_to_joints(arm, start, q, options);
    }
  }
  return execute_arm(o, plan, tracking);
}

std::vector<std::string> Embodiment::registered_objects_colliding(int arm,
                                                                  const Eigen::VectorXd& q) {
  planner::PlanningScene::StateScope keep(scene_);
  scene_.set_arm(arm, q);
  std::vector<std::string> names;
  for (const auto& c : scene_.collisions()) {
    const std::string& other = c.body2;
    if (!scene_.is_registered(other) || scene_.attached_arm(other)) continue;
    if (std::find(names.begin(), names.end(), other) == names.end()) names.push_back(other);
  }
  return names;
}

std::vector<std::string> Embodiment::pushable_floor_objects() {
  std::vector<std::string> names;
  if (config_.pushable_mass <= 0.0) return names;
  const mjModel* m = model();
  const mjData* d = data();
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != b || robot().is_robot_body(b) || m->body_jntnum[b] != 1 ||
        m->jnt_type[m->body_jntadr[b]] != mjJNT_FREE)
      continue;
    // Object frames sit at the bottom: on the floor the frame is at the floor.
    if (d->xpos[3 * b + 2] > 0.02 || m->body_subtreemass[b] > config_.pushable_mass) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    const bool held =
        std::any_of(held_.begin(), held_.end(), [&](const Held& h) { return h.body == b; });
    if (!name || held) continue;
    names.emplace_back(name);
  }
  return names;
}

std::vector<std::string> Embodiment::loose_objects_on_robot() {
  // From the simulation's contacts and poses (the planning scene's own checks would move its
  // state).
  std::vector<std::string> loose;
  const mjModel* m = model();
  const mjData* d = data();
  // Over the base: inside the horizontal outline of one of the base link's collision boxes.
  const int base = robot().root_body();
  auto over_base = [&](const double* p) {
    for (int g = m->body_geomadr[base]; g < m->body_geomadr[base] + m->body_geomnum[base]; ++g) {
      if (m->geom_type[g] != mjGEOM_BOX || m->geom_contype[g] == 0) continue;
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat +
                                                                               9 * g);
      const Eigen::Vector3d local =
          rot.transpose() *
          (Eigen::Vector3d(p[0], p[1], p[2]) -
           Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]));
      const mjtNum* size = m->geom_size + 3 * g;
      if (std::abs(local.x()) <= size[0] && std::abs(local.y()) <= size[1] && local.z() >= 0.0)
        return true;
    }
    return false;
  };
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != b || robot().is_robot_body(b)) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name || !scene_.is_registered(name) || scene_.attached_arm(name)) continue;
    if (over_base(d->xpos + 3 * b)) loose.emplace_back(name);
  }
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    for (const auto& [self, other] : {std::pair{b1, b2}, std::pair{b2, b1}}) {
      if (!robot().is_robot_body(self) || robot().is_robot_body(other)) continue;
      const char* name = mj_id2name(m, mjOBJ_BODY, m->body_rootid[other]);
      if (!name || !scene_.is_registered(name) || scene_.attached_arm(name)) continue;
      if (std::find(loose.begin(), loose.end(), name) == loose.end()) loose.emplace_back(name);
    }
  }
  return loose;
}

Outcome Embodiment::move_linear(int arm, const Pose& tcp, const std::string& primitive, bool check,
                                const std::vector<std::string>& ignore, const std::string& object) {
  Outcome o = begin(primitive, arm, object.empty() ? held_object(arm) : object);
  o.pose = tcp;
  sync();
  auto scope = scene_.without_objects(ignore);
  planner::LinearMotionOptions options = config_.linear;
  options.check_collisions = check;
  const Eigen::VectorXd start = robot().arm_positions(data(), arm);
  return execute_arm(o, arm_planner_.plan_linear(arm, start, tcp, options, config_.ik));
}

Outcome Embodiment::park(int arm) {
  planner::TrackingOptions tracking = config_.arm_tracking;
  tracking.settle_angular = std::max(tracking.settle_angular, config_.park_tolerance);
  return move_to_joints(arm, robot().arm(arm).park, "park", tracking);
}

Pose Embodiment::carry_pose(int arm) { return carry_pose(arm, config_.carry_sideways); }

Pose Embodiment::carry_pose(int arm, double sideways) {
  sync();
  const planner::BasePose base = robot().base_pose(data());
  const planner::ArmModel& a = robot().arm(arm);
  const int shoulder = model()->jnt_bodyid[a.joints.front().joint];
  const double side = robot().config().arms.at(static_cast<std::size_t>(arm)).side;
  const double z = data()->xpos[3 * shoulder + 2] + config_.carry_height;
  const double c = std::cos(base.yaw);
  const double s = std::sin(base.yaw);
  const double fx = config_.carry_forward;
  const double fy = side * sideways;
  const Eigen::Vector3d point(base.x + c * fx - s * fy, base.y + s * fx + c * fy, z);
  const std::string& object = held_object(arm);
  if (object.empty())  // empty hand: TCP level, pointing ahead
    return planner::make_pose_rpy(point, 0.0, 0.0, base.yaw);
  // Holding something: the object sits at the carry point in the orientation it has now
  // (upright, as it was grasped), and the TCP follows from the grasp.
  Pose object_pose = true_pose(object);
  object_pose.translation() = point;
  const Pose tcp_to_object = a.hand_to_tcp.inverse() * scene_.attached_offset(object);
  return object_pose * tcp_to_object.inverse();
}

Outcome Embodiment::carry(int arm) {
  Outcome o = reach(arm, carry_pose(arm), "carry");
  // Deep in a shelf or the fridge the carry pose in front of the robot lies inside the
  // furniture (or the way there does): the base backs out with the object in the hand, and the
  // arm tries once more from there.
  auto blocked = [](const Outcome& r) {
    return r.failure == Failure::kManipulationPoseUnreachable ||
           r.motion == planner::MotionStatus::kPlanningFailed;
  };
  if (blocked(o) && back_out(arm)) o = reach(arm, carry_pose(arm), "carry");
  // An open door on the arm's side (the fridge's, for the left hand: campaign 23) is in the
  // way of the upper arm swinging out to the side: the object is carried nearer the middle.
  for (const double share : {0.5, 0.0}) {
    if (!blocked(o)) break;
    o = reach(arm, carry_pose(arm, share * config_.carry_sideways), "carry");
  }
  return o;
}

bool Embodiment::back_out(int arm) {
  sync();
  const planner::BasePose start = robot().base_pose(data());
  const Eigen::VectorXd q = robot().arm_positions(data(), arm);
  planner::PlanningScene::StateScope keep(scene_);
  auto focus = scene_.focus_arm(arm);
  auto arm_free_at = [&](const planner::BasePose& base) {
    scene_.set_base(base);
    scene_.set_arm(arm, q);
    return !scene_.in_collision();
  };
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  for (const double step : {0.25, 0.15, 0.35}) {
    for (const auto& [fx, fy] :
         std::vector<std::pair<double, double>>{{-1, 0}, {-0.7, 0.7}, {-0.7, -0.7}}) {
      const planner::BasePose to{start.x + step * (c * fx - s * fy),
                                 start.y + step * (s * fx + c * fy), start.yaw};
      const planner::BasePose half{(start.x + to.x) / 2, (start.y + to.y) / 2, start.yaw};
      if (base_planner_->blocked(to, 0.0) || !arm_free_at(half) || !arm_free_at(to)) continue;
      drive_straight(start, to);
      return true;
    }
  }
  return false;
}

std::optional<planner::BasePlanResult> Embodiment::retrace_last_drive(
    const planner::BasePose& start, const planner::BasePose& goal,
    const planner::BasePlannerOptions& options) {
  if (last_drive_.size() < 2) return std::nullopt;
  const planner::BasePose& end = last_drive_.back();
  if (std::hypot(end.x - start.x, end.y - start.y) > config_.navigation_tolerance ||
      std::abs(planner::wrap_angle(end.yaw - start.yaw)) > config_.navigation_yaw_tolerance)
    return std::nullopt;
  std::vector<planner::BasePose> back(last_drive_.rbegin(), last_drive_.rend());
  back.front() = start;
  // Free when it was driven, but the arms or the objects around may have changed since.
  if (!base_planner_->path_free(back, 0.0)) return std::nullopt;
  planner::BasePlanResult onward = base_planner_->plan(back.back(), goal, options);
  if (onward.status != MotionStatus::kSuccess) return std::nullopt;
  onward.path.insert(onward.path.begin(), back.begin(), back.end() - 1);
  onward.straight_line = false;
  return onward;
}

void Embodiment::drive_straight(const planner::BasePose& from, const planner::BasePose& to) {
  const planner::BaseConfig& b = robot().config().base;
  const auto trajectory = planner::Trajectory::from_path(
      {Eigen::Vector3d(from.x, from.y, from.yaw), Eigen::Vector3d(to.x, to.y, to.yaw)},
      Eigen::Vector3d(0.5 * b.max_speed, 0.5 * b.max_speed, b.max_yaw_rate),
      Eigen::Vector3d(b.max_acceleration, b.max_acceleration, b.max_yaw_acceleration));
  controller_.follow_base(trajectory, config_.base_tracking, transport_monitor());
}

bool Embodiment::escape_contact() {
  sync();
  const planner::BasePose start = robot().base_pose(data());
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  for (const double step : {0.08, 0.16}) {
    for (const auto& [fx, fy] : std::vector<std::pair<double, double>>{{-1, 0},
                                                                       {0, 1},
                                                                       {0, -1},
                                                                       {1, 0},
                                                                       {-0.7, 0.7},
                                                                       {-0.7, -0.7},
                                                                       {0.7, 0.7},
                                                                       {0.7, -0.7}}) {
      const planner::BasePose to{start.x + step * (c * fx - s * fy),
                                 start.y + step * (s * fx + c * fy), start.yaw};
      if (base_planner_->blocked(to, 0.0)) continue;
      drive_straight(start, to);
      sync();
      const planner::BasePose now = robot().base_pose(data());
      if (!base_planner_->blocked(now, 0.0)) return true;
    }
  }
  return false;
}

bool Embodiment::step_away_to_park(int arm) {
  sync();
  const planner::BasePose start = robot().base_pose(data());
  const Eigen::VectorXd q = robot().arm_positions(data(), arm);
  const Eigen::VectorXd& park = robot().arm(arm).park;
  planner::PlanningScene::StateScope keep(scene_);
  auto loose = scene_.without_objects(loose_objects_on_robot());
  auto focus = scene_.focus_arm(arm);
  auto arm_free_at = [&](const planner::BasePose& base, const Eigen::VectorXd& joints) {
    scene_.set_base(base);
    scene_.set_arm(arm, joints);
    return !scene_.in_collision();
  };
  if (arm_free_at(start, park)) return false;  // nothing in the way of the park pose
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  for (const double step : {0.1, 0.2, 0.3}) {
    for (const auto& [fx, fy] : std::vector<std::pair<double, double>>{
             {-1, 0}, {-0.7, 0.7}, {-0.7, -0.7}, {0, 1}, {0, -1}, {1, 0}}) {
      const planner::BasePose to{start.x + step * (c * fx - s * fy),
                                 start.y + step * (s * fx + c * fy), start.yaw};
      const planner::BasePose half{(start.x + to.x) / 2, (start.y + to.y) / 2, start.yaw};
      if (base_planner_->blocked(to, 0.0) || !arm_free_at(half, q) || !arm_free_at(to, q) ||
          !arm_free_at(to, park))
        continue;
      drive_straight(start, to);
      return true;
    }
  }
  return false;
}

Outcome Embodiment::navigate(const planner::BasePose& goal) {
  Outcome o = begin("navigate", -1, "");
  o.pose = planner::make_pose_rpy(Eigen::Vector3d(goal.x, goal.y, 0.0), 0.0, 0.0, goal.yaw);
  // Arms that hold nothing go to their park pose first (the footprint the base plans for).
  for (int a = 0; a < robot().arm_count(); ++a) {
    if (!held_object(a).empty()) continue;
    if ((robot().arm_positions(data(), a) - robot().arm(a).park).cwiseAbs().maxCoeff() <
        config_.park_tolerance)
      continue;
    step_away_to_park(a);
    Outcome parked = park(a);
    if (!parked.ok()) {
      o.failure = parked.failure;
      o.motion = parked.motion;
      o.detail = "parking the " + parked.arm + " arm before driving: " + parked.detail;
      return finish(o);
    }
  }
  sync();
  planner::BasePlannerOptions options = config_.base_planning;
  options.seed = next_seed();
  planner::BasePose start = robot().base_pose(data());
  planner::BasePlanResult plan = base_planner_->plan(start, goal, options);
  // A base left touching furniture (a drawer or door dragged it there) first backs out of
  // contact by a short unchecked straight move, then plans again.
  if (plan.status == MotionStatus::kPlanningFailed &&
      plan.detail.rfind("start in collision", 0) == 0 && escape_contact()) {
    sync();
    start = robot().base_pose(data());
    plan = base_planner_->plan(start, goal, options);
  }
  // RRTConnect may not find the way back out of a narrow pocket (between a chair and the table)
  // that the last drive threaded into; retracing that drive does.
  if (plan.status == MotionStatus::kPlanningFailed && plan.detail.rfind("no path", 0) == 0) {
    if (auto retraced = retrace_last_drive(start, goal, options)) plan = std::move(*retraced);
  }
  // A laundry basket left in the passage between the island and the counters (with the
  // fridge door open beyond it) closed the way to the west of the kitchen (campaign 23's
  // episode 43): when no way around exists, the base drives as if light things on the floor
  // were not there, slowly, and pushes them aside. A base that stalled pushing them, wedged
  // against one where no short move backs it out, drives on the same way (campaign 25: each
  // learned robot's first drive of one episode ended so, and every later drive failed).
  double speed = 1.0;
  std::string pushing;  // "pushing ... aside: ", said when that drive fails
  if (plan.status == MotionStatus::kPlanningFailed &&
      (plan.detail.rfind("no path", 0) == 0 || plan.detail.rfind("start in collision", 0) == 0)) {
    const std::vector<std::string> pushable = pushable_floor_objects();
    if (!pushable.empty()) {
      auto ignore = scene_.without_objects(pushable);
      planner::BasePlanResult through = base_planner_->plan(start, goal, options);
      if (through.status == MotionStatus::kSuccess) {
        plan = std::move(through);
        speed = config_.push_speed;
        pushing = fmt::format("pushing {} aside: ", fmt::join(pushable, ", "));
      }
    }
  }
  o.motion = plan.status;
  if (plan.status != MotionStatus::kSuccess) {
    o.failure = Failure::kLocationNotReached;
    o.detail = plan.detail;
    return finish(o);
  }
  std::vector<Eigen::VectorXd> path;
  for (const auto& p : plan.path) path.push_back(Eigen::Vector3d(p.x, p.y, p.yaw));
  const planner::BaseConfig& b = robot().config().base;
  const auto trajectory = planner::Trajectory::from_path(
      path, Eigen::Vector3d(speed * b.max_speed, speed * b.max_speed, speed * b.max_yaw_rate),
      Eigen::Vector3d(b.max_acceleration, b.max_acceleration, b.max_yaw_acceleration));
  const auto result =
      controller_.follow_base(trajectory, config_.base_tracking, transport_monitor());
  last_drive_ = plan.path;
  o.motion = result.status;
  if (result.aborted) {
    o.failure = Failure::kObjectLost;
    o.detail = pushing + result.detail;
    return finish(o);
  }
  const planner::BasePose reached = robot().base_pose(data());
  const double error = std::hypot(reached.x - goal.x, reached.y - goal.y);
  const double yaw_error = std::abs(planner::wrap_angle(reached.yaw - goal.yaw));
  if (result.status != MotionStatus::kSuccess || error > config_.navigation_tolerance ||
      yaw_error > config_.navigation_yaw_tolerance) {
    o.failure = Failure::kLocationNotReached;
    o.detail = fmt::format("{}base stopped {:.3f} m / {:.3f} rad from the goal{}{}", pushing, error,
                           yaw_error, result.detail.empty() ? "" : ": ", result.detail);
  }
  return finish(o);
}

Outcome Embodiment::move_torso(double height) {
  Outcome o = begin("move-torso", -1, "");
  if (!robot().has_torso()) {
    o.failure = Failure::kManipulationPoseUnreachable;
    o.detail = "the robot has no torso joint";
    return finish(o);
  }
  const planner::JointRef& torso = robot().torso();
  if (height < torso.lower || height > torso.upper) {
    o.failure = Failure::kManipulationPoseUnreachable;
    o.motion = MotionStatus::kNoIkSolution;
    o.detail = fmt::format("torso height {:.3f} m outside [{:.3f}, {:.3f}]", height, torso.lower,
                           torso.upper);
    return finish(o);
  }
  std::vector<Eigen::VectorXd> path{Eigen::VectorXd::Constant(1, data()->qpos[torso.qpos]),
                                    Eigen::VectorXd::Constant(1, height)};
  const auto trajectory = planner::Trajectory::from_path(
      path, Eigen::VectorXd::Constant(1, config_.torso_speed), Eigen::VectorXd::Constant(1, 0.2));
  const auto result =
      controller_.follow({torso}, trajectory, config_.arm_tracking, transport_monitor());
  o.motion = result.status;
  if (result.aborted)
    o.failure = Failure::kObjectLost;
  else if (result.status != MotionStatus::kSuccess)
    o.failure = Failure::kControlFailed;
  o.detail = result.detail;
  return finish(o);
}

Outcome Embodiment::look_at(const Eigen::Vector3d& point) {
  Outcome o = begin("look", -1, "");
  o.pose = planner::make_pose(point, Eigen::Quaterniond::Identity());
  if (!robot().has_head()) {
    o.failure = Failure::kManipulationPoseUnreachable;
    o.detail = "the robot has no pan/tilt head";
    return finish(o);
  }
  const planner::JointRef& pan = robot().head_pan();
  const planner::JointRef& tilt = robot().head_tilt();
  const mjModel* m = model();
  const mjData* d = data();
  // Pan in the frame of the pan link's parent, tilt from the tilt joint's anchor.
  const int pan_body = m->jnt_bodyid[pan.joint];
  const int parent = m->body_parentid[pan_body];
  const Pose parent_pose = planner::body_pose(d, parent);
  const Eigen::Vector3d in_parent = parent_pose.inverse() * point;
  const Eigen::Vector3d pan_origin(m->body_pos[3 * pan_body], m->body_pos[3 * pan_body + 1],
                                   m->body_pos[3 * pan_body + 2]);
  const Eigen::Vector3d rel = in_parent - pan_origin;
  const double pan_angle = std::atan2(rel.y(), rel.x());
  const int tilt_body = m->jnt_bodyid[tilt.joint];
  const Eigen::Vector3d tilt_offset(m->body_pos[3 * tilt_body], m->body_pos[3 * tilt_body + 1],
                                    m->body_pos[3 * tilt_body + 2]);
  // In the tilted plane: target relative to the tilt axis, camera offset from that axis.
  const double dx = std::hypot(rel.x(), rel.y()) - tilt_offset.x();
  const double dz = rel.z() - tilt_offset.z();
  double cx = 0.0;
  double cz = 0.0;
  const int cam = robot().head_camera();
  if (cam >= 0 && m->cam_bodyid[cam] == tilt_body) {
    cx = m->cam_pos[3 * cam];
    cz = m->cam_pos[3 * cam + 2];
  }
  // Fixed-point iteration: the optical axis (+x of the tilt link) through the target.
  double tilt_angle = std::atan2(-dz, dx);
  for (int i = 0; i < 20; ++i) {
    const double ex = std::cos(tilt_angle) * cx + std::sin(tilt_angle) * cz;
    const double ez = -std::sin(tilt_angle) * cx + std::cos(tilt_angle) * cz;
    tilt_angle = std::atan2(-(dz - ez), dx - ex);
  }
  if (pan_angle < pan.lower || pan_angle > pan.upper || tilt_angle < tilt.lower ||
      tilt_angle > tilt.upper) {
    o.failure = Failure::kManipulationPoseUnreachable;
    o.motion = MotionStatus::kNoIkSolution;
    o.detail =
        fmt::format("look target needs pan {:.2f} / tilt {:.2f} rad, outside the head's range",
                    pan_angle, tilt_angle);
    return finish(o);
  }
  std::vector<Eigen::VectorXd> path{Eigen::Vector2d(d->qpos[pan.qpos], d->qpos[tilt.qpos]),
                                    Eigen::Vector2d(pan_angle, tilt_angle)};
  const auto trajectory = planner::Trajectory::from_path(
      path, Eigen::Vector2d::Constant(config_.head_speed), Eigen::Vector2d::Constant(3.0));
  planner::TrackingOptions tracking = config_.arm_tracking;
  tracking.settle_angular = 0.02;
  const auto result = controller_.follow({pan, tilt}, trajectory, tracking);
  o.motion = result.status;
  if (result.status != MotionStatus::kSuccess) {
    o.failure = Failure::kControlFailed;
    o.detail = result.detail;
  }
  return finish(o);
}

}  // namespace autoexp::scenario
