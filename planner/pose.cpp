// Pose helpers and the thesis 6.3.2 grasp chain.
#include "planner/pose.h"

#include <cmath>

namespace autoexp::planner {

Pose make_pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation) {
  Pose pose = Pose::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = position;
  return pose;
}

Pose make_pose_rpy(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return make_pose(position, q);
}

Pose pose_from_mj(const mjtNum* pos, const mjtNum* quat_wxyz) {
  return make_pose(Eigen::Vector3d(pos[0], pos[1], pos[2]),
                   Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]));
}

Pose body_pose(const mjData* d, int body) {
  return pose_from_mj(d->xpos + 3 * body, d->xquat + 4 * body);
}

Pose site_pose(const mjData* d, int site) {
  Pose pose = Pose::Identity();
  const mjtNum* r = d->site_xmat + 9 * site;
  pose.linear() << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  pose.translation() = Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                                       d->site_xpos[3 * site + 2]);
  return pose;
}

void pose_to_mj(const Pose& pose, mjtNum* pos, mjtNum* quat_wxyz) {
  const Eigen::Quaterniond q(pose.linear());
  for (int i = 0; i < 3; ++i) pos[i] = pose.translation()[i];
  quat_wxyz[0] = q.w();
  quat_wxyz[1] = q.x();
  quat_wxyz[2] = q.y();
  quat_wxyz[3] = q.z();
}

Eigen::Matrix<double, 6, 1> pose_error(const Pose& current, const Pose& target) {
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd delta(target.linear() * current.linear().transpose());
  error.tail<3>() = delta.axis() * delta.angle();
  return error;
}

Pose tcp_pose_for_handle(const Pose& world_object, const Pose& object_handle,
                         const Pose& tcp_handle) {
  return world_object * object_handle * tcp_handle.inverse();
}

Pose wrist_pose_for_handle(const Pose& world_object, const Pose& object_handle,
                           const Pose& tcp_handle, const Pose& wrist_tcp) {
  return tcp_pose_for_handle(world_object, object_handle, tcp_handle) * wrist_tcp.inverse();
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  return make_pose((1.0 - s) * a.translation() + s * b.translation(), qa.slerp(s, qb));
}

double yaw_of(const Pose& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double wrap_angle(double angle) {
  angle = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (angle <= 0.0) angle += 2.0 * M_PI;
  return angle - M_PI;
}

}  // namespace autoexp::planner
