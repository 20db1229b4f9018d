// Forward kinematics of one subtree of a MuJoCo model (hinge and slide joints only), the same
// computation as mj_kinematics for those bodies and their geoms: arm planning moves one arm,
// so the rest of the kitchen need not be recomputed for every validity check.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace autoexp::planner::internal {

/// Bodies of the subtree rooted at `root` in tree (id) order; throws std::invalid_argument if
/// one of them has a joint other than hinge or slide.
std::vector<int> subtree_bodies(const mjModel* m, int root);

/// Recomputes xpos/xquat/xmat, joint anchors/axes and geom poses of `bodies` (tree order; their
/// parents' poses must be current) from d->qpos.
void subtree_kinematics(const mjModel* m, mjData* d, const std::vector<int>& bodies);

}  // namespace autoexp::planner::internal
