// The atomic plans: process-module calls and the translation of their outcomes into failures.
#include "scenario/plans/process_plans.h"

#include <fmt/format.h>

#include <cmath>

#include "scenario/plans/robot.h"

#if __has_include("scenario/process/articulation.h")
#include "scenario/process/articulation.h"
#define AUTOEXP_HAS_ARTICULATION 1
#else
#define AUTOEXP_HAS_ARTICULATION 0
#endif

namespace autoexp::scenario::plans {

using planner::Pose;

nlohmann::json frame_json(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"position", {p.translation().x(), p.translation().y(), p.translation().z()}},
          {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

Pose frame_from_json(const nlohmann::json& j) {
  const auto& p = j.at("position");
  const auto& q = j.at("quaternion");
  return planner::make_pose(
      Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()),
      Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                         q[3].get<double>())
          .normalized());
}

namespace {

int arm_index(const std::string& arm) { return robot().body().arm(arm); }

}  // namespace

void throw_on_failure(const Outcome& o, nlohmann::json details) {
  if (o.ok()) return;
  if (!details.is_object()) details = nlohmann::json::object();
  details["primitive"] = o.primitive;
  if (!o.arm.empty()) details["arm"] = o.arm;
  if (!o.object.empty()) {
    details["object"] = o.object;
    const int index = robot().world().object_index(o.object);
    if (index >= 0 && !details.contains("object-type")) {
      details["object-type"] = robot().world().objects()[static_cast<std::size_t>(index)].type;
    }
  }
  details["motion"] = std::string(planner::to_string(o.motion));
  const std::string message = o.primitive + ": " + (o.detail.empty() ? "failed" : o.detail);
  switch (o.failure) {
    case Failure::kNone:
      return;
    case Failure::kLocationNotReached:
      throw LocationNotReached(message, details);
    case Failure::kManipulationPoseUnreachable:
      throw ManipulationPoseUnreachable(message, details);
    case Failure::kManipulationFailed:
      if (o.motion == planner::MotionStatus::kPlanningFailed)
        throw PlanningFailed(message, details);
      throw ManipulationFailed(message, details);
    case Failure::kControlFailed:
      throw ControlFailed(message, details);
    case Failure::kObjectLost:
      throw ObjectLost(message, details);
  }
  throw ManipulationFailed(message, details);
}

const Plan<void(const Designator&)> navigate{
    "Navigate", {"location"}, [](const Designator& location) {
      const nlohmann::json& p = location.at("pose");
      const planner::BasePose goal{p.at("x").get<double>(), p.at("y").get<double>(),
                                   p.at("yaw").get<double>()};
      Robot& r = robot();
      const std::string where = location.text("name", location.text("for"));
      // A robot boxed in (by doors it left open, between a chair and the table, beside a drawer
      // its arm cannot park past) would try one impossible drive after another, each exhausting
      // RRTConnect: after a few from this very pose the next fails at once, until it moves or
      // closes a container.
      const Vec3 here = r.world().base_pose();
      if (r.boxed_in()) {
        throw LocationNotReached(fmt::format("boxed in: the last {} drives from here found no path",
                                             r.drives_without_path(here)),
                                 {{"location", where}});
      }
      const Outcome o = r.body().navigate(goal);
      r.note_drive(here, no_drive_from_here(o));
      throw_on_failure(o, {{"location", where}});
    }};

const Plan<void(double)> move_torso{"MovingTorso", {"height"}, [](double height) {
                                      throw_on_failure(robot().body().move_torso(height));
                                    }};

const Plan<void(const Designator&)> look_at{
    "HeadMovement", {"location"}, [](const Designator& location) {
      const nlohmann::json& p = location.at("point");
      throw_on_failure(robot().body().look_at(Eigen::Vector3d(
                           p[0].get<double>(), p[1].get<double>(), p[2].get<double>())),
                       {{"location", location.text("name")}});
    }};

