// A RobotConfig resolved against one compiled mjModel: joint, actuator, site and body ids,
// qpos/dof addresses and limits, and state accessors (arm joint values, base pose) that work
// on any mjData of a model with the same layout (the world model and its planning copies).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "planner/pose.h"
#include "planner/robot_config.h"

namespace autoexp::planner {

/// One 1-DOF joint (hinge or slide) with its actuator.
struct JointRef {
  int joint = -1;     ///< joint id
  int qpos = -1;      ///< qpos address
  int dof = -1;       ///< dof address
  int actuator = -1;  ///< actuator id, -1 if none
  bool limited = false;
  double lower = -M_PI;  ///< limit (rad or m); ±2π for unlimited hinges
  double upper = M_PI;
};

/// A resolved arm.
struct ArmModel {
  std::vector<JointRef> joints;
  std::vector<JointRef> fingers;       ///< finger joints (actuator -1: see gripper_actuators)
  std::vector<int> gripper_actuators;  ///< position actuators of the fingers
  std::vector<int> finger_bodies;
  std::vector<int> hand_bodies;  ///< the hand body and every body below it
  int tcp_site = -1;
  int hand_body = -1;
  int grasp_weld = -1;  ///< equality id, -1 if the arm cannot weld
  Eigen::VectorXd park;
  Eigen::VectorXd carry;
  Eigen::VectorXd max_velocity;         ///< rad/s per joint
  Eigen::VectorXd max_acceleration;     ///< rad/s² per joint
  Pose hand_to_tcp = Pose::Identity();  ///< TCP site pose in the hand body frame (T_W^T)
};

/// Planar base pose: x, y (m) and yaw (rad).
struct BasePose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// The robot in one model. Throws std::invalid_argument naming the configuration field when
/// a configured name is missing from the model or a joint is not 1-DOF.
class RobotModel {
 public:
  RobotModel(const mjModel* m, RobotConfig config);

  const RobotConfig& config() const { return config_; }
  int arm_count() const { return static_cast<int>(arms_.size()); }
  const ArmModel& arm(int index) const { return arms_.at(static_cast<std::size_t>(index)); }
  const JointRef& base_x() const { return base_[0]; }
  const JointRef& base_y() const { return base_[1]; }
  const JointRef& base_yaw() const { return base_[2]; }
  bool has_torso() const { return torso_.joint >= 0; }
  const JointRef& torso() const { return torso_; }
  bool has_head() const { return head_pan_.joint >= 0 && head_tilt_.joint >= 0; }
  const JointRef& head_pan() const { return head_pan_; }
  const JointRef& head_tilt() const { return head_tilt_; }
  int head_camera() const { return head_camera_; }
  int root_body() const { return root_body_; }

  /// True for the root body and every body below it.
  bool is_robot_body(int body) const { return robot_body_[static_cast<std::size_t>(body)] != 0; }
  /// The arm whose chain (from its first joint's body down) holds `body`, or -1.
  int arm_of_body(int body) const { return arm_of_body_[static_cast<std::size_t>(body)]; }
  /// Dof addresses of every robot joint except the base (torso, arms, head, fingers).
  const std::vector<int>& actuated_dofs() const { return actuated_dofs_; }

  /// Arm joint values (rad) in `d`.
  Eigen::VectorXd arm_positions(const mjData* d, int arm) const;
  /// Writes arm joint values into d->qpos.
  void set_arm_positions(mjData* d, int arm, const Eigen::VectorXd& q) const;
  /// Base pose in `d` (yaw as stored in qpos, not wrapped).
  BasePose base_pose(const mjData* d) const;
  /// Writes the base pose into d->qpos.
  void set_base_pose(mjData* d, const BasePose& pose) const;
  /// Clamps q into the arm's joint limits.
  Eigen::VectorXd clamp_to_limits(int arm, const Eigen::VectorXd& q) const;

 private:
  JointRef resolve_joint(const mjModel* m, const std::string& joint, const std::string& actuator,
                         const std::string& field) const;

  RobotConfig config_;
  std::vector<ArmModel> arms_;
  JointRef base_[3];
  JointRef torso_;
  JointRef head_pan_;
  JointRef head_tilt_;
  int head_camera_ = -1;
  int root_body_ = -1;
  std::vector<char> robot_body_;
  std::vector<int> arm_of_body_;
  std::vector<int> actuated_dofs_;
};

}  // namespace autoexp::planner
