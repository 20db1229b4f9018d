// Footprints of objects on a surface (their bounding boxes seen from above), for telling
// whether a placement spot is free. A knife beside a plate needs its own long, thin box: the
// circles around both that the plans used before never fit a knife in its seat region.
#pragma once

#include <string>

#include "scenario/knowledge/knowledge.h"
#include "scenario/world/internal/rect2d.h"

namespace autoexp::scenario::plans {

/// An object's ground-plane box. `round` objects (a square bounding box: plate, bowl, glass)
/// occupy only their inscribed disc, whatever their yaw.
struct Footprint {
  scenario::internal::Rect box;
  bool round = false;
};

/// The footprint of an object of `type` centred at (x, y) with yaw `yaw` (rad).
Footprint footprint_of(const KnowledgeBase& kb, const std::string& type, double x, double y,
                       double yaw);

/// True when the footprints overlap or come closer than `margin` (m).
bool too_close(Footprint a, Footprint b, double margin);

/// True when `object` put down on `support` stands wholly on it (its footprint inside the
/// support's). Hanging over an edge, it tilts a little and creeps off under MuJoCo's soft
/// contacts (a plate on a newspaper slid 12 cm in 1000 s).
bool stands_on(const Footprint& object, const Footprint& support);

}  // namespace autoexp::scenario::plans
