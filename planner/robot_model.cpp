// Resolution of robot names into MuJoCo ids, and state accessors.
#include "planner/robot_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "planner/mujoco_ptr.h"

namespace autoexp::planner {
namespace {

// True when `body` is `ancestor` or lies below it in the kinematic tree.
bool in_subtree(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return ancestor == 0;
}

}  // namespace

JointRef RobotModel::resolve_joint(const mjModel* m, const std::string& joint,
                                   const std::string& actuator, const std::string& field) const {
  JointRef ref;
  ref.joint = require_id(m, mjOBJ_JOINT, joint, field);
  const int type = m->jnt_type[ref.joint];
  if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
    throw std::invalid_argument(
        fmt::format("{}: joint '{}' must be a hinge or slide joint", field, joint));
  ref.qpos = m->jnt_qposadr[ref.joint];
  ref.dof = m->jnt_dofadr[ref.joint];
  ref.limited = m->jnt_limited[ref.joint] != 0;
  if (ref.limited) {
    ref.lower = m->jnt_range[2 * ref.joint];
    ref.upper = m->jnt_range[2 * ref.joint + 1];
  } else {
    ref.lower = type == mjJNT_HINGE ? -2.0 * M_PI : -1e3;
    ref.upper = type == mjJNT_HINGE ? 2.0 * M_PI : 1e3;
  }
  if (!actuator.empty()) {
    ref.actuator = require_id(m, mjOBJ_ACTUATOR, actuator, field);
    if (m->actuator_trnid[2 * ref.actuator] != ref.joint)
      throw std::invalid_argument(
          fmt::format("{}: actuator '{}' does not drive joint '{}'", field, actuator, joint));
  }
  return ref;
}

RobotModel::RobotModel(const mjModel* m, RobotConfig config) : config_(std::move(config)) {
  root_body_ = require_id(m, mjOBJ_BODY, config_.root_body, "robot.root_body");
  robot_body_.assign(static_cast<std::size_t>(m->nbody), 0);
  for (int b = 0; b < m->nbody; ++b) robot_body_[b] = in_subtree(m, b, root_body_) ? 1 : 0;

  const BaseConfig& base = config_.base;
  base_[0] = resolve_joint(m, base.joint_x, base.actuator_x, "base.joint_x");
  base_[1] = resolve_joint(m, base.joint_y, base.actuator_y, "base.joint_y");
  base_[2] = resolve_joint(m, base.joint_yaw, base.actuator_yaw, "base.joint_yaw");
  if (!config_.torso.joint.empty())
    torso_ = resolve_joint(m, config_.torso.joint, config_.torso.actuator, "torso.joint");
  if (!config_.head.pan.joint.empty())
    head_pan_ = resolve_joint(m, config_.head.pan.joint, config_.head.pan.actuator, "head.pan");
  if (!config_.head.tilt.joint.empty())
    head_tilt_ = resolve_joint(m, config_.head.tilt.joint, config_.head.tilt.actuator, "head.tilt");
  if (!config_.head.camera.empty())
    head_camera_ = require_id(m, mjOBJ_CAMERA, config_.head.camera, "head.camera");

  for (std::size_t i = 0; i < config_.arms.size(); ++i) {
    const ArmConfig& ac = config_.arms[i];
    const std::string field = fmt::format("arms[{}]", i);
    ArmModel arm;
    for (std::size_t j = 0; j < ac.joints.size(); ++j)
      arm.joints.push_back(resolve_joint(m, ac.joints[j], ac.actuators.at(j),
                                         fmt::format("{}.joints[{}]", field, j)));
    for (std::size_t j = 0; j < ac.gripper.joints.size(); ++j)
      arm.fingers.push_back(resolve_joint(m, ac.gripper.joints[j], "",
                                          fmt::format("{}.gripper.joints[{}]", field, j)));
    for (std::size_t j = 0; j < ac.gripper.actuators.size(); ++j)
      arm.gripper_actuators.push_back(
          require_id(m, mjOBJ_ACTUATOR, ac.gripper.actuators[j],
                     fmt::format("{}.gripper.actuators[{}]", field, j)));
    for (const auto& body : ac.gripper.bodies)
      arm.finger_bodies.push_back(require_id(m, mjOBJ_BODY, body, field + ".gripper.bodies"));
    arm.tcp_site = require_id(m, mjOBJ_SITE, ac.tcp_site, field + ".tcp_site");
    arm.hand_body = require_id(m, mjOBJ_BODY, ac.hand_body, field + ".hand_body");
    for (int b = 0; b < m->nbody; ++b)
      if (in_subtree(m, b, arm.hand_body)) arm.hand_bodies.push_back(b);
    if (!ac.grasp_weld.empty()) {
      arm.grasp_weld = require_id(m, mjOBJ_EQUALITY, ac.grasp_weld, field + ".grasp_weld");
      if (m->eq_type[arm.grasp_weld] != mjEQ_WELD || m->eq_obj1id[arm.grasp_weld] != arm.hand_body)
        throw std::invalid_argument(
            fmt::format("{}.grasp_weld: '{}' must be a weld with body1 = '{}'", field,
                        ac.grasp_weld, ac.hand_body));
    }
    const auto n = static_cast<Eigen::Index>(arm.joints.size());
    arm.park = Eigen::VectorXd::Zero(n);
    for (Eigen::Index j = 0; j < n && j < static_cast<Eigen::Index>(ac.park.size()); ++j)
      arm.park[j] = ac.park[static_cast<std::size_t>(j)];
    arm.carry = arm.park;
    // Speed limits: the configured cap, lowered by the model's vmax_<joint> numerics.
    arm.max_velocity = Eigen::VectorXd::Constant(n, ac.max_velocity);
    arm.max_acceleration = Eigen::VectorXd::Constant(n, ac.max_acceleration);
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::string numeric = "vmax_" + ac.joints[static_cast<std::size_t>(j)];
      const int id = mj_name2id(m, mjOBJ_NUMERIC, numeric.c_str());
      if (id >= 0 && m->numeric_size[id] >= 1)
        arm.max_velocity[j] = std::min(arm.max_velocity[j], m->numeric_data[m->numeric_adr[id]]);
    }
    for (Eigen::Index j = 0; j < n && j < static_cast<Eigen::Index>(ac.carry.size()); ++j)
      arm.carry[j] = ac.carry[static_cast<std::size_t>(j)];
    // TCP relative to the hand body, from the model's static offsets along the chain.
    Pose hand_to_tcp = make_pose(
        Eigen::Vector3d(m->site_pos[3 * arm.tcp_site], m->site_pos[3 * arm.tcp_site + 1],
                        m->site_pos[3 * arm.tcp_site + 2]),
        Eigen::Quaterniond(m->site_quat[4 * arm.tcp_site], m->site_quat[4 * arm.tcp_site + 1],
                           m->site_quat[4 * arm.tcp_site + 2], m->site_quat[4 * arm.tcp_site + 3]));
    for (int b = m->site_bodyid[arm.tcp_site]; b != arm.hand_body; b = m->body_parentid[b]) {
      if (b <= 0)
        throw std::invalid_argument(fmt::format("{}.tcp_site: '{}' is not below hand_body '{}'",
                                                field, ac.tcp_site, ac.hand_body));
      hand_to_tcp = pose_from_mj(m->body_pos + 3 * b, m->body_quat + 4 * b) * hand_to_tcp;
    }
    arm.hand_to_tcp = hand_to_tcp;
    arms_.push_back(std::move(arm));
  }

