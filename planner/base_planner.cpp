// SE(2) base planning with MuJoCo collision checks.
#include "planner/base_planner.h"

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/internal/seeded_sampler.h"
#include "planner/internal/shortcut.h"

namespace autoexp::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;

BasePlanner::BasePlanner(PlanningScene& scene) : scene_(scene) {
  // Extent of static, non-robot, non-plane geometry (walls bound the room).
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  bool any = false;
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (scene.robot().is_robot_body(body)) continue;
    if (m->geom_type[g] == mjGEOM_PLANE) {
      // A wall plane (horizontal normal n pointing into the room) bounds one side.
      const double nx = d->geom_xmat[9 * g + 2];
      const double ny = d->geom_xmat[9 * g + 5];
      const double* p = d->geom_xpos + 3 * g;
      if (nx > 0.9) lo[0] = std::min(lo[0], p[0]);
      if (nx < -0.9) hi[0] = std::max(hi[0], p[0]);
      if (ny > 0.9) lo[1] = std::min(lo[1], p[1]);
      if (ny < -0.9) hi[1] = std::max(hi[1], p[1]);
      any = any || std::abs(nx) > 0.9 || std::abs(ny) > 0.9;
      continue;
    }
    if (m->body_weldid[body] != 0) continue;  // moves: not part of the room's outline
    // Boxes: exact world-axis half extents |R|·size; other shapes: the bounding sphere.
    for (int k = 0; k < 2; ++k) {
      double half = m->geom_rbound[g];
      if (m->geom_type[g] == mjGEOM_BOX) {
        half = 0.0;
        for (int c = 0; c < 3; ++c)
          half += std::abs(d->geom_xmat[9 * g + 3 * k + c]) * m->geom_size[3 * g + c];
      }
      lo[k] = std::min(lo[k], d->geom_xpos[3 * g + k] - half);
      hi[k] = std::max(hi[k], d->geom_xpos[3 * g + k] + half);
    }
    any = true;
  }
  if (any) bounds_ = PlanarBounds{lo[0], hi[0], lo[1], hi[1]};
}

bool BasePlanner::blocked(const BasePose& pose, double padding) {
  PlanningScene::StateScope state_scope(scene_);
  auto focus = scene_.focus_robot();
  const double saved = scene_.set_padding(padding);
  scene_.set_base(pose);
  const bool hit = scene_.in_collision();
  scene_.set_padding(saved);
  return hit;
}

bool BasePlanner::path_free(const std::vector<BasePose>& path, double padding) {
  PlanningScene::StateScope state_scope(scene_);
  auto focus = scene_.focus_robot();
  const double saved = scene_.set_padding(padding);
  bool free = true;
  for (std::size_t i = 0; free && i < path.size(); ++i) {
    const BasePose& a = path[i];
    const BasePose& b = i + 1 < path.size() ? path[i + 1] : path[i];
    const double span =
        std::max(std::hypot(b.x - a.x, b.y - a.y) / 0.01, std::abs(b.yaw - a.yaw) / 0.01);
    const int steps = std::max(1, static_cast<int>(std::ceil(span)));
    for (int k = 0; free && k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      scene_.set_base(
          BasePose{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw + f * (b.yaw - a.yaw)});
      free = !scene_.in_collision();
    }
  }
  scene_.set_padding(saved);
  return free;
}

BasePlanResult BasePlanner::plan(const BasePose& start, const BasePose& goal,
                                 const BasePlannerOptions& options) {
  BasePlanResult padded = search(start, goal, options);
  if (padded.status == MotionStatus::kSuccess || padded.detail.rfind("no path", 0) != 0 ||
      options.relaxed_padding >= options.padding)
    return padded;
  // Campaign 22's episode 107: beside an open sink drawer, near the fridge, every drive found
  // no path with 3 cm of padding, and each found one with 1 cm; the robot was taken for boxed
  // in and gave its tasks up.
  BasePlannerOptions relaxed = options;
  relaxed.padding = std::max(0.0, options.relaxed_padding);
  BasePlanResult narrow = search(start, goal, relaxed);
  narrow.iterations += padded.iterations;
  narrow.checks += padded.checks;
  return narrow.status == MotionStatus::kSuccess ? narrow : padded;
}

