// Trajectory following with tracking monitoring and gravity compensation.
#include "planner/controller.h"

#include <fmt/format.h>

#include <cmath>

namespace autoexp::planner {

Controller::Controller(Physics physics, const RobotConfig& config)
    : physics_(std::move(physics)), robot_(physics_.model, config) {
  if (!physics_.step) {
    mjModel* m = physics_.model;
    mjData* d = physics_.data;
    physics_.step = [m, d] { mj_step(m, d); };
  }
  mj_forward(physics_.model, physics_.data);
  // Every position actuator of the robot holds its joint where it is.
  const mjModel* m = physics_.model;
  mjData* d = physics_.data;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int joint = m->actuator_trnid[2 * a];
    if (!robot_.is_robot_body(m->jnt_bodyid[joint])) continue;
    if (m->actuator_biasprm[a * mjNBIAS + 1] < 0.0)
      d->ctrl[a] = d->qpos[m->jnt_qposadr[joint]];
    else
      d->ctrl[a] = 0.0;
  }
  hold_base(robot_.base_pose(d));
}

Controller::Drive Controller::drive_of(const JointRef& joint) const {
  if (joint.actuator < 0) return Drive::kNone;
  const mjtNum* bias = physics_.model->actuator_biasprm + joint.actuator * mjNBIAS;
  if (bias[1] < 0.0) return Drive::kPosition;
  if (bias[2] < 0.0) return Drive::kVelocity;
  return Drive::kNone;
}

int Controller::base_index(const JointRef& joint) const {
  for (int k = 0; k < 3; ++k) {
    const JointRef& b = k == 0 ? robot_.base_x() : k == 1 ? robot_.base_y() : robot_.base_yaw();
    if (b.joint == joint.joint) return k;
  }
  return -1;
}

void Controller::hold_base(const BasePose& pose) {
  base_target_[0] = pose.x;
  base_target_[1] = pose.y;
  base_target_[2] = pose.yaw;
  for (double& v : base_feedforward_) v = 0.0;
}

void Controller::step() {
  const mjModel* m = physics_.model;
  mjData* d = physics_.data;
  // Base: feed-forward velocity plus position feedback towards the current target.
  const double gain = robot_.config().base.position_gain;
  for (int k = 0; k < 3; ++k) {
    const JointRef& b = k == 0 ? robot_.base_x() : k == 1 ? robot_.base_y() : robot_.base_yaw();
    if (b.actuator < 0 || drive_of(b) != Drive::kVelocity) continue;
    d->ctrl[b.actuator] = base_feedforward_[k] + gain * (base_target_[k] - d->qpos[b.qpos]);
  }
  // Gravity (and Coriolis) compensation of the robot's own joints, from the last step.
  if (robot_.config().gravity_compensation)
    for (int dof : robot_.actuated_dofs()) d->qfrc_applied[dof] = d->qfrc_bias[dof];
  (void)m;
  physics_.step();
}

std::optional<std::string> Controller::wait(double seconds, const Monitor& monitor) {
  const double end = time() + seconds;
  while (time() < end) {
    step();
    if (monitor)
      if (auto reason = monitor()) return reason;
  }
  return std::nullopt;
}

