// Grasp fixation in physics (the thesis's Gazebo "attache" plugin): a hand's inactive weld
// equality is pointed at the grasped body with the current hand→object pose and switched on
// only when both fingers touch the object; releasing switches it off. MuJoCo 2.2.2 keeps the
// switch in mjModel (m->eq_active), see PLATFORM-NOTES.
#pragma once

#include <mujoco/mujoco.h>

#include "planner/robot_model.h"

namespace autoexp::scenario {

/// Which fingers of `arm` touch `body` (or a body below it) in the current contacts of `d`.
struct FingerContacts {
  int touching = 0;  ///< number of finger bodies in contact
  int fingers = 0;   ///< number of finger bodies of the gripper
  bool all() const { return fingers > 0 && touching == fingers; }
};
FingerContacts finger_contacts(const mjModel* m, const mjData* d, const planner::ArmModel& arm,
                               int body);

/// Welds `body` to the arm's hand at their current relative pose (no snap). Throws
/// std::logic_error if the arm has no grasp weld.
void weld_to_hand(mjModel* m, const mjData* d, const planner::ArmModel& arm, int body);

/// Switches the arm's grasp weld off.
void release_weld(mjModel* m, const planner::ArmModel& arm);

/// True if the arm's grasp weld is active and holds `body`.
bool welded(const mjModel* m, const planner::ArmModel& arm, int body);

}  // namespace autoexp::scenario
