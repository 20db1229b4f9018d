// The thesis's Table 7.2 for any archive: per task type, occurrences, the 10-step time
// histogram of Equation 7.1 (min, bars, max) and failure counts per failure class.
#pragma once

#include <sqlite3.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace autoexp::recorder {

/// One row of Table 7.2.
struct TaskTypeStats {
  std::string task_type;
  std::int64_t occurrences = 0;  // contexts of this type
  std::int64_t finished = 0;     // of those, contexts that ended (have a duration)
  double min_s = 0;              // shortest duration, simulated seconds
  double max_s = 0;              // longest duration
  /// Fraction of finished contexts in each bar i: i*step <= d - min < (i+1)*step with
  /// step = (max - min)/10 (Equation 7.1); the maximum itself counts in the last bar, and
  /// all in bar 0 when max == min. Sums to 1 when finished > 0.
  std::array<double, 10> histogram{};
  /// Failures thrown in contexts of this type, by failure class.
  std::map<std::string, std::int64_t> failures;
};

/// Table 7.2 of an archive.
struct StatsTable {
  std::int64_t episodes = 0;                 // memories in the archive
  std::int64_t contexts = 0;                 // contexts counted (all types, or the one asked)
  std::vector<std::string> failure_classes;  // every class in `rows`, sorted
  std::vector<TaskTypeStats> rows;           // by task type
};

/// Computes the table over every memory in `db` (complete or not); only `task_type` when
/// it is not empty. Throws RecorderError when `db` has no EM tables.
StatsTable compute_stats(sqlite3* db, std::string_view task_type = {});

/// The table as aligned text: task, occurrences, "min ▁▃█… max", one column per failure
/// class.
std::string format_stats(const StatsTable& table);

/// The table as JSON: {"episodes", "contexts", "failure_classes", "tasks": [{"task",
/// "occurrences", "finished", "min_s", "max_s", "histogram": [10 fractions],
/// "failures": {class: count}}]}.
nlohmann::json stats_to_json(const StatsTable& table);

}  // namespace autoexp::recorder
