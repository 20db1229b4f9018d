// Slip and loss detection of held objects.
#include "scenario/process/in_hand_monitor.h"

#include <fmt/format.h>

#include "scenario/process/grasp_fixation.h"

namespace autoexp::scenario {

InHandMonitor::InHandMonitor(const mjModel* m, const mjData* d, const planner::ArmModel& arm,
                             int body, double max_distance, double max_angle)
    : model_(m),
      data_(d),
      arm_(&arm),
      body_(body),
      max_distance_(max_distance),
      max_angle_(max_angle) {
  reference_ = planner::body_pose(d, arm.hand_body).inverse() * planner::body_pose(d, body);
}

std::optional<std::string> InHandMonitor::check() {
  const planner::Pose now =
      planner::body_pose(data_, arm_->hand_body).inverse() * planner::body_pose(data_, body_);
  const double distance = (now.translation() - reference_.translation()).norm();
  const double angle = Eigen::AngleAxisd(now.linear() * reference_.linear().transpose()).angle();
  max_displacement_ = std::max(max_displacement_, distance);
  max_rotation_ = std::max(max_rotation_, angle);
  if (!welded(model_, *arm_, body_) && distance > 0.005)
    return fmt::format("object lost: weld released, {:.3f} m from its grasp pose", distance);
  if (distance > max_distance_) return fmt::format("object slipped {:.3f} m in the hand", distance);
  if (angle > max_angle_) return fmt::format("object turned {:.3f} rad in the hand", angle);
  return std::nullopt;
}

}  // namespace autoexp::scenario
