// Failure handling in plans (thesis 4.2.2 with-failure-handling, 6.1.1 with-retry-counters /
// do-retry, 6.1.2 the global failure taxonomy, 4.6 escalation): with_failure_handling runs a
// body in a recorded "WithFailureHandling" context and catches the failure classes its
// handlers name. Each caught failure is matched in the failure taxonomy; a strategy mapped
// there (at the node or a parent) picks the handler of that name, otherwise the first handler
// for the failure's class decides. A handler retries the body or escalates the failure to
// the enclosing plan (recorded as rethrown).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "scenario/plans/plan.h"

namespace autoexp::scenario::plans {

/// What a handler decided.
enum class Recovery {
  kRetry,     ///< run the body again (after the handler changed something)
  kEscalate,  ///< give up here: the failure propagates to the enclosing plan
  kGiveUp,    ///< the failure is handled by giving up the body: with_failure_handling returns
              ///< a value-initialised result (nothing for void), the plan goes on
};

/// A retry counter (with-retry-counters): allows `retries` retries.
class RetryCounter {
 public:
  explicit RetryCounter(int retries) : remaining_(retries) {}
  /// do-retry: kRetry while retries remain (counting one down), else kEscalate.
  Recovery do_retry() {
    if (remaining_ <= 0) return Recovery::kEscalate;
    --remaining_;
    ++used_;
    return Recovery::kRetry;
  }
  int remaining() const { return remaining_; }
  int used() const { return used_; }

 private:
  int remaining_;
  int used_ = 0;
};

/// A handler for failures of class F (and its subclasses) named `strategy`.
template <typename F>
struct Handler {
  std::string strategy;
  std::function<Recovery(const F&)> handle;
};

/// Builds a handler: on<ManipulationFailure>("next-grasp", [&](const auto& f) { ... }).
template <typename F, typename Fn>
Handler<F> on(std::string strategy, Fn&& handle) {
  return Handler<F>{std::move(strategy),
                    std::function<Recovery(const F&)>(std::forward<Fn>(handle))};
}

namespace internal {

/// Bookkeeping of one with_failure_handling construct (recording, taxonomy).
class HandlingScope {
 public:
  HandlingScope();
  /// Left by a failure (escalated or unhandled): every strategy tried here changed nothing
  /// for the enclosing plan, counted in the taxonomy.
  ~HandlingScope();
  HandlingScope(const HandlingScope&) = delete;
  HandlingScope& operator=(const HandlingScope&) = delete;
  PlanFrame& frame() { return frame_; }
  /// Records the catch, matches the taxonomy and returns the taxonomy's strategy, if any.
  std::optional<std::string> caught(const PlanFailure& failure);
  /// Notes which strategy handles the failure now (a try is counted per taxonomy node once
  /// its handler retries or gives up, not when it escalates).
  void handling(const PlanFailure& failure, const std::string& strategy);
  /// The failure escalates: recorded as rethrown.
  void escalate(const PlanFailure& failure);
  /// The handler decided to retry the body.
  void retrying();
  /// The handler gave the body up (the failure stays caught).
  void gave_up();
  /// The body succeeded: a pending strategy recovered.
  void succeeded();

 private:
  std::string owner_;  // task type of the enclosing plan
  PlanFrame frame_;
  int attempts_ = 1;
  int pending_node_ = -1;
  std::string pending_strategy_;
  std::vector<std::pair<int, std::string>> tried_;  // (node, strategy) of every try here
  bool settled_ = false;                            // succeeded or gave up

  void acted();  // the pending strategy's handler retried or gave up: a try
};

template <typename F>
bool handles(const Handler<F>&, const PlanFailure& failure) {
  if constexpr (std::is_same_v<F, PlanFailure>) {
    return true;
  } else {
    return dynamic_cast<const F*>(&failure) != nullptr;
  }
}

template <typename F>
Recovery call(const Handler<F>& h, const PlanFailure& failure) {
  return h.handle(dynamic_cast<const F&>(failure));
}

}  // namespace internal

/// Runs `body` (returning T or void) and handles failures with `handlers` (Handler<F>...).
/// Failures no handler matches propagate unchanged. Returns the body's result.
template <typename Body, typename... Fs>
decltype(auto) with_failure_handling(Body&& body, Handler<Fs>... handlers) {
  internal::HandlingScope scope;
  const auto table = std::make_tuple(std::move(handlers)...);
  for (;;) {
    try {
      if constexpr (std::is_void_v<decltype(body())>) {
        body();
        scope.succeeded();
        return;
      } else {
        auto result = body();
        scope.succeeded();
        return result;
      }
    } catch (const PlanFailure& failure) {
      bool matched = false;
      std::apply(
          [&](const auto&... h) { ((matched = matched || internal::handles(h, failure)), ...); },
          table);
      if (!matched) {
        scope.frame().failure_leaving(failure, false);
        throw;
      }
      const std::optional<std::string> mapped = scope.caught(failure);
      // The taxonomy's strategy when one of our handlers carries it (or "escalate"), else
      // the first handler for this class.
      std::optional<Recovery> decision;
      if (mapped && *mapped == "escalate") decision = Recovery::kEscalate;
      if (mapped && !decision) {
        std::apply(
            [&](const auto&... h) {
              (((!decision && h.strategy == *mapped && internal::handles(h, failure))
                    ? (scope.handling(failure, h.strategy), decision = internal::call(h, failure),
                       0)
                    : 0),
               ...);
            },
            table);
      }
      if (!decision) {
        std::apply(
            [&](const auto&... h) {
              (((!decision && internal::handles(h, failure))
                    ? (scope.handling(failure, h.strategy), decision = internal::call(h, failure),
                       0)
                    : 0),
               ...);
            },
            table);
      }
      if (*decision == Recovery::kEscalate) {
        scope.escalate(failure);
        throw;
      }
      if (*decision == Recovery::kGiveUp) {
        scope.gave_up();
        using Result = decltype(body());
        if constexpr (std::is_void_v<Result>) {
          return;
        } else if constexpr (std::is_default_constructible_v<Result>) {
          return Result{};
        } else {
          throw std::logic_error("a handler gave up a body whose result has no default value");
        }
      }
      scope.retrying();
    }
  }
}

}  // namespace autoexp::scenario::plans
