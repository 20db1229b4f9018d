// Trapezoidal time parametrisation of piecewise-linear paths.
#include "planner/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoexp::planner {

Trajectory Trajectory::from_path(const std::vector<Eigen::VectorXd>& waypoints,
                                 const Eigen::VectorXd& max_velocity,
                                 const Eigen::VectorXd& max_acceleration, double corner_angle) {
  if (waypoints.empty()) throw std::logic_error("Trajectory::from_path: no waypoints");
  Trajectory traj;
  traj.max_velocity_ = max_velocity;
  // Drop repeated waypoints so that every segment has a direction.
  traj.waypoints_.push_back(waypoints.front());
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    if ((waypoints[i] - traj.waypoints_.back()).cwiseAbs().maxCoeff() > 1e-9)
      traj.waypoints_.push_back(waypoints[i]);
  const auto& w = traj.waypoints_;
  if (w.size() == 1) {
    Run run;
    run.s = {0.0};
    traj.runs_.push_back(run);
    return traj;
  }
  // Normalised coordinates: time at full speed, so |dq_j/ds| <= vmax_j along every segment
  // (infinity norm); the run's acceleration bound is the tightest joint's amax/vmax.
  const Eigen::VectorXd inv_v = max_velocity.cwiseInverse();
  double norm_acc = std::numeric_limits<double>::max();
  for (Eigen::Index j = 0; j < max_velocity.size(); ++j)
    norm_acc = std::min(norm_acc, max_acceleration[j] / max_velocity[j]);
  auto seg_length = [&](std::size_t i) {
    return (w[i + 1] - w[i]).cwiseProduct(inv_v).cwiseAbs().maxCoeff();
  };
  auto direction = [&](std::size_t i) {
    return Eigen::VectorXd((w[i + 1] - w[i]).cwiseProduct(inv_v).normalized());
  };
  std::size_t first = 0;
  double t0 = 0.0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const bool last_segment = i + 2 == w.size();
    bool split = last_segment;
    if (!last_segment) {
      const double c = std::clamp(direction(i).dot(direction(i + 1)), -1.0, 1.0);
      split = std::acos(c) > corner_angle;
    }
    if (!split) continue;
    Run run;
    run.first = first;
    run.last = i + 1;
    run.s.push_back(0.0);
    for (std::size_t k = first; k <= i; ++k) run.s.push_back(run.s.back() + seg_length(k));
    const double length = run.s.back();
    run.acceleration = norm_acc;
    if (length >= 1.0 / norm_acc) {  // trapezoid: reach full speed
      run.peak = 1.0;
      run.accel_time = 1.0 / norm_acc;
      run.duration = 2.0 * run.accel_time + (length - 1.0 / norm_acc);
    } else {  // triangle
      run.peak = std::sqrt(length * norm_acc);
      run.accel_time = run.peak / norm_acc;
      run.duration = 2.0 * run.accel_time;
    }
    run.t0 = t0;
    t0 += run.duration;
    traj.runs_.push_back(std::move(run));
    first = i + 1;
  }
  return traj;
}

void Trajectory::profile(const Run& run, double t, double& s, double& rate) {
  const double length = run.s.back();
  const double a = run.acceleration;
  t = std::clamp(t, 0.0, run.duration);
  if (t < run.accel_time) {
    s = 0.5 * a * t * t;
    rate = a * t;
  } else if (t > run.duration - run.accel_time) {
    const double r = run.duration - t;
    s = length - 0.5 * a * r * r;
    rate = a * r;
  } else {
    s = 0.5 * a * run.accel_time * run.accel_time + run.peak * (t - run.accel_time);
    rate = run.peak;
  }
}

void Trajectory::locate(double t, const Run*& run, double& s, double& rate) const {
  run = &runs_.back();
  for (const Run& r : runs_)
    if (t < r.t0 + r.duration) {
      run = &r;
      break;
    }
  profile(*run, t - run->t0, s, rate);
}

Eigen::VectorXd Trajectory::position(double t) const {
  const Run* run = nullptr;
  double s = 0.0;
  double rate = 0.0;
  locate(t, run, s, rate);
  if (run->s.size() == 1) return waypoints_[run->first];
  for (std::size_t k = 0; k + 1 < run->s.size(); ++k) {
    if (s <= run->s[k + 1] || k + 2 == run->s.size()) {
      const double span = run->s[k + 1] - run->s[k];
      const double f = span > 0.0 ? std::clamp((s - run->s[k]) / span, 0.0, 1.0) : 1.0;
      const auto& a = waypoints_[run->first + k];
      const auto& b = waypoints_[run->first + k + 1];
      return a + (b - a) * f;
    }
  }
  return waypoints_[run->last];
}

Eigen::VectorXd Trajectory::velocity(double t) const {
  const Run* run = nullptr;
  double s = 0.0;
  double rate = 0.0;
  locate(t, run, s, rate);
  if (run->s.size() == 1) return Eigen::VectorXd::Zero(waypoints_.front().size());
  for (std::size_t k = 0; k + 1 < run->s.size(); ++k) {
    if (s <= run->s[k + 1] || k + 2 == run->s.size()) {
      const double span = run->s[k + 1] - run->s[k];
      const auto& a = waypoints_[run->first + k];
      const auto& b = waypoints_[run->first + k + 1];
      return span > 0.0 ? Eigen::VectorXd((b - a) * (rate / span))
                        : Eigen::VectorXd::Zero(a.size());
    }
  }
  return Eigen::VectorXd::Zero(waypoints_.front().size());
}

}  // namespace autoexp::planner
