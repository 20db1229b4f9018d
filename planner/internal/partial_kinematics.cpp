// Subtree forward kinematics mirroring mj_kinematics for hinge/slide chains.
#include "planner/internal/partial_kinematics.h"

#include <fmt/format.h>

#include <stdexcept>

namespace autoexp::planner::internal {

std::vector<int> subtree_bodies(const mjModel* m, int root) {
  std::vector<int> out;
  for (int b = root; b < m->nbody; ++b) {
    bool inside = false;
    for (int p = b; p > 0; p = m->body_parentid[p])
      if (p == root) {
        inside = true;
        break;
      }
    if (!inside) continue;
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j)
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
        throw std::invalid_argument(
            fmt::format("subtree kinematics: body {} has a free or ball joint", b));
    out.push_back(b);
  }
  return out;
}

void subtree_kinematics(const mjModel* m, mjData* d, const std::vector<int>& bodies) {
  for (int b : bodies) {
    const int p = m->body_parentid[b];
    mjtNum xpos[3];
    mjtNum xquat[4];
    // Frame at qpos0: parent pose composed with the body's offset.
    mju_rotVecMat(xpos, m->body_pos + 3 * b, d->xmat + 9 * p);
    mju_addTo3(xpos, d->xpos + 3 * p);
    mju_mulQuat(xquat, d->xquat + 4 * p, m->body_quat + 4 * b);
    // Joints in order, as mj_kinematics applies them.
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const int qadr = m->jnt_qposadr[j];
      mju_rotVecQuat(d->xaxis + 3 * j, m->jnt_axis + 3 * j, xquat);
      mjtNum anchor[3];
      mju_rotVecQuat(anchor, m->jnt_pos + 3 * j, xquat);
      mju_addTo3(anchor, xpos);
      mju_copy3(d->xanchor + 3 * j, anchor);
      if (m->jnt_type[j] == mjJNT_SLIDE) {
        mju_addToScl3(xpos, d->xaxis + 3 * j, d->qpos[qadr] - m->qpos0[qadr]);
      } else {
        mjtNum qloc[4];
        mju_axisAngle2Quat(qloc, m->jnt_axis + 3 * j, d->qpos[qadr] - m->qpos0[qadr]);
        mju_mulQuat(xquat, xquat, qloc);
        mjtNum offset[3];
        mju_rotVecQuat(offset, m->jnt_pos + 3 * j, xquat);
        mju_sub3(xpos, anchor, offset);
      }
    }
    mju_normalize4(xquat);
    mju_copy3(d->xpos + 3 * b, xpos);
    mju_copy4(d->xquat + 4 * b, xquat);
    mju_quat2Mat(d->xmat + 9 * b, xquat);
    // Geoms of the body.
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      mju_rotVecMat(d->geom_xpos + 3 * g, m->geom_pos + 3 * g, d->xmat + 9 * b);
      mju_addTo3(d->geom_xpos + 3 * g, d->xpos + 3 * b);
      mjtNum quat[4];
      mju_mulQuat(quat, xquat, m->geom_quat + 4 * g);
      mju_quat2Mat(d->geom_xmat + 9 * g, quat);
    }
  }
}

}  // namespace autoexp::planner::internal