BasePlanResult BasePlanner::search(const BasePose& start, const BasePose& goal,
                                   const BasePlannerOptions& options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  BasePlanResult result;
  PlanningScene::StateScope state_scope(scene_);
  auto focus = scene_.focus_robot();
  const std::size_t checks_before = scene_.check_count();
  const double saved_padding = scene_.set_padding(options.padding);
  auto done = [&](MotionStatus status, std::string detail) {
    result.status = status;
    result.detail = std::move(detail);
    result.checks = scene_.check_count() - checks_before;
    scene_.set_padding(saved_padding);
    scene_.set_base(start);
    return result;
  };
  auto describe = [&](const BasePose& pose) {
    scene_.set_base(pose);
    const auto hits = scene_.collisions();
    return hits.empty() ? std::string("blocked")
                        : fmt::format("{} touches {}", hits[0].body1, hits[0].body2);
  };

  if (goal.x < bounds_.x_min || goal.x > bounds_.x_max || goal.y < bounds_.y_min ||
      goal.y > bounds_.y_max) {
    result.goal_blocked = true;
    return done(MotionStatus::kPlanningFailed,
                fmt::format("goal ({:.2f}, {:.2f}) outside the map", goal.x, goal.y));
  }
  scene_.set_base(start);
  if (scene_.in_collision()) {
    // A start just inside the padding (parked close to a counter) is planned from with the
    // padding relaxed; a start that really collides is reported.
    scene_.set_padding(0.0);
    if (scene_.in_collision())
      return done(MotionStatus::kPlanningFailed, "start in collision: " + describe(start));
  }
  scene_.set_base(goal);
  if (scene_.in_collision()) {
    result.goal_blocked = true;
    return done(MotionStatus::kPlanningFailed, "goal blocked: " + describe(goal));
  }

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, std::min(bounds_.x_min, start.x));
  bounds.setHigh(0, std::max(bounds_.x_max, start.x));
  bounds.setLow(1, std::min(bounds_.y_min, start.y));
  bounds.setHigh(1, std::max(bounds_.y_max, start.y));
  space->setBounds(bounds);
  space->setStateSamplerAllocator(internal::seeded_sampler_allocator(options.seed));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* state) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    scene_.set_base(BasePose{s->getX(), s->getY(), s->getYaw()});
    return !scene_.in_collision();
  });
  si->setStateValidityCheckingResolution(options.resolution);
  si->setup();

  ob::ScopedState<ob::SE2StateSpace> s(space);
  ob::ScopedState<ob::SE2StateSpace> g(space);
  s->setXY(start.x, start.y);
  s->setYaw(wrap_angle(start.yaw));
  g->setXY(goal.x, goal.y);
  g->setYaw(wrap_angle(goal.yaw));
  space->enforceBounds(s.get());  // OMPL's SO(2) is [-pi, pi): yaw = pi becomes -pi
  space->enforceBounds(g.get());

  std::vector<const ob::State*> states;
  og::PathGeometric* path = nullptr;
  std::shared_ptr<ob::ProblemDefinition> pdef;
  if (options.try_straight_line && si->checkMotion(s.get(), g.get())) {
    result.straight_line = true;
    states = {s.get(), g.get()};
  } else {
    pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    auto rrt = std::make_shared<og::RRTConnect>(si);
    rrt->setProblemDefinition(pdef);
    rrt->setup();
    ob::IterationTerminationCondition iterations(options.max_iterations);
    const ob::PlannerStatus status = rrt->solve(iterations);
    result.iterations = iterations.getTimesCalled();
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
      return done(MotionStatus::kPlanningFailed,
                  fmt::format("no path within {} RRTConnect iterations", options.max_iterations));
    path = pdef->getSolutionPath()->as<og::PathGeometric>();
    Rng rng(stream_seed(options.seed, "shortcut"));
    internal::shortcut_path(si, *path, rng, options.shortcut_iterations);
    states.assign(path->getStates().begin(), path->getStates().end());
  }

  // Unwrap yaw along the path, starting from the stored (possibly multi-turn) start yaw.
  double yaw = start.yaw;
  double previous = wrap_angle(start.yaw);
  for (const ob::State* state : states) {
    const auto* p = state->as<ob::SE2StateSpace::StateType>();
    yaw += wrap_angle(p->getYaw() - previous);
    previous = p->getYaw();
    result.path.push_back(BasePose{p->getX(), p->getY(), yaw});
  }
  return done(MotionStatus::kSuccess, "");
}

}  // namespace autoexp::planner
