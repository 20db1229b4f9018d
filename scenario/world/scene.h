// The content of one episode's kitchen (which objects lie where, where the chairs stand, where
// the robot starts) and its translation into MJCF: scenario/models/kitchen.xml with robot.xml
// inlined and the objects generated from the knowledge base's object types.
// Units: metres, radians; world frame of kitchen.xml.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/knowledge/knowledge.h"

namespace autoexp::scenario {

/// One object in the scene. Its body is `name`, e.g. "cup_0".
struct ObjectInstance {
  std::string name;      ///< MJCF body name: <type>_<k>
  std::string type;      ///< object type of the knowledge base
  std::string location;  ///< where it starts: a knowledge-base location, or "floor"
  Vec3 position{};       ///< world position of the object frame (bottom centre)
  double yaw = 0;        ///< rotation about world z (rad)
  bool usual = true;     ///< false when it starts at a location it does not usually reside at
  std::string role;      ///< "needed", "extra", "distractor", "clutter" or "obstacle"
};

/// Pose of a chair on the floor: position of its centre and yaw (rad).
struct ChairPose {
  double x = 0, y = 0, yaw = 0;
};

/// Everything that varies between episodes' kitchens.
struct SceneSpec {
  std::vector<ObjectInstance> objects;
  /// Pose of chair_i; empty keeps kitchen.xml's chairs.
  std::vector<ChairPose> chairs;
  /// Robot start: x, y, yaw of the base footprint.
  Vec3 robot_start{};
};

/// The repository's model directory (scenario/models under autoexp::kSourceDir).
std::filesystem::path default_models_dir();

/// The scene of scenario/models/objects_default.xml: one instance of each Table 1.1b type at
/// a usual place, the chairs pushed in, the robot at the origin.
SceneSpec default_scene_spec();

/// The standalone MJCF include with the objects of `spec` (default classes and a worldbody);
/// this is what scenario/models/objects_default.xml holds for default_scene_spec().
std::string objects_xml(const KnowledgeBase& kb, const SceneSpec& spec);

/// The complete MJCF text of the scene: kitchen.xml from `models_dir` with robot.xml inlined,
/// the objects of `spec` instead of objects_default.xml, the chairs moved, the constraint
/// buffers sized for the number of objects. Throws std::runtime_error when a model file is
/// missing or malformed and std::out_of_range for unknown object types.
std::string build_scene_xml(const KnowledgeBase& kb, const SceneSpec& spec,
                            const std::filesystem::path& models_dir = default_models_dir());

}  // namespace autoexp::scenario
