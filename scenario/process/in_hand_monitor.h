// In-hand monitoring during transport (thesis 4.3.4): watches a held object's pose relative to
// the hand and its fixation, and reports when it slipped or was lost.
#pragma once

#include <mujoco/mujoco.h>

#include <optional>
#include <string>

#include "planner/pose.h"
#include "planner/robot_model.h"

namespace autoexp::scenario {

/// Compares the current hand→object pose with the one at the grasp.
class InHandMonitor {
 public:
  /// Starts watching `body` held by `arm` from the current state of `d`; `max_distance` (m)
  /// and `max_angle` (rad) are the displacements that count as lost.
  InHandMonitor(const mjModel* m, const mjData* d, const planner::ArmModel& arm, int body,
                double max_distance, double max_angle);

  /// Nothing while the object sits in the hand; otherwise the reason ("weld released",
  /// "slipped 0.034 m in the hand").
  std::optional<std::string> check();

  /// Largest displacement seen so far (m) and rotation (rad).
  double max_displacement() const { return max_displacement_; }
  double max_rotation() const { return max_rotation_; }

 private:
  const mjModel* model_;
  const mjData* data_;
  const planner::ArmModel* arm_;
  int body_;
  double max_distance_;
  double max_angle_;
  planner::Pose reference_;
  double max_displacement_ = 0.0;
  double max_rotation_ = 0.0;
};

}  // namespace autoexp::scenario
