// What a process module (thesis Table 4.1 primitive) reports back to the plans: a value with
// the thesis's failure class, the motion result class behind it (6.3.2) and the details a
// failure handler needs — which primitive, which arm, which object, which pose.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "planner/motion_status.h"
#include "planner/pose.h"

namespace autoexp::scenario {

/// Failure classes the plans catch (thesis 6.1, 6.3.2, Table 7.2).
enum class Failure {
  kNone,                         ///< success
  kLocationNotReached,           ///< navigation: no path, goal blocked, or the base got stuck
  kManipulationPoseUnreachable,  ///< no IK solution for the requested pose
  kManipulationFailed,           ///< planning failed, grasp did not enclose, object misplaced
  kControlFailed,                ///< the controllers did not follow (escalate)
  kObjectLost,                   ///< the held object slipped or fell during transport
};

/// Thesis keyword: "location-not-reached", "manipulation-pose-unreachable",
/// "manipulation-failed", "control-failed", "object-lost"; "none" for success.
std::string_view to_string(Failure failure);

/// The result of one primitive.
struct Outcome {
  std::string primitive;  ///< "navigate", "pre-grasp", "grasp", "enclose", "lift", ...
  Failure failure = Failure::kNone;
  planner::MotionStatus motion = planner::MotionStatus::kSuccess;  ///< 6.3.2 class behind it
  std::string arm;                    ///< arm used ("left"/"right"), empty if none
  std::string object;                 ///< object acted on, empty if none
  std::optional<planner::Pose> pose;  ///< target pose (TCP or base, world frame)
  std::string detail;                 ///< human-readable cause
  double start_time = 0.0;            ///< simulated time, s
  double end_time = 0.0;              ///< simulated time, s

  bool ok() const { return failure == Failure::kNone; }
};

/// Failure class of a motion result inside a manipulation primitive (6.3.2 → plan classes).
Failure manipulation_failure(planner::MotionStatus status);

/// JSON for the recorder: {"primitive", "failure", "motion", "arm", "object", "pose":
/// {"position": [x,y,z], "quaternion": [w,x,y,z]}, "detail", "start", "end"}.
nlohmann::ordered_json to_json(const Outcome& outcome);

}  // namespace autoexp::scenario
