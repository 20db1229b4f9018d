// Checklist and quit-hook matching.
#include "experimenter/line_matcher.h"

namespace autoexp::experimenter {

bool matches(const MatchItem& item, std::string_view line) {
  switch (item.mode) {
    case MatchMode::kMatch:
      return line == item.pattern;
    case MatchMode::kContains:
      return line.find(item.pattern) != std::string_view::npos;
    case MatchMode::kBeginsWith:
      return line.substr(0, item.pattern.size()) == item.pattern;
  }
  return false;
}

ChecklistTracker::ChecklistTracker(const std::vector<MatchItem>& items)
    : items_(items), seen_at_(items.size()), remaining_(items.size()) {}

std::vector<std::string> ChecklistTracker::feed(std::string_view line, double seconds_since_start) {
  std::vector<std::string> ticked_now;
  if (remaining_ == 0) return ticked_now;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (seen_at_[i] || !matches(items_[i], line)) continue;
    seen_at_[i] = seconds_since_start;
    --remaining_;
    ticked_now.push_back(items_[i].name);
  }
  return ticked_now;
}

std::vector<std::string> ChecklistTracker::missing() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (!seen_at_[i]) names.push_back(items_[i].name);
  return names;
}

std::vector<std::pair<std::string, double>> ChecklistTracker::ticked() const {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (seen_at_[i]) out.emplace_back(items_[i].name, *seen_at_[i]);
  return out;
}

const MatchItem* first_quithook(const std::vector<MatchItem>& hooks, std::string_view line) {
  for (const auto& hook : hooks)
    if (matches(hook, line)) return &hook;
  return nullptr;
}

}  // namespace autoexp::experimenter
