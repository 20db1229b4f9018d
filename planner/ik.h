// Inverse kinematics of one arm's tool centre point (6-D pose) by damped least squares on
// joint-axis Jacobians of the planning scene's model: joint limits respected, several seeds
// (the caller's, the park pose, then seeded random restarts), and an honest "unreachable"
// (or "in collision") instead of a bad pose.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/arm_chain.h"
#include "planner/planning_scene.h"
#include "planner/pose.h"

namespace autoexp::planner {

/// Settings of one IK query.
struct IkOptions {
  double position_tolerance = 0.001;    ///< m
  double orientation_tolerance = 0.01;  ///< rad
  int max_iterations = 150;             ///< per seed
  int random_restarts = 30;             ///< after the caller's seed and the park pose
  double damping = 0.03;                ///< DLS damping λ
  double orientation_weight = 0.3;      ///< m of position error worth one rad of rotation
  double max_step = 0.25;               ///< largest joint change per iteration, rad
  bool check_collisions = true;         ///< reject solutions that collide in the scene
  std::uint64_t seed = 1;               ///< random restarts are drawn from this seed
  /// Extra acceptance test of a converged, collision-free solution (e.g. work-space side).
  std::function<bool(const Eigen::VectorXd&)> accept;
};

/// Outcome of an IK query.
struct IkResult {
  bool success = false;
  Eigen::VectorXd q;               ///< joint values (valid only if success)
  double position_error = 0.0;     ///< m, of the best attempt
  double orientation_error = 0.0;  ///< rad, of the best attempt
  int attempts = 0;                ///< seeds tried
  std::string detail;              ///< why it failed ("unreachable: ...", "in collision: ...")
};

/// IK on a planning scene. The scene's current state (base, torso, other arm, attached
/// objects) is the context; the arm's joint values in the scene are restored afterwards.
class IkSolver {
 public:
  explicit IkSolver(PlanningScene& scene) : scene_(scene) {}

  /// Joint values that put arm `arm`'s TCP at `tcp_target` (world), starting from `seed_q`
  /// (empty: the arm's current values in the scene).
  IkResult solve(int arm, const Pose& tcp_target, const Eigen::VectorXd& seed_q = {},
                 const IkOptions& options = {});

  /// Converges from one start only (no restarts, no collision check): for continuous
  /// Cartesian paths where the solution must stay near the previous waypoint.
  IkResult solve_local(int arm, const Pose& tcp_target, const Eigen::VectorXd& start,
                       const IkOptions& options = {});

  /// TCP pose of arm `arm` for joint values q in the scene's current context.
  Pose forward(int arm, const Eigen::VectorXd& q);

 private:
  bool descend(int arm, const Pose& target, Eigen::VectorXd& q, const IkOptions& options,
               double& position_error, double& orientation_error);
  ArmChain& chain_of(int arm);

  PlanningScene& scene_;
  std::vector<std::unique_ptr<ArmChain>> chains_;  ///< per arm, made on first use
};

}  // namespace autoexp::planner
