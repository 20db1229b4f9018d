// The kitchen's static occupancy (the semantic map's furniture and walls as the robot knows
// them before an episode): ground-plane boxes of every static collision geom of the model and
// of the drawers and doors at their pose when the map is made (closed),
// used to reject base poses inside furniture when sampling location costmaps. Movable things
// (chairs, floor obstacles, objects, the swept area of opening doors) are not in it:
// navigation finds them. Metres, world frame.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace autoexp::scenario::plans::internal {

/// Static ground-plane occupancy.
class StaticMap {
 public:
  /// Collects the static geoms of `m` (bodies welded to the world, collision bit 1, no
  /// planes) and the drawer/door geoms (bit 32) at the poses of `d`.
  StaticMap(const mjModel* m, const mjData* d);
  /// True when a disc of `radius` around (x, y) touches no static box.
  bool free(double x, double y, double radius) const;
  std::size_t size() const { return boxes_.size() + walls_.size(); }

 private:
  struct Box {
    double cx, cy;  // centre
    double ux, uy;  // unit x axis in the plane
    double hx, hy;  // half extents along the box axes
  };
  struct Wall {
    double px, py;  // a point on the wall
    double nx, ny;  // unit normal towards the room
  };
  std::vector<Box> boxes_;
  std::vector<Wall> walls_;
};

}  // namespace autoexp::scenario::plans::internal
