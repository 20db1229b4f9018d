// The typed failure hierarchy of the generalized plans (thesis 6.1, Table 6.1; the classes of
// CRAM's plan failures): every failure a plan throws is a PlanFailure subclass that carries
// its class name (as recorded in the episodic memory), its Table 6.1 category and the details
// a handler or the failure taxonomy needs (arm, object type, location, ...). Handlers catch
// them by class (with_failure_handling), so a handler for ManipulationFailure also handles
// ManipulationPoseUnreachable and ObjectLost.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "recorder/recorder.h"

namespace autoexp::scenario::plans {

/// The two dimensions of thesis Table 6.1.
enum class FailureCategory {
  kOutcomeDiffers,        ///< anticipated, platform dependent (failed grasp, not seen, no space)
  kPlannedUncertainty,    ///< anticipated, task related (no cup in this cupboard)
  kComponentFailed,       ///< unanticipated, platform dependent (controller failure)
  kPreconditionViolated,  ///< unanticipated, task related (no cup anywhere in the kitchen)
};

/// "outcome-differs", "planned-uncertainty", "component-failed", "precondition-violated".
std::string_view to_string(FailureCategory category);

/// Base of every plan failure. Copies share their recording state, so a failure rethrown
/// with `throw;` or copied into a handler is still the same recorded failure instance.
class PlanFailure : public std::runtime_error {
 public:
  /// `failure_class`: the recorded class name (CamelCase, e.g. "ObjectNotFound");
  /// `details`: a JSON object of what the failure is about (keys sorted by nlohmann::json).
  PlanFailure(std::string failure_class, FailureCategory category, const std::string& message,
              nlohmann::json details = nlohmann::json::object());

  /// The recorded class name, e.g. "ManipulationPoseUnreachable".
  const std::string& failure_class() const { return failure_class_; }
  /// The thesis keyword, e.g. "manipulation-pose-unreachable".
  std::string keyword() const;
  FailureCategory category() const { return category_; }
  /// What the failure is about (arm, object, object-type, location, primitive, ...).
  const nlohmann::json& details() const { return details_; }
  /// Adds one detail (used by plans that rethrow with more context).
  void set_detail(const std::string& key, nlohmann::json value);

  /// Recording state (set by the plan runtime the first time the failure leaves a context).
  bool recorded() const { return state_->id.value != 0; }
  recorder::FailureId id() const { return state_->id; }
  /// Task type of the context that threw it ("" before it was recorded).
  const std::string& thrown_in() const { return state_->thrown_in; }
  void mark_recorded(recorder::FailureId id, std::string thrown_in) const;
  /// Task type of the last plan the failure propagated out of (the "failed sub-task" seen
  /// by the plan that catches it, thesis 6.1.2); "" before it left any plan.
  const std::string& via() const { return state_->via; }
  void passed(std::string task_type) const { state_->via = std::move(task_type); }

 private:
  struct State {
    recorder::FailureId id;
    std::string thrown_in;
    std::string via;
  };
  std::string failure_class_;
  FailureCategory category_;
  nlohmann::json details_;
  std::shared_ptr<State> state_;
};

/// Declares a failure class `Name` derived from `Base` with a fixed category.
#define AUTOEXP_PLAN_FAILURE(Name, Base, Category)                                               \
  class Name : public Base {                                                                     \
   public:                                                                                       \
    explicit Name(const std::string& message, nlohmann::json details = nlohmann::json::object()) \
        : Base(#Name, FailureCategory::Category, message, std::move(details)) {}                 \
                                                                                                 \
   protected:                                                                                    \
    Name(std::string failure_class, FailureCategory category, const std::string& message,        \
         nlohmann::json details)                                                                 \
        : Base(std::move(failure_class), category, message, std::move(details)) {}               \
  }

// Abstract families (caught by handlers; never thrown themselves).
AUTOEXP_PLAN_FAILURE(NavigationFailure, PlanFailure, kOutcomeDiffers);
AUTOEXP_PLAN_FAILURE(PerceptionFailure, PlanFailure, kOutcomeDiffers);
AUTOEXP_PLAN_FAILURE(ManipulationFailure, PlanFailure, kOutcomeDiffers);
/// Arm motion failures are manipulation failures (the arm could not get there).
AUTOEXP_PLAN_FAILURE(MotionFailure, ManipulationFailure, kOutcomeDiffers);
AUTOEXP_PLAN_FAILURE(TaskFailure, PlanFailure, kPreconditionViolated);

/// The base did not arrive: no path, goal blocked, stuck on the way.
AUTOEXP_PLAN_FAILURE(LocationNotReached, NavigationFailure, kOutcomeDiffers);
/// Looking at a place did not show a matching object (a perception miss or it is not there).
AUTOEXP_PLAN_FAILURE(ObjectNotFound, PerceptionFailure, kPlannedUncertainty);
/// A grasp or put-down did not have the intended effect (fingers missed, object misplaced).
AUTOEXP_PLAN_FAILURE(ManipulationFailed, ManipulationFailure, kOutcomeDiffers);
/// No arm configuration reaches the requested pose from where the robot stands.
AUTOEXP_PLAN_FAILURE(ManipulationPoseUnreachable, ManipulationFailure, kOutcomeDiffers);
/// The held object slipped or fell out of the hand.
AUTOEXP_PLAN_FAILURE(ObjectLost, ManipulationFailure, kOutcomeDiffers);
/// No free, reachable spot for the object at its destination ("missing space").
AUTOEXP_PLAN_FAILURE(NoPlacementPose, ManipulationFailure, kOutcomeDiffers);
/// A container would not open or close.
AUTOEXP_PLAN_FAILURE(ArticulationFailed, ManipulationFailure, kOutcomeDiffers);
/// The motion planner found no collision-free path.
AUTOEXP_PLAN_FAILURE(PlanningFailed, MotionFailure, kOutcomeDiffers);
/// The goal pose has no collision-free IK solution.
AUTOEXP_PLAN_FAILURE(NoIkSolution, MotionFailure, kOutcomeDiffers);
/// The controllers did not follow the motion (a robot component failed).
AUTOEXP_PLAN_FAILURE(ControlFailed, MotionFailure, kComponentFailed);
/// No instance of the object exists anywhere the robot can look (and none substitutes it).
AUTOEXP_PLAN_FAILURE(ObjectUnavailable, TaskFailure, kPreconditionViolated);
/// The plan ran out of solutions (base poses, grasps, placements) for a sub-goal.
AUTOEXP_PLAN_FAILURE(SolutionsExhausted, TaskFailure, kPreconditionViolated);

}  // namespace autoexp::scenario::plans