ExecutionResult Controller::follow(const std::vector<JointRef>& joints,
                                   const Trajectory& trajectory, const TrackingOptions& options,
                                   const Monitor& monitor) {
  const mjModel* m = physics_.model;
  mjData* d = physics_.data;
  ExecutionResult result;
  const double t0 = time();
  auto limit_of = [&](const JointRef& j, double angular, double linear) {
    return m->jnt_type[j.joint] == mjJNT_HINGE ? angular : linear;
  };
  // Writes the reference at trajectory time t into the actuators.
  auto command = [&](double t) {
    const Eigen::VectorXd q = trajectory.position(t);
    const Eigen::VectorXd v = trajectory.velocity(t);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const JointRef& j = joints[i];
      const auto k = static_cast<Eigen::Index>(i);
      if (const int b = base_index(j); b >= 0) {
        base_target_[b] = q[k];
        base_feedforward_[b] = v[k];
      } else if (drive_of(j) == Drive::kPosition) {
        d->ctrl[j.actuator] = q[k];
      }
    }
    return q;
  };
  // Largest error relative to its limit; index of the worst joint.
  auto worst = [&](const Eigen::VectorXd& q_ref, double angular, double linear, double& ratio,
                   double& error) {
    std::size_t worst_index = 0;
    ratio = 0.0;
    error = 0.0;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const double e = std::abs(d->qpos[joints[i].qpos] - q_ref[static_cast<Eigen::Index>(i)]);
      const double r = e / limit_of(joints[i], angular, linear);
      if (r > ratio) {
        ratio = r;
        error = e;
        worst_index = i;
      }
    }
    return worst_index;
  };
  auto joint_name = [&](std::size_t i) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, joints[i].joint);
    return std::string(name ? name : "?");
  };

  // Track the reference.
  const double duration = trajectory.duration();
  while (time() - t0 < duration) {
    const Eigen::VectorXd q_ref = command(time() - t0 + m->opt.timestep);
    step();
    double ratio = 0.0;
    double error = 0.0;
    const std::size_t w =
        worst(q_ref, options.max_error_angular, options.max_error_linear, ratio, error);
    result.max_error = std::max(result.max_error, error);
    if (ratio > 1.0) {
      command(time() - t0);  // freeze the reference where the robot is stuck
      for (std::size_t i = 0; i < joints.size(); ++i)
        if (const int b = base_index(joints[i]); b >= 0) {
          base_target_[b] = d->qpos[joints[i].qpos];
          base_feedforward_[b] = 0.0;
        } else if (drive_of(joints[i]) == Drive::kPosition) {
          d->ctrl[joints[i].actuator] = d->qpos[joints[i].qpos];
        }
      result.status = MotionStatus::kControlFailed;
      result.duration = time() - t0;
      result.detail = fmt::format("tracking error of {:.3f} on {} at t={:.2f} s", error,
                                  joint_name(w), time() - t0);
      return result;
    }
    if (monitor)
      if (auto reason = monitor()) {
        result.aborted = true;
        result.status = MotionStatus::kControlFailed;
        result.duration = time() - t0;
        result.detail = *reason;
        return result;
      }
  }
  // Settle at the final position.
  const Eigen::VectorXd q_end = command(duration);
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (const int b = base_index(joints[i]); b >= 0) base_feedforward_[b] = 0.0;
  const double settle_start = time();
  while (true) {
    double ratio = 0.0;
    double error = 0.0;
    const std::size_t w = worst(q_end, options.settle_angular, options.settle_linear, ratio, error);
    double speed = 0.0;
    for (const JointRef& j : joints) speed = std::max(speed, std::abs(d->qvel[j.dof]));
    if (ratio <= 1.0 && speed <= options.settle_speed) break;
    if (time() - settle_start > options.settle_time) {
      result.status = MotionStatus::kControlFailed;
      result.duration = time() - t0;
      result.detail = fmt::format("did not settle: {} off by {:.4f} (speed {:.3f})", joint_name(w),
                                  error, speed);
      return result;
    }
    step();
    if (monitor)
      if (auto reason = monitor()) {
        result.aborted = true;
        result.status = MotionStatus::kControlFailed;
        result.duration = time() - t0;
        result.detail = *reason;
        return result;
      }
  }
  result.duration = time() - t0;
  return result;
}

ExecutionResult Controller::follow_arm(int arm, const Trajectory& trajectory,
                                       const TrackingOptions& options, const Monitor& monitor) {
  return follow(robot_.arm(arm).joints, trajectory, options, monitor);
}

ExecutionResult Controller::follow_base(const Trajectory& trajectory,
                                        const TrackingOptions& options, const Monitor& monitor) {
  return follow({robot_.base_x(), robot_.base_y(), robot_.base_yaw()}, trajectory, options,
                monitor);
}

void Controller::set_gripper(int arm, double opening) {
  for (int actuator : robot_.arm(arm).gripper_actuators) physics_.data->ctrl[actuator] = opening;
}

Eigen::VectorXd Controller::wait_gripper(int arm, double timeout) {
  const ArmModel& a = robot_.arm(arm);
  const double end = time() + timeout;
  int still = 0;
  while (time() < end) {
    step();
    double speed = 0.0;
    for (const JointRef& f : a.fingers)
      speed = std::max(speed, std::abs(physics_.data->qvel[f.dof]));
    still = speed < 0.002 ? still + 1 : 0;
    if (still > 25) break;
  }
  Eigen::VectorXd q(static_cast<Eigen::Index>(a.fingers.size()));
  for (std::size_t i = 0; i < a.fingers.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = physics_.data->qpos[a.fingers[i].qpos];
  return q;
}

void Controller::set_target(const JointRef& joint, double value) {
  if (joint.actuator >= 0) physics_.data->ctrl[joint.actuator] = value;
}

}  // namespace autoexp::planner
