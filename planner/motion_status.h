// The four result classes of motion requests (thesis 6.3.2) that plans can tell apart.
#pragma once

#include <string_view>

namespace autoexp::planner {

/// Outcome class of a planning or execution request.
enum class MotionStatus {
  kSuccess,         ///< the request was fulfilled
  kPlanningFailed,  ///< no collision-free path was found (start/goal blocked, search exhausted)
  kNoIkSolution,    ///< the goal pose is unreachable or every solution collides
  kControlFailed,   ///< the controllers did not follow the motion
};

/// The thesis's keyword: "success", "planning-failed", "no-ik-solution", "control-failed".
constexpr std::string_view to_string(MotionStatus status) {
  switch (status) {
    case MotionStatus::kSuccess:
      return "success";
    case MotionStatus::kPlanningFailed:
      return "planning-failed";
    case MotionStatus::kNoIkSolution:
      return "no-ik-solution";
    case MotionStatus::kControlFailed:
      return "control-failed";
  }
  return "unknown";
}

}  // namespace autoexp::planner
