// PlanRuntime, PlanFrame, contextual constraints and the annotation helpers.
#include "scenario/plans/plan.h"

#include <stdexcept>

namespace autoexp::scenario::plans {

namespace {
thread_local PlanRuntime* g_current = nullptr;
}  // namespace

PlanRuntime::PlanRuntime(recorder::Recorder* recorder) : recorder_(recorder) {
  constraints_.emplace_back();
}

PlanRuntime::Activation::Activation(PlanRuntime& runtime) : previous_(g_current) {
  g_current = &runtime;
}

PlanRuntime::Activation::~Activation() { g_current = previous_; }

PlanRuntime& PlanRuntime::current() {
  if (!g_current) throw std::logic_error("a plan was called without an active PlanRuntime");
  return *g_current;
}

PlanRuntime* PlanRuntime::active() { return g_current; }

std::vector<std::string> PlanRuntime::task_stack() const {
  std::vector<std::string> out;
  for (const auto* f : frames_) out.push_back(f->task_type());
  return out;
}

void PlanRuntime::record_designator(const Designator& designator, std::string_view purpose) {
  if (!recorder_) return;
  PlanFrame* f = frame();
  if (!f || !f->context()) return;
  if (designator.recorded_id().value == 0) {
    designator.set_recorded_id(f->context()->add_designator(
        designator.to_json(), purpose,
        designator.kind() == DesignatorKind::kObject     ? "CRAMObjectDesignator"
        : designator.kind() == DesignatorKind::kLocation ? "CRAMLocationDesignator"
                                                         : "CRAMActionDesignator"));
  } else {
    f->context()->use_designator(designator.recorded_id(), purpose);
  }
}

void PlanRuntime::record_equate(const Designator& earlier, const Designator& later) {
  if (!recorder_) return;
  if (earlier.recorded_id().value == 0) record_designator(earlier, "equated");
  if (later.recorded_id().value == 0) record_designator(later, "equated");
  if (earlier.recorded_id().value == 0 || later.recorded_id().value == 0) return;
  recorder_->equate_designators(earlier.recorded_id(), later.recorded_id());
}

// --- PlanFrame ---

PlanFrame* PlanRuntime::plan_frame() const {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    if (!(*it)->handling()) return *it;
  }
  return nullptr;
}

PlanFrame::PlanFrame(PlanRuntime& runtime, std::string task_type, bool handling)
    : runtime_(&runtime), task_type_(std::move(task_type)), handling_(handling) {
  if (runtime.recorder_) context_.emplace(runtime.recorder_->begin_context(task_type_));
  runtime.frames_.push_back(this);
}

PlanFrame::~PlanFrame() {
  // Frames end in LIFO order; the context ends (success or failure) with its scope.
  if (!runtime_->frames_.empty() && runtime_->frames_.back() == this) runtime_->frames_.pop_back();
}

void PlanFrame::annotate(recorder::ParameterKind kind, std::string_view name,
                         recorder::ValueArg value) {
  if (context_) context_->annotate(kind, name, std::move(value));
}

void PlanFrame::failure_leaving(const PlanFailure& failure, bool plan) {
  if (!failure.recorded()) {
    recorder::FailureId id;
    if (context_) {
      std::string message = failure.what();
      if (!failure.details().empty()) message.append(" ").append(failure.details().dump());
      id = context_->add_failure(failure.failure_class(), message);
    } else {
      id.value = -1;  // not recorded anywhere, but known to have been thrown here
    }
    failure.mark_recorded(id, task_type_);
  }
  if (plan) failure.passed(task_type_);
}

void PlanFrame::caught(const PlanFailure& failure) {
  if (context_ && failure.id().value > 0) context_->catch_failure(failure.id());
}

void PlanFrame::rethrown(const PlanFailure& failure) {
  if (context_ && failure.id().value > 0) context_->rethrow_failure(failure.id());
}

std::size_t PlanFrame::add_cleanup(std::string name, std::function<void()> routine) {
  cleanups_.push_back({std::move(name), std::move(routine), true});
  return cleanups_.size() - 1;
}

void PlanFrame::dismiss_cleanup(std::size_t index) {
  if (index < cleanups_.size()) cleanups_[index].active = false;
}

void PlanFrame::run_cleanups() {
  for (auto it = cleanups_.rbegin(); it != cleanups_.rend(); ++it) {
    if (!it->active) continue;
    it->active = false;
    PlanFrame cleanup(*runtime_, "CleaningUp");
    cleanup.annotate(recorder::ParameterKind::kArgument, "routine", it->name);
    try {
      it->routine();
    } catch (const PlanFailure& failure) {
      // A clean-up that fails is recorded and given up; the original failure continues.
      cleanup.failure_leaving(failure);
      cleanup.caught(failure);
      if (cleanup.context_) cleanup.context_->end(false, failure.failure_class());
    }
  }
}

// --- free helpers ---

void rtp(std::string_view name, recorder::ValueArg value) {
  if (PlanFrame* f = PlanRuntime::current().plan_frame()) {
    f->annotate(recorder::ParameterKind::kRtp, name, std::move(value));
  }
}

void note(std::string_view name, recorder::ValueArg value) {
  if (PlanFrame* f = PlanRuntime::current().plan_frame()) {
    f->annotate(recorder::ParameterKind::kAnnotation, name, std::move(value));
  }
}

void CleanupHandle::dismiss() {
  if (frame_) frame_->dismiss_cleanup(index_);
  frame_ = nullptr;
}

CleanupHandle on_abandon(std::string name, std::function<void()> routine) {
  PlanFrame* f = PlanRuntime::current().frame();
  if (!f) throw std::logic_error("on_abandon outside of a plan");
  return CleanupHandle(f, f->add_cleanup(std::move(name), std::move(routine)));
}

const nlohmann::json* context_constraint(std::string_view name) {
  const PlanRuntime* rt = PlanRuntime::active();
  if (!rt) return nullptr;
  const Constraints& c = rt->constraints();
  const auto it = c.find(std::string(name));
  return it == c.end() ? nullptr : &it->second;
}

ConstraintScope::ConstraintScope(const Constraints& constraints)
    : runtime_(&PlanRuntime::current()) {
  Constraints merged = runtime_->constraints_.back();
  for (const auto& [k, v] : constraints) merged[k] = v;
  runtime_->constraints_.push_back(std::move(merged));
}

ConstraintScope::~ConstraintScope() { runtime_->constraints_.pop_back(); }

}  // namespace autoexp::scenario::plans
