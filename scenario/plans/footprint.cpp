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

}  // namespace autoexp::scenario::plans
