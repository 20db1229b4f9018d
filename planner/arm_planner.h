// Arm motion planning (thesis 6.2.2, 6.3.2): a straight line in joint space first, then OMPL
// RRTConnect with the planning scene's MuJoCo collision check, bounded seeded shortcutting,
// and Cartesian straight-line motions (approach, lift, put down, retreat) by incremental IK.
// Deterministic: a query's seed fixes its samples and it ends on iteration counts only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/ik.h"
#include "planner/motion_status.h"
#include "planner/planning_scene.h"
#include "planner/pose.h"

namespace autoexp::planner {

/// Settings of arm planning queries.
struct ArmPlannerOptions {
  double resolution = 0.001;        ///< validity-check step, fraction of the joint-space extent
  unsigned max_iterations = 20000;  ///< RRTConnect iterations before planning-failed
  int shortcut_iterations = 40;     ///< random shortcut attempts on the found path
  bool try_straight_line = true;    ///< check the direct joint-space line before sampling
  double range = 0.0;               ///< RRTConnect step (rad); 0 = OMPL's default
  bool workspace_split = false;     ///< keep the arm on its own side of the base (thesis 6.2.2)
  double split_margin = 0.02;       ///< m an arm's links may cross the base's x-z plane
  std::uint64_t seed = 1;           ///< sampling and shortcut seed
  /// rad (m for slides) a start may lie beyond a joint limit (physics' soft limits let joints
  /// settle slightly outside); it is planned from the nearest point inside. Further out:
  /// planning-failed.
  double limit_tolerance = 0.05;
  /// A start that collides (an arm pressed against a door or a counter by physics) is left
  /// by a first step to a nearby collision-free state at most this far (rad, each joint),
  /// found among `start_escape_samples` seeded samples of growing radius (MoveIt's "fix
  /// start state" adapter does the same). 0 = a colliding start fails.
  double start_escape_radius = 0.1;
  int start_escape_samples = 200;
};

/// Settings of Cartesian straight-line motions.
struct LinearMotionOptions {
  double step = 0.005;           ///< m between IK waypoints
  double max_joint_jump = 0.15;  ///< rad between consecutive waypoints (no flips)
  bool check_collisions = true;  ///< check every waypoint in the scene
};

/// A joint-space path of one arm (rad), start first.
struct JointPath {
  int arm = -1;
  std::vector<Eigen::VectorXd> waypoints;
};

/// Outcome of a planning query.
struct ArmPlanResult {
  MotionStatus status = MotionStatus::kPlanningFailed;
  JointPath path;
  std::string detail;               ///< human-readable reason on failure
  bool start_in_collision = false;  ///< the start state collides (failed, or escaped from)
  bool goal_in_collision = false;   ///< failed because the goal state collides
  bool straight_line = false;
  unsigned iterations = 0;  ///< RRTConnect iterations used
  std::size_t checks = 0;   ///< validity checks spent
};

/// Plans arm motions in a planning scene (whose current state is the context: base pose,
/// torso, the other arm, attached objects). Not thread-safe; one planner per scene.
class ArmPlanner {
 public:
  explicit ArmPlanner(PlanningScene& scene) : scene_(scene), ik_(scene) {}

  /// Collision-free path from `start` to `goal` (both rad, size = arm joints).
  ArmPlanResult plan_to_joints(int arm, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                               const ArmPlannerOptions& options = {});
  /// IK for the TCP goal (world), then plan_to_joints; no-ik-solution when IK fails.
  ArmPlanResult plan_to_pose(int arm, const Eigen::VectorXd& start, const Pose& tcp_goal,
                             const ArmPlannerOptions& options = {},
                             const IkOptions& ik_options = {});
  /// TCP moves in a straight line (position and rotation interpolated) to `tcp_goal`.
  ArmPlanResult plan_linear(int arm, const Eigen::VectorXd& start, const Pose& tcp_goal,
                            const LinearMotionOptions& options = {},
                            const IkOptions& ik_options = {});

  /// Re-checks a path with the scene's collision check at `step` rad between samples (max
  /// joint change); returns the index of the first colliding segment or -1.
  int first_invalid_segment(const JointPath& path, double step);

  IkSolver& ik() { return ik_; }
  PlanningScene& scene() { return scene_; }

 private:
  bool valid_state(int arm, const Eigen::VectorXd& q, bool split, double margin);
  /// A collision-free state near `start` (see ArmPlannerOptions::start_escape_radius).
  std::optional<Eigen::VectorXd> escape_start(int arm, const Eigen::VectorXd& start,
                                              const ArmPlannerOptions& options);

  PlanningScene& scene_;
  IkSolver ik_;
};

}  // namespace autoexp::planner
