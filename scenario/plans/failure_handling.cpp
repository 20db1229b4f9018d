// HandlingScope: the recorded WithFailureHandling context and its taxonomy bookkeeping.
#include "scenario/plans/failure_handling.h"

namespace autoexp::scenario::plans::internal {

namespace {
std::string owner_task() {
  const PlanFrame* f = PlanRuntime::current().plan_frame();
  return f ? f->task_type() : std::string("TopLevel");
}
}  // namespace

HandlingScope::HandlingScope()
    : owner_(owner_task()), frame_(PlanRuntime::current(), "WithFailureHandling", true) {}

HandlingScope::~HandlingScope() {
  if (settled_) return;
  FailureTaxonomy& taxonomy = frame_.runtime().taxonomy();
  for (const auto& [node, strategy] : tried_) taxonomy.record_escalation(node, strategy);
}

std::optional<std::string> HandlingScope::caught(const PlanFailure& failure) {
  frame_.failure_leaving(failure, false);
  frame_.caught(failure);
  FailureTaxonomy& taxonomy = frame_.runtime().taxonomy();
  const std::string failed = failure.via().empty() ? owner_ : failure.via();
  const int node = taxonomy.observe(owner_, failed, failure.failure_class(), failure.details());
  // The retry after the last strategy failed the same way: that strategy repeated the failure.
  if (node == pending_node_ && !pending_strategy_.empty())
    taxonomy.record_repeat(node, pending_strategy_);
  pending_node_ = node;
  pending_strategy_.clear();
  frame_.annotate(recorder::ParameterKind::kAnnotation, "taxonomy-node", pending_node_);
  std::optional<std::string> mapped = taxonomy.strategy_for(pending_node_);
  if (mapped) frame_.annotate(recorder::ParameterKind::kAnnotation, "taxonomy-strategy", *mapped);
  return mapped;
}

void HandlingScope::handling(const PlanFailure& failure, const std::string& strategy) {
  (void)failure;
  pending_strategy_ = strategy;
  frame_.annotate(recorder::ParameterKind::kAnnotation, "strategy", strategy);
}

// A strategy counts as tried when its handler acted (retried or gave the body up), not when
// it declined because it had nothing left (the last place searched, the retries used up):
// a decline changes nothing, and counting it made the strategy look hopeless where it was
// merely exhausted (next-location at the last place of every search).
void HandlingScope::acted() {
  if (pending_strategy_.empty()) return;
  frame_.runtime().taxonomy().record_try(pending_node_, pending_strategy_);
  tried_.emplace_back(pending_node_, pending_strategy_);
}

void HandlingScope::escalate(const PlanFailure& failure) {
  pending_node_ = -1;
  pending_strategy_.clear();
  frame_.rethrown(failure);
  frame_.annotate(recorder::ParameterKind::kAnnotation, "attempts", attempts_);
}

void HandlingScope::retrying() {
  ++attempts_;
  acted();
}

void HandlingScope::gave_up() {
  acted();
  settled_ = true;
  pending_node_ = -1;
  frame_.annotate(recorder::ParameterKind::kAnnotation, "gave-up", true);
  frame_.annotate(recorder::ParameterKind::kAnnotation, "attempts", attempts_);
}

void HandlingScope::succeeded() {
  if (pending_node_ >= 0 && !pending_strategy_.empty()) {
    frame_.runtime().taxonomy().record_recovery(pending_node_, pending_strategy_);
  }
  settled_ = true;
  pending_node_ = -1;
  frame_.annotate(recorder::ParameterKind::kAnnotation, "attempts", attempts_);
}

}  // namespace autoexp::scenario::plans::internal
