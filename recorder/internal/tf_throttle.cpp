// TfThrottle: distance and rotation-angle thresholds plus a keep-alive period.
#include "recorder/internal/tf_throttle.h"

#include <algorithm>
#include <cmath>

namespace autoexp::recorder::internal {

double rotation_angle(const Pose& a, const Pose& b) {
  const double dot = a.qx * b.qx + a.qy * b.qy + a.qz * b.qz + a.qw * b.qw;
  const double na = std::sqrt(a.qx * a.qx + a.qy * a.qy + a.qz * a.qz + a.qw * a.qw);
  const double nb = std::sqrt(b.qx * b.qx + b.qy * b.qy + b.qz * b.qz + b.qw * b.qw);
  if (na == 0 || nb == 0) return 0;
  const double c = std::clamp(std::abs(dot) / (na * nb), 0.0, 1.0);
  return 2.0 * std::acos(c);
}

bool TfThrottle::keep(const std::string& child_frame, const Pose& pose, double t) {
  auto it = last_.find(child_frame);
  if (it == last_.end()) {
    last_.emplace(child_frame, Sample{pose, t});
    return true;
  }
  Sample& last = it->second;
  const double dx = pose.x - last.pose.x, dy = pose.y - last.pose.y, dz = pose.z - last.pose.z;
  const bool moved = std::sqrt(dx * dx + dy * dy + dz * dz) > settings_.translation_m ||
                     rotation_angle(pose, last.pose) > settings_.rotation_rad;
  const bool keep_alive = t - last.time >= settings_.keepalive_s;
  if (!moved && !keep_alive && pose.frame == last.pose.frame) return false;
  last = Sample{pose, t};
  return true;
}

}  // namespace autoexp::recorder::internal
