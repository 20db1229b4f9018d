// The atomic plans over the process modules (thesis Table 4.1, Figure 4.8): each calls one
// primitive of the current robot's Embodiment (or its perception) and turns a failed Outcome
// into the matching typed failure, with the primitive's details (arm, object, location).
// Their task types are those of thesis Table 7.2 (Navigate, HeadMovement, PerceivingObjects,
// OpeningAGripper, ClosingAGripper, ArmMovement, LiftingAnObject, CarryingAnObject,
// PuttingDownAnObject, ParkingArms) plus MovingTorso, OpeningAContainer, ClosingAContainer.
#pragma once

#include <string>
#include <vector>

#include "planner/pose.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/plans/designator.h"
#include "scenario/plans/plan.h"
#include "scenario/process/outcome.h"

namespace autoexp::scenario::plans {

/// A pose as designator JSON: {"position": [x, y, z], "quaternion": [w, x, y, z]}.
nlohmann::json frame_json(const planner::Pose& pose);
/// Inverse of frame_json; throws nlohmann::json exceptions for other shapes.
planner::Pose frame_from_json(const nlohmann::json& json);

/// Throws the plan failure of a failed process-module outcome (nothing on success);
/// `details` are added to the outcome's own (arm, object, primitive).
void throw_on_failure(const Outcome& outcome, nlohmann::json details = nlohmann::json::object());

/// Navigate to a location designator with "pose": {"x", "y", "yaw"} (m, rad); its "name"
/// (what the pose is for) is reported as the failure's location.
extern const Plan<void(const Designator&)> navigate;
/// Raise or lower the torso to `height` (m of lift).
extern const Plan<void(double)> move_torso;
/// Point the head at a location designator with "point": [x, y, z].
extern const Plan<void(const Designator&)> look_at;
/// Perceive objects matching an object designator ("type", optionally "location" — the
/// place looked at): returns their designators (name, type, pose, location), each equated to
/// the belief of the same object when there was one. Throws ObjectNotFound when none matches.
extern const Plan<std::vector<Designator>(const Designator&)> perceive_objects;

/// Open the gripper of `arm`.
extern const Plan<void(const std::string&)> open_gripper;
/// An arm motion described by an action designator: "arm", "motion" (pre-grasp | grasp |
/// retract), "object" (name) and "grasp-frame" (the grasp in the object frame: position [3],
/// approach [3], closing [3]). "retract" moves the TCP 0.12 m straight back along its approach
/// axis without collision checks (out of contact) and parks the arm.
extern const Plan<void(const Designator&)> move_arm;
/// Close the gripper of `arm` on the named object (enclose; fails when the fingers miss).
extern const Plan<void(const std::string&, const std::string&)> close_gripper;
/// Lift what `arm` holds.
extern const Plan<void(const std::string&)> lift_object;
/// Bring what `arm` holds into the carry pose.
extern const Plan<void(const std::string&)> carry_object;
/// Put what `arm` holds down at a location designator with "object-pose": {"x", "y", "z",
/// "yaw"} (the world pose of the object frame): pre-putdown, putdown, release, unhand, park,
/// then the object must rest where intended.
extern const Plan<void(const std::string&, const Designator&)> put_down_object;
/// Park `arm`.
extern const Plan<void(const std::string&)> park_arm;
/// Open (degree > 0) or close (degree 0) a knowledge-base container with `arm`.
extern const Plan<void(const std::string&, const std::string&, double)> open_container;
extern const Plan<void(const std::string&, const std::string&)> close_container;

/// The knowledge base's grasp `grasp` of `object_type` (std::out_of_range if it has none).
const Grasp& knowledge_grasp(const std::string& object_type, const std::string& grasp);

/// The grasp frame of a knowledge-base grasp for an object whose yaw is `object_yaw`, seen by
/// a robot at base position (bx, by): the grasp rotated about the object's z axis within its
/// symmetry so that it faces the robot, a horizontal approach tipped down by `tilt` rad about
/// the closing axis. Returns T_object_grasp (x = approach).
planner::Pose grasp_frame(const std::string& object_type, const std::string& grasp,
                          double object_yaw, double object_x, double object_y, double bx, double by,
                          double tilt = 0.0);

}  // namespace autoexp::scenario::plans
