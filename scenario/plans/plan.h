// The plan language's core (thesis 4.1.3 def-plan, 5.4.1 cram_beliefstate, 4.4.1
// with-context): plans are ordinary C++ functions declared through one construct, Plan<>,
// that records every call as a task context of the active plan runtime — arguments as
// parameters, the result, failures thrown through it — and runs the plan's clean-up routines
// when it is abandoned. Plan code records nothing itself except RTP annotations (rtp()) at
// its decision points. with_context() sets nested, scoped constraints that lower plans read
// with context_constraint() without receiving them as arguments.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <concepts>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "recorder/recorder.h"
#include "scenario/plans/designator.h"
#include "scenario/plans/failure_taxonomy.h"
#include "scenario/plans/failures.h"

namespace autoexp::scenario::plans {

/// Contextual constraints: name -> value (e.g. "valid-arms" -> ["left"]).
using Constraints = std::map<std::string, nlohmann::json>;

class PlanFrame;

/// The state plans run in: the recorder (optional: without one nothing is recorded), the
/// stack of running plans, the contextual constraints and the failure taxonomy. One runtime
/// per episode; it becomes the thread's current runtime through an Activation.
class PlanRuntime {
 public:
  /// `recorder` may be null; it must outlive the runtime.
  explicit PlanRuntime(recorder::Recorder* recorder = nullptr);
  PlanRuntime(const PlanRuntime&) = delete;
  PlanRuntime& operator=(const PlanRuntime&) = delete;

  /// Makes a runtime the current one of this thread until destroyed (nests).
  class Activation {
   public:
    explicit Activation(PlanRuntime& runtime);
    ~Activation();
    Activation(const Activation&) = delete;
    Activation& operator=(const Activation&) = delete;

   private:
    PlanRuntime* previous_;
  };

  /// The current runtime; throws std::logic_error when none is active.
  static PlanRuntime& current();
  /// The current runtime or nullptr.
  static PlanRuntime* active();

  recorder::Recorder* recorder() const { return recorder_; }
  FailureTaxonomy& taxonomy() { return taxonomy_; }
  const FailureTaxonomy& taxonomy() const { return taxonomy_; }

  /// The innermost running frame (plan or failure handling), or nullptr at top level.
  PlanFrame* frame() const { return frames_.empty() ? nullptr : frames_.back(); }
  /// The innermost running plan (failure-handling frames skipped), or nullptr.
  PlanFrame* plan_frame() const;
  /// Task types of the running plans, outermost first.
  std::vector<std::string> task_stack() const;

  /// The innermost constraint set.
  const Constraints& constraints() const { return constraints_.back(); }

  /// Records `designator` in the innermost recorded context for `purpose` (add-designator
  /// the first time, then a use of the same designator). No-op without a recorder.
  void record_designator(const Designator& designator, std::string_view purpose);
  /// Records the equate link of two designators (both recorded first if needed).
  void record_equate(const Designator& earlier, const Designator& later);

 private:
  friend class PlanFrame;
  friend class ConstraintScope;
  recorder::Recorder* recorder_;
  std::vector<PlanFrame*> frames_;
  std::vector<Constraints> constraints_;
  FailureTaxonomy taxonomy_;
};

/// One running plan (or failure-handling construct): its recorded context, its task type and
/// its clean-up routines. Created by Plan<> and with_failure_handling(); plan code reaches the
/// innermost one through rtp() and on_abandon().
class PlanFrame {
 public:
  /// `handling`: a failure-handling construct rather than a plan (RTPs skip it).
  PlanFrame(PlanRuntime& runtime, std::string task_type, bool handling = false);
  ~PlanFrame();
  PlanFrame(const PlanFrame&) = delete;
  PlanFrame& operator=(const PlanFrame&) = delete;

  const std::string& task_type() const { return task_type_; }
  PlanRuntime& runtime() const { return *runtime_; }
  bool handling() const { return handling_; }
  /// The recorded context (nullptr without a recorder).
  recorder::ContextScope* context() { return context_ ? &*context_ : nullptr; }

  /// Annotates a parameter of this context.
  void annotate(recorder::ParameterKind kind, std::string_view name, recorder::ValueArg value);
  /// Records a failure leaving this frame: add-failure the first time (this frame threw it),
  /// and, when `plan` (this frame is a plan, not a handling construct), notes that it passed
  /// through this plan.
  void failure_leaving(const PlanFailure& failure, bool plan = true);
  /// catch-failure / rethrow-failure of this context.
  void caught(const PlanFailure& failure);
  void rethrown(const PlanFailure& failure);

  /// Registers a clean-up routine run (newest first) if this plan is abandoned by a failure.
  /// It runs after the plan body's locals are gone: capture by value. Returns its index.
  std::size_t add_cleanup(std::string name, std::function<void()> routine);
  /// Drops a clean-up routine (its effect was reverted or is wanted now).
  void dismiss_cleanup(std::size_t index);
  /// Runs the pending clean-up routines (newest first), each as a recorded "CleaningUp"
  /// context; failures inside them are recorded, caught here and not propagated.
  void run_cleanups();

