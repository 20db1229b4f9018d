// MMVG costmaps of where the robot stood for successful grasps (thesis 5.6): the base pose
// relative to the object (distance in metres, direction object → robot and base yaw offset
// in radians, as the plans' base-pose candidates give them) of every successful grasp, one
// MMVG per object type and one per object type at a location.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"
#include "learners/mmvg.h"

namespace autoexp::learners {

/// Which contexts are grasps and where their base pose is recorded.
struct CostmapOptions {
  std::string grasp_task = "PickingUpAnObject";
  /// The base-pose RTPs are read from the nearest ancestor of this type (the plan that chose
  /// and drove to the pose; its last annotation before the grasp began); "" = the grasp's own.
  std::string pose_task = "FetchingAnObject";
  std::string type_parameter = "object-type";
  std::string location_parameter = "location";
  std::string distance_parameter = "robot-object-distance";  ///< metres
  std::string angle_parameter = "robot-object-angle";        ///< radians
  std::string yaw_parameter = "base-yaw-offset";             ///< radians; "" = 2-D costmaps
  std::size_t min_points = 5;  ///< fewer successful grasps give no costmap
  MmvgOptions mmvg;
};

/// One fitted costmap.
struct BasePoseCostmap {
  std::string object_type;
  std::string location;  ///< "" = every location
  std::size_t points = 0;
  Mmvg model;  ///< dimensions: distance (linear), angle (angle)[, yaw offset (angle)]
};

/// Every (object type, location) pair's successful grasp poses, and the fitted costmaps.
struct BasePoseCostmaps {
  CostmapOptions options;
  /// Successful grasps found per "TYPE" and "TYPE@LOCATION" (also those with too few).
  std::map<std::string, std::size_t> counts;
  /// The costmaps, keyed like `counts`.
  std::map<std::string, BasePoseCostmap> costmaps;
};

/// "TYPE" or "TYPE@LOCATION".
std::string costmap_key(const std::string& object_type, const std::string& location);

/// Collects the poses of `set` and fits the costmaps (deterministic: seeded MMVG).
BasePoseCostmaps learn_base_pose_costmaps(const ExperienceSet& set,
                                          const CostmapOptions& options = {});

/// The rows (distance, angle, yaw offset) of the successful grasps per key, in archive order.
std::map<std::string, std::vector<std::vector<double>>> base_pose_rows(
    const ExperienceSet& set, const CostmapOptions& options);

}  // namespace autoexp::learners
