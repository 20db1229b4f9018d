// Base navigation planning (thesis 6.5): SE(2) paths for the whole robot in its current arm
// configuration (arms tucked or carrying) through the planning scene, by a straight line or
// OMPL RRTConnect with seeded sampling, iteration-bounded search and bounded shortcutting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/motion_status.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"

namespace autoexp::planner {

/// Axis-aligned region the base centre may visit (m).
struct PlanarBounds {
  double x_min = -5.0;
  double x_max = 5.0;
  double y_min = -5.0;
  double y_max = 5.0;
};

/// Settings of base planning queries.
struct BasePlannerOptions {
  double resolution = 0.002;        ///< validity-check step, fraction of the SE(2) extent
  unsigned max_iterations = 20000;  ///< RRTConnect iterations before planning-failed
  int shortcut_iterations = 60;     ///< random shortcut attempts
  bool try_straight_line = true;
  double padding = 0.03;  ///< m kept between the robot and the environment
  /// When the search finds no path with `padding`, it searches once more keeping only this
  /// much (m): the way between an open drawer and the fridge may be narrower than the padding
  /// allows. Not below 0; at or above `padding`: no second search.
  double relaxed_padding = 0.01;
  std::uint64_t seed = 1;
};

/// Outcome of a base planning query; the path's yaw values are continuous (unwrapped from
/// the start's stored yaw) so that a controller can follow them directly.
struct BasePlanResult {
  MotionStatus status = MotionStatus::kPlanningFailed;
  std::vector<BasePose> path;
  std::string detail;
  bool straight_line = false;
  bool goal_blocked = false;  ///< the goal pose itself collides
  unsigned iterations = 0;
  std::size_t checks = 0;
};

/// Plans base motions in a planning scene (its current arm and torso state is kept).
class BasePlanner {
 public:
  /// `bounds` default to the extent of the static environment (walls, furniture).
  explicit BasePlanner(PlanningScene& scene);
  BasePlanner(PlanningScene& scene, PlanarBounds bounds) : scene_(scene), bounds_(bounds) {}

  /// A collision-free path from `start` to `goal`: a straight line if free, else RRTConnect
  /// with the padding, else RRTConnect with the relaxed padding (options.relaxed_padding).
  BasePlanResult plan(const BasePose& start, const BasePose& goal,
                      const BasePlannerOptions& options = {});

  /// True if the robot collides at `pose` (with `padding`).
  bool blocked(const BasePose& pose, double padding);
  /// True if the robot touches nothing (with `padding`) anywhere along `path`, checked at
  /// 1 cm / 0.01 rad steps between its vertices.
  bool path_free(const std::vector<BasePose>& path, double padding);

  const PlanarBounds& bounds() const { return bounds_; }

 private:
  BasePlanResult search(const BasePose& start, const BasePose& goal,
                        const BasePlannerOptions& options);

  PlanningScene& scene_;
  PlanarBounds bounds_;
};

}  // namespace autoexp::planner
