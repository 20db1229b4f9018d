// Failure class names and JSON form of process-module outcomes.
#include "scenario/process/outcome.h"

namespace autoexp::scenario {

std::string_view to_string(Failure failure) {
  switch (failure) {
    case Failure::kNone:
      return "none";
    case Failure::kLocationNotReached:
      return "location-not-reached";
    case Failure::kManipulationPoseUnreachable:
      return "manipulation-pose-unreachable";
    case Failure::kManipulationFailed:
      return "manipulation-failed";
    case Failure::kControlFailed:
      return "control-failed";
    case Failure::kObjectLost:
      return "object-lost";
  }
  return "unknown";
}

Failure manipulation_failure(planner::MotionStatus status) {
  switch (status) {
    case planner::MotionStatus::kSuccess:
      return Failure::kNone;
    case planner::MotionStatus::kNoIkSolution:
      return Failure::kManipulationPoseUnreachable;
    case planner::MotionStatus::kPlanningFailed:
      return Failure::kManipulationFailed;
    case planner::MotionStatus::kControlFailed:
      return Failure::kControlFailed;
  }
  return Failure::kManipulationFailed;
}

nlohmann::ordered_json to_json(const Outcome& o) {
  nlohmann::ordered_json j;
  j["primitive"] = o.primitive;
  j["failure"] = std::string(to_string(o.failure));
  j["motion"] = std::string(planner::to_string(o.motion));
  j["arm"] = o.arm;
  j["object"] = o.object;
  if (o.pose) {
    const Eigen::Vector3d p = o.pose->translation();
    const Eigen::Quaterniond q(o.pose->linear());
    j["pose"] = {{"position", {p.x(), p.y(), p.z()}}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
  } else {
    j["pose"] = nullptr;
  }
  j["detail"] = o.detail;
  j["start"] = o.start_time;
  j["end"] = o.end_time;
  return j;
}

}  // namespace autoexp::scenario
