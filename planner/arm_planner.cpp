// Straight-line-first, then RRTConnect arm planning; Cartesian straight lines by IK.
#include "planner/arm_planner.h"

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>

#include "planner/internal/seeded_sampler.h"
#include "planner/internal/shortcut.h"

namespace autoexp::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Restores the scene's padding when a query that had to relax it ends.
class PaddingScope {
 public:
  explicit PaddingScope(PlanningScene& scene) : scene_(scene), saved_(scene.config().padding) {}
  ~PaddingScope() { scene_.set_padding(saved_); }
  PaddingScope(const PaddingScope&) = delete;
  PaddingScope& operator=(const PaddingScope&) = delete;

 private:
  PlanningScene& scene_;
  double saved_;
};

std::string describe_collision(PlanningScene& scene) {
  const auto hits = scene.collisions();
  if (hits.empty()) return "outside its side of the work space";
  return fmt::format("{} touches {} ({:.3f} m)", hits[0].body1, hits[0].body2, hits[0].distance);
}

}  // namespace

bool ArmPlanner::valid_state(int arm, const Eigen::VectorXd& q, bool split, double margin) {
  scene_.set_arm(arm, q);
  if (scene_.in_collision()) return false;
  if (!split) return true;
  // Thesis 6.2.2 work-space split: every link of the arm stays on its own side of the base.
  const RobotModel& robot = scene_.robot();
  const double side = robot.config().arms[static_cast<std::size_t>(arm)].side;
  if (side == 0.0) return true;
  const mjModel* m = scene_.model();
  const mjData* d = scene_.data();
  const Pose base_inverse = body_pose(d, robot.root_body()).inverse();
  const ArmModel& a = robot.arm(arm);
  auto on_side = [&](int body) {
    const Eigen::Vector3d p =
        base_inverse *
        Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    return side * p.y() >= -margin;
  };
  for (std::size_t j = 1; j < a.joints.size(); ++j)
    if (!on_side(m->jnt_bodyid[a.joints[j].joint])) return false;
  for (int b : a.hand_bodies)
    if (!on_side(b)) return false;
  return true;
}

