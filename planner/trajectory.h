// Time parametrisation of piecewise-linear paths in any joint space (arm joints, or base x,
// y, yaw): the path is split at sharp corners into runs, and each run is traversed with a
// trapezoidal speed profile that respects per-coordinate velocity and acceleration limits,
// starting and ending at rest. Times are seconds of simulated time.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace autoexp::planner {

/// A timed path: position(t) and velocity(t) for t in [0, duration()].
class Trajectory {
 public:
  /// Builds a trajectory through `waypoints` (each of the same size as the limits).
  /// `corner_angle` (rad): runs are split where the direction turns by more than this.
  static Trajectory from_path(const std::vector<Eigen::VectorXd>& waypoints,
                              const Eigen::VectorXd& max_velocity,
                              const Eigen::VectorXd& max_acceleration, double corner_angle = 0.3);

  double duration() const { return runs_.empty() ? 0.0 : runs_.back().t0 + runs_.back().duration; }
  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }
  /// Final position (the last waypoint).
  const Eigen::VectorXd& end() const { return waypoints_.back(); }

 private:
  struct Run {
    std::size_t first = 0;  ///< index of its first waypoint
    std::size_t last = 0;   ///< index of its last waypoint
    std::vector<double> s;  ///< cumulative normalised length at each waypoint (s)
    double t0 = 0.0;        ///< start time
    double duration = 0.0;
    double peak = 1.0;          ///< peak normalised speed
    double acceleration = 1.0;  ///< normalised acceleration
    double accel_time = 0.0;
  };
  // Normalised arc length s(t) and its rate inside a run.
  static void profile(const Run& run, double t, double& s, double& rate);
  void locate(double t, const Run*& run, double& s, double& rate) const;

  std::vector<Eigen::VectorXd> waypoints_;
  Eigen::VectorXd max_velocity_;
  std::vector<Run> runs_;
};

}  // namespace autoexp::planner
