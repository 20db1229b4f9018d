// Forward kinematics of one arm's chain (see arm_chain.h).
#include "planner/arm_chain.h"

#include <algorithm>
#include <stdexcept>

namespace autoexp::planner {

ArmChain::ArmChain(const mjModel* m, const ArmModel& arm) : m_(m), site_(arm.tcp_site) {
  if (arm.joints.empty() || site_ < 0)
    throw std::invalid_argument("ArmChain: the arm has no joints or no TCP site");
  const int first = m->jnt_bodyid[arm.joints.front().joint];
  root_ = m->body_parentid[first];
  // Bodies from the site's body up to (not including) the root.
  for (int b = m->site_bodyid[site_]; b != root_; b = m->body_parentid[b]) {
    if (b <= 0) throw std::invalid_argument("ArmChain: the TCP site is not below the arm");
    Body body;
    body.id = b;
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
        throw std::invalid_argument("ArmChain: only hinge and slide joints are supported");
      Joint joint;
      joint.id = j;
      for (std::size_t k = 0; k < arm.joints.size(); ++k)
        if (arm.joints[k].joint == j) joint.arm_index = static_cast<int>(k);
      body.joints.push_back(joint);
    }
    bodies_.push_back(std::move(body));
  }
  std::reverse(bodies_.begin(), bodies_.end());
  axes_.assign(arm.joints.size(), Eigen::Vector3d::Zero());
  anchors_.assign(arm.joints.size(), Eigen::Vector3d::Zero());
}

void ArmChain::set_root(const mjData* d) {
  std::copy(d->xpos + 3 * root_, d->xpos + 3 * root_ + 3, root_pos_.begin());
  std::copy(d->xquat + 4 * root_, d->xquat + 4 * root_ + 4, root_quat_.begin());
  std::copy(d->xmat + 9 * root_, d->xmat + 9 * root_ + 9, root_mat_.begin());
  for (Body& body : bodies_)
    for (Joint& joint : body.joints)
      if (joint.arm_index < 0) joint.fixed_value = d->qpos[m_->jnt_qposadr[joint.id]];
}

Pose ArmChain::forward(const Eigen::VectorXd& q) {
  mjtNum parent_pos[3] = {root_pos_[0], root_pos_[1], root_pos_[2]};
  mjtNum parent_quat[4] = {root_quat_[0], root_quat_[1], root_quat_[2], root_quat_[3]};
  mjtNum parent_mat[9];
  std::copy(root_mat_.begin(), root_mat_.end(), parent_mat);
  for (const Body& body : bodies_) {
    const int b = body.id;
    mjtNum pos[3];
    mjtNum quat[4];
    // The body's frame in its parent's, then its joints in order (as mj_kinematics).
    mju_rotVecMat(pos, m_->body_pos + 3 * b, parent_mat);
    mju_addTo3(pos, parent_pos);
    mju_mulQuat(quat, parent_quat, m_->body_quat + 4 * b);
    for (const Joint& joint : body.joints) {
      const int j = joint.id;
      const int adr = m_->jnt_qposadr[j];
      const mjtNum value = joint.arm_index >= 0 ? q[joint.arm_index] : joint.fixed_value;
      mjtNum axis[3];
      mjtNum anchor[3];
      mju_rotVecQuat(axis, m_->jnt_axis + 3 * j, quat);
      mju_rotVecQuat(anchor, m_->jnt_pos + 3 * j, quat);
      mju_addTo3(anchor, pos);
      if (joint.arm_index >= 0) {
        const auto k = static_cast<std::size_t>(joint.arm_index);
        axes_[k] = Eigen::Vector3d(axis[0], axis[1], axis[2]);
        anchors_[k] = Eigen::Vector3d(anchor[0], anchor[1], anchor[2]);
      }
      if (m_->jnt_type[j] == mjJNT_SLIDE) {
        mju_addToScl3(pos, axis, value - m_->qpos0[adr]);
      } else {
        mjtNum local[4];
        mju_axisAngle2Quat(local, m_->jnt_axis + 3 * j, value - m_->qpos0[adr]);
        mju_mulQuat(quat, quat, local);
        // rotation about the anchor, not the body origin
        mjtNum offset[3];
        mju_rotVecQuat(offset, m_->jnt_pos + 3 * j, quat);
        mju_sub3(pos, anchor, offset);
      }
    }
    mju_normalize4(quat);
    mju_copy3(parent_pos, pos);
    mju_copy4(parent_quat, quat);
    mju_quat2Mat(parent_mat, quat);
  }
  // The site on the last body.
  mjtNum site_pos[3];
  mjtNum site_quat[4];
  mjtNum site_mat[9];
  mju_rotVecMat(site_pos, m_->site_pos + 3 * site_, parent_mat);
  mju_addTo3(site_pos, parent_pos);
  mju_mulQuat(site_quat, parent_quat, m_->site_quat + 4 * site_);
  mju_quat2Mat(site_mat, site_quat);
  Pose pose = Pose::Identity();
  pose.linear() << site_mat[0], site_mat[1], site_mat[2], site_mat[3], site_mat[4], site_mat[5],
      site_mat[6], site_mat[7], site_mat[8];
  pose.translation() = Eigen::Vector3d(site_pos[0], site_pos[1], site_pos[2]);
  return pose;
}

}  // namespace autoexp::planner