const Plan<std::vector<Designator>(const Designator&)> perceive_objects{
    "PerceivingObjects", {"object"}, [](const Designator& object) {
      Robot& r = robot();
      // The camera image is taken with the robot standing still.
      const std::string type = object.text("type");
      const std::string where = object.text("location");
      PerceptionRegion region;
      region.location = where;
      const std::vector<PerceivedObject> seen =
          r.perception().see(PerceptionQuery::of_type(type), region);
      rtp("object-type", type);
      rtp("location", where);
      rtp("detections", static_cast<double>(seen.size()));
      const bool include_placed = object.get<bool>("include-placed").value_or(false);
      std::vector<Designator> matches;
      for (const auto& p : seen) {
        // already on the table: not this task's (unless looking for free space)
        if (r.placed().count(p.name) && !include_placed) continue;
        const auto& q = p.pose.quaternion;
        const double yaw =
            std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
        Designator d = object.with_all({{"name", p.name},
                                        {"type", p.type},
                                        {"location", p.location},
                                        {"pose",
                                         {{"x", p.pose.position[0]},
                                          {"y", p.pose.position[1]},
                                          {"z", p.pose.position[2]},
                                          {"yaw", yaw}}},
                                        {"color", p.color_name},
                                        {"shape", p.shape},
                                        {"visible-fraction", p.visible_fraction}});
        if (auto known = r.belief(p.name)) known->equate(d);
        r.believe(d);
        PlanRuntime::current().record_designator(d, "perceptionResult");
        matches.push_back(d);
      }
      if (matches.empty()) {
        throw ObjectNotFound(fmt::format("no {} seen{}", type.empty() ? "object" : type,
                                         where.empty() ? "" : " at " + where),
                             {{"object-type", type}, {"location", where}});
      }
      return matches;
    }};

const Plan<void(const std::string&)> open_gripper{
    "OpeningAGripper", {"arm"}, [](const std::string& arm) {
      Embodiment& body = robot().body();
      const int a = arm_index(arm);
      const planner::ArmConfig& ac = body.robot().config().arms.at(static_cast<std::size_t>(a));
      body.controller().set_gripper(a, ac.gripper.open);
      body.controller().wait_gripper(a, 0.5);
    }};

const Plan<void(const Designator&)> move_arm{
    "ArmMovement", {"action"}, [](const Designator& action) {
      Embodiment& body = robot().body();
      const std::string arm = action.text("arm");
      const std::string motion = action.text("motion");
      const std::string object = action.text("object");
      rtp("arm", arm);
      rtp("motion", motion);
      const int a = arm_index(arm);
      if (motion == "pre-grasp" || motion == "grasp") {
        const Pose frame = frame_from_json(action.at("grasp-frame"));
        const double width =
            action.has("grasp-width") ? action.at("grasp-width").get<double>() : 0.0;
        throw_on_failure(motion == "pre-grasp" ? body.pregrasp(a, object, frame, width)
                                               : body.grasp(a, object, frame));
        return;
      }
      if (motion == "retract") {
        throw_on_failure(body.retract(a));  // out of contact, then parked
        return;
      }
      throw std::invalid_argument("move_arm: unknown motion '" + motion + "'");
    }};

const Plan<void(const std::string&, const std::string&)> close_gripper{
    "ClosingAGripper", {"arm", "object"}, [](const std::string& arm, const std::string& object) {
      throw_on_failure(robot().body().enclose(arm_index(arm), object));
    }};

const Plan<void(const std::string&)> lift_object{
    "LiftingAnObject", {"arm"}, [](const std::string& arm) {
      throw_on_failure(robot().body().lift(arm_index(arm)));
    }};

const Plan<void(const std::string&)> carry_object{
    "CarryingAnObject", {"arm"}, [](const std::string& arm) {
      throw_on_failure(robot().body().carry(arm_index(arm)));
    }};

const Plan<void(const std::string&, const Designator&)> put_down_object{
    "PuttingDownAnObject",
    {"arm", "location"},
    [](const std::string& arm, const Designator& location) {
      const nlohmann::json& p = location.at("object-pose");
      const Pose target =
          planner::make_pose_rpy(Eigen::Vector3d(p.at("x").get<double>(), p.at("y").get<double>(),
                                                 p.at("z").get<double>()),
                                 0, 0, p.at("yaw").get<double>());
      throw_on_failure(robot().body().put_down(arm_index(arm), target),
                       {{"location", location.text("name")}});
    }};

const Plan<void(const std::string&)> park_arm{
    "ParkingArms", {"arm"}, [](const std::string& arm) {
      throw_on_failure(robot().body().park(arm_index(arm)));
    }};

