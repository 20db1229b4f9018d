// Rigid poses (Eigen::Isometry3d, metres and unit quaternions) read from MuJoCo state, and the
// grasp pose chain of thesis section 6.3.2: where the wrist must be so that the tool centre
// point (TCP) meets an object's handle with a given offset.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

namespace autoexp::planner {

/// A rigid transform: rotation + translation (metres). T_a_b maps coordinates in frame b to a.
using Pose = Eigen::Isometry3d;

/// Builds a pose from a position (m) and a rotation.
Pose make_pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation);

/// Builds a pose from a position (m) and roll/pitch/yaw (rad, applied as
/// Rz(yaw)·Ry(pitch)·Rx(roll)).
Pose make_pose_rpy(const Eigen::Vector3d& position, double roll, double pitch, double yaw);

/// Builds a pose from MuJoCo's position (3) and quaternion (w, x, y, z) arrays.
Pose pose_from_mj(const mjtNum* pos, const mjtNum* quat_wxyz);

/// World pose of body `body` in `d` (needs mj_kinematics).
Pose body_pose(const mjData* d, int body);

/// World pose of site `site` in `d` (needs mj_kinematics).
Pose site_pose(const mjData* d, int site);

/// Writes `pose` as MuJoCo position (3) and quaternion (w, x, y, z).
void pose_to_mj(const Pose& pose, mjtNum* pos, mjtNum* quat_wxyz);

/// 6-D error from `current` to `target`: translation (m) and rotation vector (axis·angle, rad),
/// both in world coordinates.
Eigen::Matrix<double, 6, 1> pose_error(const Pose& current, const Pose& target);

/// Wrist pose in the world that places the TCP at `tcp_to_handle` from the handle (thesis 6.3.2):
///   T_world_wrist = T_world_object · T_object_handle · (T_tcp_handle)⁻¹ · (T_wrist_tcp)⁻¹.
/// `world_object` comes from perception, `object_handle` from the object's knowledge,
/// `tcp_handle` from the task (identity for a grasp, an offset for a pre-grasp) and
/// `wrist_tcp` from the robot's own description.
Pose wrist_pose_for_handle(const Pose& world_object, const Pose& object_handle,
                           const Pose& tcp_handle, const Pose& wrist_tcp);

/// TCP pose in the world for a handle (the wrist-free part of the chain):
///   T_world_tcp = T_world_object · T_object_handle · (T_tcp_handle)⁻¹.
Pose tcp_pose_for_handle(const Pose& world_object, const Pose& object_handle,
                         const Pose& tcp_handle);

/// Pose interpolation: linear in position, spherical-linear in rotation; s in [0, 1].
Pose interpolate(const Pose& a, const Pose& b, double s);

/// Yaw (rad) of a pose's x axis projected on the ground plane.
double yaw_of(const Pose& pose);

/// Wraps an angle (rad) into (-pi, pi].
double wrap_angle(double angle);

}  // namespace autoexp::planner
