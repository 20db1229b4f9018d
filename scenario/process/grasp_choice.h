// Grasps from the knowledge base (objects.yaml `grasps`: TCP position, approach = TCP x,
// closing = TCP y, symmetry about the object's z axis) as the object→grasp frames (T_O^H,
// thesis 6.3.2) the pick primitives take, and the choice among symmetric variants.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "planner/pose.h"
#include "scenario/knowledge/knowledge.h"

namespace autoexp::scenario {

/// T_O^H of a grasp and of each of its symmetric variants (rotations about the object's z by
/// 360°/symmetry; symmetry 0 = any rotation, sampled every 45°).
std::vector<planner::Pose> grasp_frames(const Grasp& grasp);

/// The variant whose approach, seen in the world for an object at `object`, points most
/// directly away from `from` (e.g. the robot's base), optionally tipped down by `tilt` rad
/// about the closing axis (side grasps from above a counter edge).
planner::Pose choose_grasp_frame(const Grasp& grasp, const planner::Pose& object,
                                 const Eigen::Vector3d& from, double tilt = 0.0);

}  // namespace autoexp::scenario
