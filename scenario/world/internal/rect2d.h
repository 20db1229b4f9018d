// Oriented rectangles in the floor plane and their overlap test (separating axes), for placing
// objects, obstacles and chairs without interpenetration.
#pragma once

#include <array>
#include <cmath>

namespace autoexp::scenario::internal {

/// A rectangle: centre, yaw of its x axis (rad), half extents (m).
struct Rect {
  double x = 0, y = 0, yaw = 0, hx = 0, hy = 0;
};

/// True when the rectangles overlap or come closer than `margin` (m).
inline bool overlap(const Rect& a, const Rect& b, double margin) {
  const double axes[4][2] = {{std::cos(a.yaw), std::sin(a.yaw)},
                             {-std::sin(a.yaw), std::cos(a.yaw)},
                             {std::cos(b.yaw), std::sin(b.yaw)},
                             {-std::sin(b.yaw), std::cos(b.yaw)}};
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (const auto& n : axes) {
    auto radius = [&](const Rect& r) {
      const double ux = std::cos(r.yaw), uy = std::sin(r.yaw);
      return r.hx * std::abs(ux * n[0] + uy * n[1]) + r.hy * std::abs(-uy * n[0] + ux * n[1]);
    };
    if (std::abs(dx * n[0] + dy * n[1]) > radius(a) + radius(b) + margin) return false;
  }
  return true;
}

/// Half extents of `r`'s bounding box in a frame turned by `yaw` (rad).
inline std::array<double, 2> extents_in(const Rect& r, double yaw) {
  const double c = std::abs(std::cos(r.yaw - yaw)), s = std::abs(std::sin(r.yaw - yaw));
  return {c * r.hx + s * r.hy, s * r.hx + c * r.hy};
}

}  // namespace autoexp::scenario::internal
