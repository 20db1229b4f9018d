// PlanFailure: class names, keywords and the shared recording state.
#include "scenario/plans/failures.h"

#include <cctype>

namespace autoexp::scenario::plans {

std::string_view to_string(FailureCategory category) {
  switch (category) {
    case FailureCategory::kOutcomeDiffers:
      return "outcome-differs";
    case FailureCategory::kPlannedUncertainty:
      return "planned-uncertainty";
    case FailureCategory::kComponentFailed:
      return "component-failed";
    case FailureCategory::kPreconditionViolated:
      return "precondition-violated";
  }
  return "unknown";
}

PlanFailure::PlanFailure(std::string failure_class, FailureCategory category,
                         const std::string& message, nlohmann::json details)
    : std::runtime_error(message),
      failure_class_(std::move(failure_class)),
      category_(category),
      details_(details.is_object() ? std::move(details) : nlohmann::json::object()),
      state_(std::make_shared<State>()) {}

std::string PlanFailure::keyword() const {
  std::string out;
  for (std::size_t i = 0; i < failure_class_.size(); ++i) {
    const char c = failure_class_[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '-';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

void PlanFailure::set_detail(const std::string& key, nlohmann::json value) {
  details_[key] = std::move(value);
}

void PlanFailure::mark_recorded(recorder::FailureId id, std::string thrown_in) const {
  state_->id = id;
  state_->thrown_in = std::move(thrown_in);
}

}  // namespace autoexp::scenario::plans
