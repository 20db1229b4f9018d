// Matching of worker output lines against checklist items and quit hooks.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// True when `line` matches `item` under its match mode (bytes compared exactly).
bool matches(const MatchItem& item, std::string_view line);

/// The progress of one worker's checklist: items tick in any order, each once.
class ChecklistTracker {
 public:
  explicit ChecklistTracker(const std::vector<MatchItem>& items);
  /// Ticks every not-yet-seen item that `line` matches; returns the names ticked now.
  std::vector<std::string> feed(std::string_view line, double seconds_since_start);
  bool complete() const { return remaining_ == 0; }
  /// Names of the items not seen yet, in description order.
  std::vector<std::string> missing() const;
  /// (name, seconds after start) of every ticked item, in description order.
  std::vector<std::pair<std::string, double>> ticked() const;

 private:
  const std::vector<MatchItem>& items_;
  std::vector<std::optional<double>> seen_at_;
  std::size_t remaining_;
};

/// The first quit hook that `line` matches, or nullptr.
const MatchItem* first_quithook(const std::vector<MatchItem>& hooks, std::string_view line);

}  // namespace autoexp::experimenter