 private:
  struct Cleanup {
    std::string name;
    std::function<void()> routine;
    bool active = true;
  };
  PlanRuntime* runtime_;
  std::string task_type_;
  bool handling_ = false;
  std::optional<recorder::ContextScope> context_;
  std::vector<Cleanup> cleanups_;
};

/// Annotates an RTP (Relevant Task Parameter, thesis 5.5.1) on the innermost running plan
/// (inside a with_failure_handling body: on the plan around it).
void rtp(std::string_view name, recorder::ValueArg value);
/// Annotates a non-RTP note on the innermost running plan.
void note(std::string_view name, recorder::ValueArg value);

/// Handle of a clean-up routine registered with on_abandon().
class CleanupHandle {
 public:
  CleanupHandle() = default;
  CleanupHandle(PlanFrame* frame, std::size_t index) : frame_(frame), index_(index) {}
  /// The routine is no longer needed (e.g. the container was closed by the plan itself).
  void dismiss();

 private:
  PlanFrame* frame_ = nullptr;
  std::size_t index_ = 0;
};

/// Registers a clean-up routine of the innermost running plan (see PlanFrame::add_cleanup).
CleanupHandle on_abandon(std::string name, std::function<void()> routine);

/// The value of a contextual constraint, or nullptr when no enclosing with_context set it.
const nlohmann::json* context_constraint(std::string_view name);

/// RAII form of with_context: pushes `constraints` over the current ones until destroyed.
class ConstraintScope {
 public:
  explicit ConstraintScope(const Constraints& constraints);
  ~ConstraintScope();
  ConstraintScope(const ConstraintScope&) = delete;
  ConstraintScope& operator=(const ConstraintScope&) = delete;

 private:
  PlanRuntime* runtime_;
};

/// with-context (thesis 4.4.1): runs `body` with `constraints` added to (or overriding) the
/// enclosing ones; the previous constraints return when it ends, however it ends.
template <typename Body>
decltype(auto) with_context(const Constraints& constraints, Body&& body) {
  ConstraintScope scope(constraints);
  return std::forward<Body>(body)();
}

// --- annotation of arguments and results -------------------------------------------------

/// Types recorded as plain parameter values.
template <typename T>
concept PlainParameter =
    std::is_arithmetic_v<std::decay_t<T>> || std::is_convertible_v<const T&, std::string_view>;

/// Records one argument or result. Overloads: plain values, designators (recorded as a
/// designator with the parameter name as purpose, annotated with its summary), optionals
/// (nothing when empty), and anything convertible to JSON (annotated as compact JSON).
template <typename T>
void annotate_value(PlanFrame& frame, recorder::ParameterKind kind, std::string_view name,
                    const T& value) {
  using V = std::decay_t<T>;
  if constexpr (std::is_same_v<V, Designator>) {
    frame.runtime().record_designator(value, name);
    frame.annotate(kind, name, value.summary());
  } else if constexpr (requires {
                         value.size();
                         { *value.begin() } -> std::convertible_to<const Designator&>;
                       }) {
    for (const Designator& d : value) frame.runtime().record_designator(d, name);
    frame.annotate(kind, name, static_cast<double>(value.size()));
  } else if constexpr (requires {
                         value.has_value();
                         *value;
                       }) {
    if (value.has_value()) annotate_value(frame, kind, name, *value);
  } else if constexpr (PlainParameter<V>) {
    if constexpr (std::is_convertible_v<const V&, std::string_view>) {
      frame.annotate(kind, name, std::string_view(value));
    } else {
      frame.annotate(kind, name, value);
    }
  } else if constexpr (requires { to_parameter(value); }) {
    frame.annotate(kind, name, to_parameter(value));
  } else {
    frame.annotate(kind, name, nlohmann::json(value).dump());
  }
}

/// A plan: a named, recorded function. Declared once, e.g.
///   const Plan<Designator(const Designator&)> fetch_object{"FetchingAnObject", {"object"},
///       [](const Designator& object) { ... }};
/// and called like a function: fetch_object(cup). Each call begins a context of the plan's
/// task type inside the current one, annotates the arguments, runs the body, annotates the
/// result and ends the context (success, or the failure that left it). A PlanFailure leaving
/// the body is recorded (add-failure) in the context that threw it, the plan's clean-up
/// routines run, and the failure propagates to the caller. Needs an active PlanRuntime.
template <typename Signature>
class Plan;

template <typename R, typename... Args>
class Plan<R(Args...)> {
 public:
  using Body = std::function<R(Args...)>;

  Plan(std::string task_type, std::array<std::string_view, sizeof...(Args)> argument_names,
       Body body)
      : task_type_(std::move(task_type)), body_(std::move(body)) {
    for (std::size_t i = 0; i < argument_names.size(); ++i) names_[i] = argument_names[i];
  }

  const std::string& task_type() const { return task_type_; }

  R operator()(Args... args) const {
    PlanFrame frame(PlanRuntime::current(), task_type_);
    annotate_arguments(frame, std::index_sequence_for<Args...>{}, args...);
    try {
      if constexpr (std::is_void_v<R>) {
        body_(std::forward<Args>(args)...);
      } else {
        R result = body_(std::forward<Args>(args)...);
        annotate_value(frame, recorder::ParameterKind::kResult, "result", result);
        return result;
      }
    } catch (const PlanFailure& failure) {
      frame.failure_leaving(failure);
      frame.run_cleanups();
      throw;
    }
  }

 private:
  template <std::size_t... I>
  void annotate_arguments(PlanFrame& frame, std::index_sequence<I...>, const Args&... args) const {
    (annotate_value(frame, recorder::ParameterKind::kArgument, names_[I], args), ...);
  }

  std::string task_type_;
  std::array<std::string, sizeof...(Args)> names_;
  Body body_;
};

}  // namespace autoexp::scenario::plans
