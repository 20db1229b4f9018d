#include "scenario/plans/footprint.h"

#include <cmath>

namespace autoexp::scenario::plans {

Footprint footprint_of(const KnowledgeBase& kb, const std::string& type, double x, double y,
                       double yaw) {
  const auto& d = kb.object_type(type).dimensions;
  Footprint f;
  f.box = {x, y, yaw, 0.5 * d[0], 0.5 * d[1]};
  f.round = std::abs(d[0] - d[1]) < 1e-9;
  return f;
}

bool too_close(Footprint a, Footprint b, double margin) {
  if (a.round && b.round) {
    return std::hypot(a.box.x - b.box.x, a.box.y - b.box.y) < a.box.hx + b.box.hx + margin;
  }
  // A disc lies inside its bounding square at every yaw: turned to the other box's yaw, the
  // square is the tightest box test.
  if (a.round) a.box.yaw = b.box.yaw;
  if (b.round) b.box.yaw = a.box.yaw;
  return scenario::internal::overlap(a.box, b.box, margin);
}

bool stands_on(const Footprint& object, const Footprint& support) {
  const double c = std::cos(support.box.yaw), s = std::sin(support.box.yaw);
  // A point of the object in the support's frame lies within the support's box.
  auto inside = [&](double x, double y, double inset) {
    const double dx = x - support.box.x, dy = y - support.box.y;
    return std::abs(c * dx + s * dy) <= support.box.hx - inset &&
           std::abs(-s * dx + c * dy) <= support.box.hy - inset;
  };
  const scenario::internal::Rect& b = object.box;
  if (object.round) return inside(b.x, b.y, b.hx);  // the disc, whatever its yaw
  const double oc = std::cos(b.yaw), os = std::sin(b.yaw);
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const double lx = sx * b.hx, ly = sy * b.hy;
      if (!inside(b.x + oc * lx - os * ly, b.y + os * lx + oc * ly, 0.0)) return false;
    }
  }
  return true;
}

}  // namespace autoexp::scenario::plans