ArmPlanResult ArmPlanner::plan_to_joints(int arm, const Eigen::VectorXd& start,
                                         const Eigen::VectorXd& goal,
                                         const ArmPlannerOptions& options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ArmPlanResult result;
  result.path.arm = arm;
  const std::size_t checks_before = scene_.check_count();
  const ArmModel& a = scene_.robot().arm(arm);
  const auto n = static_cast<unsigned>(a.joints.size());
  PlanningScene::StateScope state_scope(scene_);
  PaddingScope padding_scope(scene_);
  scene_.forward();
  auto focus = scene_.focus_arm(arm);

  // Start and goal must be valid; a start that only violates the padding (just grasped,
  // just put down) is planned from with the padding relaxed to zero.
  auto check_endpoint = [&](const Eigen::VectorXd& q, const char* which) -> bool {
    if (valid_state(arm, q, options.workspace_split, options.split_margin)) return true;
    if (scene_.config().padding > 0.0) {
      const double saved = scene_.set_padding(0.0);
      if (valid_state(arm, q, options.workspace_split, options.split_margin)) return true;
      scene_.set_padding(saved);
    }
    scene_.set_arm(arm, q);
    result.detail = fmt::format("{} state in collision: {}", which, describe_collision(scene_));
    result.start_in_collision = std::string_view(which) == "start";
    result.goal_in_collision = std::string_view(which) == "goal";
    return false;
  };
  std::optional<Eigen::VectorXd> escaped;
  auto check_start = [&]() -> bool {
    if (check_endpoint(start, "start")) return true;
    escaped = escape_start(arm, start, options);
    // Wedged in (a hand in a half-open dishwasher): every nearby state is within the padding.
    // Leave to a state that touches nothing and plan on with the padding relaxed to zero, as
    // for a start that only violates the padding.
    if (!escaped && scene_.config().padding > 0.0) {
      const double saved = scene_.set_padding(0.0);
      escaped = escape_start(arm, start, options);
      if (!escaped) scene_.set_padding(saved);
    }
    if (!escaped) return false;
    result.detail.clear();
    return true;
  };
  if (!check_start() || !check_endpoint(goal, "goal")) {
    result.status = MotionStatus::kPlanningFailed;
    result.checks = scene_.check_count() - checks_before;
    return result;
  }

  // Joint space with the joint limits as bounds, seeded sampling, MuJoCo validity.
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned j = 0; j < n; ++j) {
    bounds.setLow(j, a.joints[j].lower);
    bounds.setHigh(j, a.joints[j].upper);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator(internal::seeded_sampler_allocator(options.seed));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  Eigen::VectorXd q(n);
  si->setStateValidityChecker([&](const ob::State* state) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned j = 0; j < n; ++j) q[j] = values[j];
    return valid_state(arm, q, options.workspace_split, options.split_margin);
  });
  si->setStateValidityCheckingResolution(options.resolution);
  si->setup();

  // A start just outside a limit is planned from the nearest point inside; the path still
  // begins at the real start (a step of at most limit_tolerance per joint).
  Eigen::VectorXd inside = start;
  for (unsigned j = 0; j < n; ++j) {
    const double lower = a.joints[j].lower;
    const double upper = a.joints[j].upper;
    if (start[j] < lower - options.limit_tolerance || start[j] > upper + options.limit_tolerance ||
        goal[j] < lower || goal[j] > upper) {
      const bool bad_start =
          start[j] < lower - options.limit_tolerance || start[j] > upper + options.limit_tolerance;
      result.status = MotionStatus::kPlanningFailed;
      result.detail = fmt::format("{} joint {} at {:.4f} is outside its limits [{:.4f}, {:.4f}]",
                                  bad_start ? "start" : "goal", j, bad_start ? start[j] : goal[j],
                                  lower, upper);
      result.checks = scene_.check_count() - checks_before;
      return result;
    }
    inside[j] = std::clamp(start[j], lower, upper);
  }
  if (escaped) inside = *escaped;
  const bool clamped = inside != start;  // the path's first step: into the limits, or clear
  ob::ScopedState<ob::RealVectorStateSpace> s(space);
  ob::ScopedState<ob::RealVectorStateSpace> g(space);
  for (unsigned j = 0; j < n; ++j) {
    s[j] = inside[j];
    g[j] = goal[j];
  }
  auto finish = [&](const std::vector<const ob::State*>& states) {
    if (clamped) result.path.waypoints.push_back(start);
    for (const ob::State* state : states) {
      const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
      Eigen::VectorXd w(n);
      for (unsigned j = 0; j < n; ++j) w[j] = values[j];
      result.path.waypoints.push_back(w);
    }
    result.status = MotionStatus::kSuccess;
    result.checks = scene_.check_count() - checks_before;
  };

  // The direct line first (thesis: "try a straight line first").
  if (options.try_straight_line && si->checkMotion(s.get(), g.get())) {
    result.straight_line = true;
    finish({s.get(), g.get()});
    return result;
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  auto rrt = std::make_shared<og::RRTConnect>(si);
  if (options.range > 0.0) rrt->setRange(options.range);
  rrt->setProblemDefinition(pdef);
  rrt->setup();
  ob::IterationTerminationCondition iterations(options.max_iterations);
  const ob::PlannerStatus status = rrt->solve(iterations);
  result.iterations = iterations.getTimesCalled();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = MotionStatus::kPlanningFailed;
    result.detail = fmt::format("no path within {} RRTConnect iterations", options.max_iterations);
    result.checks = scene_.check_count() - checks_before;
    return result;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  Rng rng(stream_seed(options.seed, "shortcut"));
  internal::shortcut_path(si, *path, rng, options.shortcut_iterations);
  std::vector<const ob::State*> states(path->getStates().begin(), path->getStates().end());
  finish(states);
  return result;
}

std::optional<Eigen::VectorXd> ArmPlanner::escape_start(int arm, const Eigen::VectorXd& start,
                                                        const ArmPlannerOptions& options) {
  if (options.start_escape_radius <= 0.0 || options.start_escape_samples <= 0) return std::nullopt;
  const ArmModel& a = scene_.robot().arm(arm);
  Eigen::VectorXd centre = start;
  for (Eigen::Index j = 0; j < centre.size(); ++j)
    centre[j] = std::clamp(start[j], a.joints[static_cast<std::size_t>(j)].lower,
                           a.joints[static_cast<std::size_t>(j)].upper);
  Rng rng(stream_seed(options.seed, "start-escape"));
  Eigen::VectorXd q = centre;
  // Nearest first: the radius grows with the samples, so the first free state is a short step.
  for (int k = 1; k <= options.start_escape_samples; ++k) {
    const double radius = options.start_escape_radius * k / options.start_escape_samples;
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      const auto& joint = a.joints[static_cast<std::size_t>(j)];
      q[j] = std::clamp(centre[j] + rng.uniform(-radius, radius), joint.lower, joint.upper);
    }
    if (valid_state(arm, q, options.workspace_split, options.split_margin)) return q;
  }
  scene_.set_arm(arm, start);
  return std::nullopt;
}