namespace {

void articulate(const std::string& container, const std::string& arm, double degree) {
  Robot& r = robot();
  const Container& c = r.knowledge().container(container);
  rtp("container", container);
  rtp("arm", arm);
  rtp("container-state", r.world().is_open(container) ? "open" : "closed");
  rtp("opening-degree", r.world().opening_degree(container));
#if AUTOEXP_HAS_ARTICULATION
  Embodiment& body = r.body();
  const mjModel* m = body.model();
  const mjData* d = body.data();
  const int site = mj_name2id(m, mjOBJ_SITE, c.handle_site.c_str());
  if (site < 0) throw std::runtime_error("no handle site " + c.handle_site);
  // TCP x along the handle approach, y along the finger closing direction (world, closed),
  // expressed in the handle site's frame.
  const Pose handle = planner::site_pose(d, site);
  const Eigen::Vector3d x(c.handle_approach[0], c.handle_approach[1], c.handle_approach[2]);
  const Eigen::Vector3d y(c.handle_closing[0], c.handle_closing[1], c.handle_closing[2]);
  Eigen::Matrix3d world_grasp;
  world_grasp.col(0) = x.normalized();
  world_grasp.col(1) = y.normalized();
  world_grasp.col(2) = x.normalized().cross(y.normalized());
  Pose grasp = Pose::Identity();
  grasp.linear() = handle.linear().transpose() * world_grasp;
  const ContainerJoint joint =
      articulation_from_model(m, d, c.joint, c.handle_site, grasp, container);
  throw_on_failure(scenario::articulate(body, arm_index(arm), joint, degree),
                   {{"location", container}});
#else
  (void)c;
  (void)degree;
  throw ArticulationFailed("no articulation process module in this build",
                           {{"location", container}, {"arm", arm}});
#endif
}

}  // namespace

const Plan<void(const std::string&, const std::string&, double)> open_container{
    "OpeningAContainer",
    {"container", "arm", "degree"},
    [](const std::string& container, const std::string& arm, double degree) {
      articulate(container, arm, degree);
      robot().opened(container);
    }};

const Plan<void(const std::string&, const std::string&)> close_container{
    "ClosingAContainer",
    {"container", "arm"},
    [](const std::string& container, const std::string& arm) {
      articulate(container, arm, 0.0);
      robot().closed(container);
    }};

const Grasp& knowledge_grasp(const std::string& object_type, const std::string& grasp_name) {
  for (const auto& candidate : robot().knowledge().grasps(object_type)) {
    if (candidate.name == grasp_name) return candidate;
  }
  throw std::out_of_range("no grasp '" + grasp_name + "' for " + object_type);
}

Pose grasp_frame(const std::string& object_type, const std::string& grasp_name, double object_yaw,
                 double object_x, double object_y, double bx, double by, double tilt) {
  const Grasp* g = &knowledge_grasp(object_type, grasp_name);
  const Eigen::Vector3d approach(g->approach[0], g->approach[1], g->approach[2]);
  const Eigen::Vector3d closing(g->closing[0], g->closing[1], g->closing[2]);
  const Eigen::Vector3d position(g->position[0], g->position[1], g->position[2]);
  // Direction from the robot to the object in the object frame (ground plane).
  const double toward = std::atan2(object_y - by, object_x - bx) - object_yaw;
  const Eigen::Vector2d want(std::cos(toward), std::sin(toward));
  // Score of a rotation about z: a horizontal approach should point away from the robot, a
  // vertical one should close across the robot's line of sight.
  auto score = [&](double theta) {
    const Eigen::Matrix3d rz =
        Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d a = rz * approach;
    const Eigen::Vector3d c = rz * closing;
    const Eigen::Vector2d ah(a.x(), a.y());
    if (ah.norm() > 0.3) return ah.normalized().dot(want);
    const Eigen::Vector2d ch(c.x(), c.y());
    return ch.norm() > 1e-6 ? std::abs(ch.normalized().dot(Eigen::Vector2d(-want.y(), want.x())))
                            : 0.0;
  };
  double best = 0.0, best_score = -1e9;
  const int steps = g->symmetry == 0 ? 72 : g->symmetry;
  for (int k = 0; k < steps; ++k) {
    const double theta = 2 * M_PI * k / steps;
    const double s = score(theta);
    if (s > best_score + 1e-9) {
      best_score = s;
      best = theta;
    }
  }
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(best, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d r;
  r.col(0) = (rz * approach).normalized();
  r.col(1) = (rz * closing).normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  Pose out = Pose::Identity();
  out.linear() = r;
  out.translation() = rz * position;
  if (tilt != 0.0 && std::abs(r.col(0).z()) < 0.3) {
    // A side grasp tipped down about the closing axis (the forearm stays above a counter's
    // edge), whichever sign points the approach downwards.
    const Eigen::Matrix3d plus = r * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).matrix();
    const Eigen::Matrix3d minus = r * Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()).matrix();
    out.linear() = plus.col(0).z() <= minus.col(0).z() ? plus : minus;
  }
  return out;
}

}  // namespace autoexp::scenario::plans
