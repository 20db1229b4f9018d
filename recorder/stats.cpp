// compute_stats: one scan over the task contexts plus one grouped join over the failures;
// format_stats / stats_to_json render the result.
#include "recorder/stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"
#include "recorder/internal/summary.h"
#include "recorder/internal/text.h"

namespace autoexp::recorder {

namespace {

using internal::Statement;

void fill_histogram(TaskTypeStats& row, const std::vector<double>& durations) {
  row.finished = static_cast<std::int64_t>(durations.size());
  if (durations.empty()) return;
  const auto [lo, hi] = std::minmax_element(durations.begin(), durations.end());
  row.min_s = *lo;
  row.max_s = *hi;
  const double step = (row.max_s - row.min_s) / 10.0;
  std::array<std::int64_t, 10> counts{};
  for (const double d : durations) {
    int bar = 0;
    if (step > 0) bar = std::clamp(static_cast<int>((d - row.min_s) / step), 0, 9);
    ++counts[static_cast<std::size_t>(bar)];
  }
  for (std::size_t i = 0; i < 10; ++i) {
    row.histogram[i] = static_cast<double>(counts[i]) / static_cast<double>(durations.size());
  }
}

// Display width of UTF-8 text (code points; block elements are one column wide).
std::size_t display_width(const std::string& text) {
  std::size_t width = 0;
  for (const unsigned char c : text) width += (c & 0xC0) != 0x80;
  return width;
}

std::string pad_right(const std::string& text, std::size_t width) {
  const auto w = display_width(text);
  return w >= width ? text : text + std::string(width - w, ' ');
}

std::string pad_left(const std::string& text, std::size_t width) {
  const auto w = display_width(text);
  return w >= width ? text : std::string(width - w, ' ') + text;
}

// "min ▁▃█▂    ▁ max": each bar scaled to the highest bar, blank for an empty bar.
std::string_view column_view(const Statement& stmt, int column) {
  const auto* data = static_cast<const char*>(sqlite3_column_blob(stmt.get(), column));
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt.get(), column));
  return data ? std::string_view(data, size) : std::string_view();
}

// `min_width` and `max_width`: columns for the two numbers, so that bars line up.
std::string histogram_cell(const TaskTypeStats& row, std::size_t min_width, std::size_t max_width) {
  if (row.finished == 0) return "-";
  static const char* const kBlocks[] = {"▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  const double top = *std::max_element(row.histogram.begin(), row.histogram.end());
  std::string bars;
  for (const double h : row.histogram) {
    if (h <= 0) {
      bars += ' ';
    } else {
      const int level = std::clamp(static_cast<int>(h / top * 8.0 + 0.5) - 1, 0, 7);
      bars += kBlocks[level];
    }
  }
  return fmt::format("{:>{}.2f} {} {:>{}.2f}", row.min_s, min_width, bars, row.max_s, max_width);
}

}  // namespace

