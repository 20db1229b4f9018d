// The pick-up-cup → carry → put-down-on-table demonstration in the full kitchen (a
// scenario::World of the default scene, cup moved to the sink counter): the process modules in
// sequence, with before/after pictures, as run by the pickplace-demo program and its test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/process/outcome.h"

namespace autoexp::scenario {

/// Inputs of the demo.
struct PickPlaceDemoOptions {
  std::string models_dir;  ///< folder of kitchen.xml and robot.xml (default: scenario/models)
  std::string robot;       ///< robot YAML (default: scenario/process/pr2_robot.yaml)
  std::string before_png;  ///< picture before the pick (empty = none)
  std::string after_png;   ///< picture after the put-down (empty = none)
  std::uint64_t seed = 1;
  std::string object = "cup_0";
};

/// What happened.
struct PickPlaceDemoResult {
  std::vector<Outcome> outcomes;  ///< every primitive (and composite), in the order they ended
  bool success = false;
  double carried_distance = 0.0;      ///< m the base drove while holding the cup
  double in_hand_displacement = 0.0;  ///< m, largest in-hand pose change on the way
  double placement_error = 0.0;       ///< m from the target put-down pose
  double tilt = 0.0;                  ///< rad between the cup's axis and vertical at the end
  double simulated_time = 0.0;        ///< s
  /// The world's grasp fixation held the object on the way (World::attached named it after
  /// the drive) and let go of it after the put-down.
  bool world_fixation = false;
};

/// Runs the demo; throws std::runtime_error for unreadable inputs, never for robot failures
/// (those are in the result).
PickPlaceDemoResult run_pickplace_demo(const PickPlaceDemoOptions& options);

}  // namespace autoexp::scenario