ArmPlanResult ArmPlanner::plan_to_pose(int arm, const Eigen::VectorXd& start, const Pose& tcp_goal,
                                       const ArmPlannerOptions& options,
                                       const IkOptions& ik_options) {
  IkOptions ik = ik_options;
  ik.seed = stream_seed(options.seed, "goal-ik");
  if (options.workspace_split) {
    ik.accept = [&](const Eigen::VectorXd& q) {
      const bool ok = valid_state(arm, q, true, options.split_margin);
      scene_.set_arm(arm, start);
      return ok;
    };
  }
  const IkResult solution = ik_.solve(arm, tcp_goal, start, ik);
  if (!solution.success) {
    ArmPlanResult result;
    result.path.arm = arm;
    result.status = MotionStatus::kNoIkSolution;
    result.detail = solution.detail.rfind("rejected", 0) == 0
                        ? "no IK solution on the arm's side of the work space"
                        : solution.detail;
    return result;
  }
  return plan_to_joints(arm, start, solution.q, options);
}

ArmPlanResult ArmPlanner::plan_linear(int arm, const Eigen::VectorXd& start, const Pose& tcp_goal,
                                      const LinearMotionOptions& options,
                                      const IkOptions& ik_options) {
  ArmPlanResult result;
  result.path.arm = arm;
  result.straight_line = true;
  const std::size_t checks_before = scene_.check_count();
  PlanningScene::StateScope state_scope(scene_);
  scene_.forward();
  auto focus = scene_.focus_arm(arm);
  const Pose from = ik_.forward(arm, start);
  const double distance = (tcp_goal.translation() - from.translation()).norm();
  const double angle = Eigen::AngleAxisd(tcp_goal.linear() * from.linear().transpose()).angle();
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::max(distance / options.step, angle / 0.05))));
  Eigen::VectorXd q = start;
  result.path.waypoints.push_back(start);
  for (int k = 1; k <= steps; ++k) {
    const Pose target = interpolate(from, tcp_goal, static_cast<double>(k) / steps);
    const IkResult r = ik_.solve_local(arm, target, q, ik_options);
    if (!r.success) {
      result.status = MotionStatus::kNoIkSolution;
      result.detail = fmt::format("linear motion: waypoint {}/{} {}", k, steps, r.detail);
      return result;
    }
    const double jump = (r.q - q).cwiseAbs().maxCoeff();
    if (jump > options.max_joint_jump) {
      result.status = MotionStatus::kNoIkSolution;
      result.detail =
          fmt::format("linear motion: joint jump of {:.3f} rad at waypoint {}/{}", jump, k, steps);
      return result;
    }
    if (options.check_collisions) {
      scene_.set_arm(arm, r.q);
      if (scene_.in_collision()) {
        result.status = MotionStatus::kPlanningFailed;
        result.detail = fmt::format("linear motion blocked at waypoint {}/{}: {}", k, steps,
                                    describe_collision(scene_));
        scene_.set_arm(arm, start);
        return result;
      }
    }
    q = r.q;
    result.path.waypoints.push_back(q);
  }
  scene_.set_arm(arm, start);
  result.status = MotionStatus::kSuccess;
  result.checks = scene_.check_count() - checks_before;
  return result;
}

int ArmPlanner::first_invalid_segment(const JointPath& path, double step) {
  PlanningScene::StateScope state_scope(scene_);
  scene_.forward();
  auto focus = scene_.focus_arm(path.arm);
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const Eigen::VectorXd& a = path.waypoints[i];
    const Eigen::VectorXd& b = path.waypoints[i + 1];
    const int samples =
        std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
    for (int k = 0; k <= samples; ++k) {
      scene_.set_arm(path.arm, a + (b - a) * (static_cast<double>(k) / samples));
      if (scene_.in_collision()) return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace autoexp::planner