  arm_of_body_.assign(static_cast<std::size_t>(m->nbody), -1);
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    const int first = m->jnt_bodyid[arms_[i].joints.front().joint];
    for (int b = 0; b < m->nbody; ++b)
      if (in_subtree(m, b, first)) arm_of_body_[static_cast<std::size_t>(b)] = static_cast<int>(i);
  }

  // Every robot dof except the base's: these get gravity compensation.
  for (int j = 0; j < m->njnt; ++j) {
    if (!is_robot_body(m->jnt_bodyid[j])) continue;
    if (j == base_[0].joint || j == base_[1].joint || j == base_[2].joint) continue;
    const int type = m->jnt_type[j];
    const int ndof = type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1;
    for (int k = 0; k < ndof; ++k) actuated_dofs_.push_back(m->jnt_dofadr[j] + k);
  }
}

Eigen::VectorXd RobotModel::arm_positions(const mjData* d, int arm) const {
  const ArmModel& a = this->arm(arm);
  Eigen::VectorXd q(static_cast<Eigen::Index>(a.joints.size()));
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    q[static_cast<Eigen::Index>(j)] = d->qpos[a.joints[j].qpos];
  return q;
}

void RobotModel::set_arm_positions(mjData* d, int arm, const Eigen::VectorXd& q) const {
  const ArmModel& a = this->arm(arm);
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    d->qpos[a.joints[j].qpos] = q[static_cast<Eigen::Index>(j)];
}

BasePose RobotModel::base_pose(const mjData* d) const {
  return BasePose{d->qpos[base_[0].qpos], d->qpos[base_[1].qpos], d->qpos[base_[2].qpos]};
}

void RobotModel::set_base_pose(mjData* d, const BasePose& pose) const {
  d->qpos[base_[0].qpos] = pose.x;
  d->qpos[base_[1].qpos] = pose.y;
  d->qpos[base_[2].qpos] = pose.yaw;
}

Eigen::VectorXd RobotModel::clamp_to_limits(int arm, const Eigen::VectorXd& q) const {
  const ArmModel& a = this->arm(arm);
  Eigen::VectorXd out = q;
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    out[i] = std::clamp(out[i], a.joints[j].lower, a.joints[j].upper);
  }
  return out;
}

}  // namespace autoexp::planner