StatsTable compute_stats(sqlite3* db, std::string_view task_type) {
  internal::ReadTransaction transaction(db);
  const int version = internal::require_schema(db);
  StatsTable table;
  {
    Statement count(db, "SELECT count(*) FROM em_episodes");
    count.step();
    table.episodes = count.column_int64(0);
  }

  // Occurrences, durations and failures per task type: from the summary rows of the
  // memories that have them, from the task tree of the others.
  struct Accumulator {
    std::int64_t occurrences = 0;
    std::vector<double> durations;
    std::map<std::string, std::int64_t> failures;
  };
  std::map<std::string, Accumulator> by_type;
  if (version >= 2) {
    Statement summary(db, task_type.empty()
                              ? "SELECT task_type, occurrences, durations, failures FROM "
                                "em_task_summary"
                              : "SELECT task_type, occurrences, durations, failures FROM "
                                "em_task_summary WHERE task_type = ?");
    if (!task_type.empty()) summary.bind(1, task_type);
    std::string last_type;
    Accumulator* acc = nullptr;
    while (summary.step()) {
      const auto type = column_view(summary, 0);
      if (!acc || type != last_type) {
        last_type.assign(type);
        acc = &by_type[last_type];
      }
      acc->occurrences += summary.column_int64(1);
      table.contexts += summary.column_int64(1);
      internal::decode_doubles(column_view(summary, 2), acc->durations);
      internal::decode_failure_counts(column_view(summary, 3), acc->failures);
    }
  }
  {
    std::vector<std::int64_t> unsummarized;
    Statement list(db, version >= 2 ? "SELECT id FROM em_episodes WHERE summarized = 0 ORDER BY id"
                                    : "SELECT id FROM em_episodes ORDER BY id");
    while (list.step()) unsummarized.push_back(list.column_int64(0));
    Statement scan(db, std::string("SELECT task_type, end_sim - start_sim FROM em_contexts "
                                   "WHERE episode_id = ?1") +
                           (task_type.empty() ? "" : " AND task_type = ?2"));
    Statement failures(db, std::string("SELECT c.task_type, f.failure_class, count(*) FROM "
                                       "em_failures f JOIN em_contexts c ON c.episode_id = "
                                       "f.episode_id AND c.id = f.context_id WHERE "
                                       "f.episode_id = ?1") +
                               (task_type.empty() ? "" : " AND c.task_type = ?2") +
                               " GROUP BY c.task_type, f.failure_class");
    for (const auto episode : unsummarized) {
      scan.bind(1, episode);
      if (!task_type.empty()) scan.bind(2, task_type);
      while (scan.step()) {
        Accumulator& acc = by_type[scan.column_text(0)];
        ++acc.occurrences;
        ++table.contexts;
        if (!scan.column_is_null(1)) acc.durations.push_back(scan.column_double(1));
      }
      scan.reset();
      failures.bind(1, episode);
      if (!task_type.empty()) failures.bind(2, task_type);
      while (failures.step()) {
        by_type[failures.column_text(0)].failures[failures.column_text(1)] +=
            failures.column_int64(2);
      }
      failures.reset();
    }
  }

  // Rows in task-type order (the map's).
  std::set<std::string> classes;
  for (auto& [type, acc] : by_type) {
    TaskTypeStats row;
    row.task_type = type;
    row.occurrences = acc.occurrences;
    fill_histogram(row, acc.durations);
    row.failures = std::move(acc.failures);
    for (const auto& [cls, count] : row.failures) classes.insert(cls);
    table.rows.push_back(std::move(row));
  }
  table.failure_classes.assign(classes.begin(), classes.end());
  return table;
}

std::string format_stats(const StatsTable& table) {
  // Header and cells first, then column widths.
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header = {"Task", "Occurrences", "Time histogram (s)"};
  for (const auto& c : table.failure_classes) header.push_back(internal::printable(c));
  cells.push_back(header);
  std::size_t min_width = 0, max_width = 0;
  for (const auto& row : table.rows) {
    min_width = std::max(min_width, fmt::format("{:.2f}", row.min_s).size());
    max_width = std::max(max_width, fmt::format("{:.2f}", row.max_s).size());
  }
  for (const auto& row : table.rows) {
    std::vector<std::string> line = {internal::printable(row.task_type),
                                     std::to_string(row.occurrences),
                                     histogram_cell(row, min_width, max_width)};
    for (const auto& c : table.failure_classes) {
      const auto it = row.failures.find(c);
      line.push_back(std::to_string(it == row.failures.end() ? 0 : it->second));
    }
    cells.push_back(std::move(line));
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : cells) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      widths[i] = std::max(widths[i], display_width(line[i]));
    }
  }
  std::string out = fmt::format("{} episodes, {} task contexts\n", table.episodes, table.contexts);
  for (const auto& line : cells) {
    std::string text;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i > 0) text += "  ";
      // Task and histogram read left to right; counts align right.
      text += (i == 0 || i == 2) ? pad_right(line[i], widths[i]) : pad_left(line[i], widths[i]);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  }
  return out;
}

nlohmann::json stats_to_json(const StatsTable& table) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& row : table.rows) {
    nlohmann::json failures = nlohmann::json::object();
    for (const auto& [cls, count] : row.failures) failures[cls] = count;
    tasks.push_back({{"task", row.task_type},
                     {"occurrences", row.occurrences},
                     {"finished", row.finished},
                     {"min_s", row.min_s},
                     {"max_s", row.max_s},
                     {"histogram", row.histogram},
                     {"failures", failures}});
  }
  return {{"episodes", table.episodes},
          {"contexts", table.contexts},
          {"failure_classes", table.failure_classes},
          {"tasks", tasks}};
}

}  // namespace autoexp::recorder
