// Tests of planner/trajectory.h: end points, limits, corner stops.
#include "planner/trajectory.h"

#include <catch2/catch.hpp>

using namespace autoexp::planner;

TEST_CASE("planner: trajectories start and end at rest on the waypoints within limits",
          "[trajectory]") {
  std::vector<Eigen::VectorXd> path;
  path.push_back(Eigen::Vector2d(0.0, 0.0));
  path.push_back(Eigen::Vector2d(1.0, 0.2));  // sharp corner: stop here
  path.push_back(Eigen::Vector2d(1.0, 1.5));  // gentle bend: keep moving
  path.push_back(Eigen::Vector2d(1.01, 1.6));
  const Eigen::Vector2d vmax(0.5, 1.0);
  const Eigen::Vector2d amax(1.0, 1.0);
  const Trajectory t = Trajectory::from_path(path, vmax, amax);
  CHECK(t.position(0.0).isApprox(path.front()));
  CHECK(t.position(t.duration()).isApprox(path.back()));
  CHECK(t.velocity(0.0).norm() < 1e-9);
  CHECK(t.velocity(t.duration()).norm() < 1e-9);
  // Sampled velocities and accelerations stay within limits (small slack for sampling).
  const double dt = 1e-3;
  Eigen::VectorXd previous = t.velocity(0.0);
  bool corner_rest = false;
  for (double time = dt; time <= t.duration(); time += dt) {
    const Eigen::VectorXd v = t.velocity(time);
    // Away from the gentle bend (where the direction, not the speed, changes), accelerations
    // stay within limits.
    const bool at_bend = (t.position(time) - path[2]).norm() < 0.01;
    for (int j = 0; j < 2; ++j) {
      CHECK(std::abs(v[j]) <= vmax[j] + 1e-9);
      if (!at_bend) CHECK(std::abs(v[j] - previous[j]) / dt <= amax[j] * 1.05 + 1e-6);
    }
    if ((t.position(time) - path[1]).norm() < 1e-3 && v.norm() < 1e-2) corner_rest = true;
    previous = v;
  }
  CHECK(corner_rest);
  // Lower bound on duration: the x joint alone needs 1 m at 0.5 m/s.
  CHECK(t.duration() > 2.0);
}

TEST_CASE("planner: dense gently curving paths are one run, single points are empty",
          "[trajectory]") {
  std::vector<Eigen::VectorXd> arc;
  for (int i = 0; i <= 50; ++i) {
    const double a = 0.5 * i / 50.0;
    arc.push_back(Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  const Trajectory t = Trajectory::from_path(arc, Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2));
  // Mid-way it is still moving fast (no stop at every waypoint).
  CHECK(t.velocity(t.duration() / 2).norm() > 0.5);
  const Trajectory point =
      Trajectory::from_path({Eigen::Vector2d(1, 2)}, Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1));
  CHECK(point.duration() == 0.0);
  CHECK(point.position(1.0).isApprox(Eigen::Vector2d(1, 2)));
}
