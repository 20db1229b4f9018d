// autoexp::planner — IK, OMPL arm motion planning, base navigation and the A* planner for
// generalized actions (DESIGN.md). This header names the module; its parts have their own.
#pragma once

namespace autoexp::planner {

/// Version of the OMPL library planner/ was built against, e.g. "1.5.2".
const char* ompl_version();

}  // namespace autoexp::planner
