// StaticMap: ground-plane footprints of the static furniture and walls.
#include "scenario/plans/internal/static_map.h"

#include <algorithm>
#include <cmath>

namespace autoexp::scenario::plans::internal {

StaticMap::StaticMap(const mjModel* m, const mjData* d) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    // Furniture and walls (bit 1, welded to the world), and the closed drawers and doors (bit
    // 32) in front of it; not the robot or the objects.
    const bool furniture = m->body_weldid[body] == 0 && (m->geom_contype[g] & 1) != 0;
    const bool container = (m->geom_contype[g] & 32) != 0;
    if (!furniture && !container) continue;
    const mjtNum* pos = d->geom_xpos + 3 * g;
    const mjtNum* mat = d->geom_xmat + 9 * g;
    if (m->geom_type[g] == mjGEOM_PLANE) {
      // walls: planes with a horizontal normal (the floor is skipped)
      if (std::abs(mat[8]) > 0.5) continue;
      const double n = std::hypot(mat[2], mat[5]);
      walls_.push_back({pos[0], pos[1], mat[2] / n, mat[5] / n});
      continue;
    }
    const mjtNum* size = m->geom_size + 3 * g;
    if (pos[2] - (m->geom_type[g] == mjGEOM_BOX ? size[2] : m->geom_rbound[g]) > 0.5) {
      continue;  // high up (wall cabinets) does not block the base
    }
    Box b;
    b.cx = pos[0];
    b.cy = pos[1];
    if (m->geom_type[g] == mjGEOM_BOX) {
      // the box's ground-plane extent: project its three axes onto the plane
      const double ax = std::hypot(mat[0], mat[3]);
      b.ux = ax > 1e-6 ? mat[0] / ax : 1.0;
      b.uy = ax > 1e-6 ? mat[3] / ax : 0.0;
      double hx = 0, hy = 0;
      for (int k = 0; k < 3; ++k) {
        const double vx = mat[k] * size[k], vy = mat[3 + k] * size[k];
        hx += std::abs(vx * b.ux + vy * b.uy);
        hy += std::abs(-vx * b.uy + vy * b.ux);
      }
      b.hx = hx;
      b.hy = hy;
    } else {
      b.ux = 1;
      b.uy = 0;
      b.hx = b.hy = m->geom_rbound[g];
    }
    boxes_.push_back(b);
  }
}

bool StaticMap::free(double x, double y, double radius) const {
  for (const auto& w : walls_) {
    if ((x - w.px) * w.nx + (y - w.py) * w.ny < radius) return false;
  }
  for (const auto& b : boxes_) {
    const double dx = x - b.cx, dy = y - b.cy;
    const double lx = std::abs(dx * b.ux + dy * b.uy), ly = std::abs(-dx * b.uy + dy * b.ux);
    const double ex = std::max(0.0, lx - b.hx), ey = std::max(0.0, ly - b.hy);
    if (std::hypot(ex, ey) < radius) return false;
  }
  return true;
}

}  // namespace autoexp::scenario::plans::internal
