// compute_stats: one scan over the task contexts plus one grouped join over the failures;
// format_stats / stats_to_json render the result.
#include "recorder/stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <unordered_map>

#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"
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
std::string histogram_cell(const TaskTypeStats& row) {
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
  return fmt::format("{:.2f} {} {:.2f}", row.min_s, bars, row.max_s);
}

}  // namespace

StatsTable compute_stats(sqlite3* db, std::string_view task_type) {
  internal::require_schema(db);
  StatsTable table;
  {
    Statement count(db, "SELECT count(*) FROM em_episodes");
    count.step();
    table.episodes = count.column_int64(0);
  }

  // Occurrences and durations per task type, in one scan.
  struct Accumulator {
    std::int64_t occurrences = 0;
    std::vector<double> durations;
  };
  std::unordered_map<std::string, Accumulator> by_type;
  {
    Statement scan(db, task_type.empty() ? "SELECT task_type, end_sim - start_sim FROM em_contexts"
                                         : "SELECT task_type, end_sim - start_sim FROM em_contexts "
                                           "WHERE task_type = ?");
    if (!task_type.empty()) scan.bind(1, task_type);
    std::string last_type;
    Accumulator* acc = nullptr;
    while (scan.step()) {
      // Consecutive rows mostly share a type only by chance; compare before hashing.
      const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(scan.get(), 0));
      const auto size = static_cast<std::size_t>(sqlite3_column_bytes(scan.get(), 0));
      const std::string_view type(text ? text : "", size);
      if (!acc || type != last_type) {
        last_type.assign(type);
        acc = &by_type[last_type];
      }
      ++acc->occurrences;
      if (!scan.column_is_null(1)) acc->durations.push_back(scan.column_double(1));
      ++table.contexts;
    }
  }

  // Failures thrown in contexts of each type, by class.
  std::unordered_map<std::string, std::map<std::string, std::int64_t>> failures;
  std::set<std::string> classes;
  {
    Statement join(db, std::string("SELECT c.task_type, f.failure_class, count(*) FROM "
                                   "em_failures f JOIN em_contexts c ON c.episode_id = "
                                   "f.episode_id AND c.id = f.context_id") +
                           (task_type.empty() ? "" : " WHERE c.task_type = ?") +
                           " GROUP BY c.task_type, f.failure_class");
    if (!task_type.empty()) join.bind(1, task_type);
    while (join.step()) {
      failures[join.column_text(0)][join.column_text(1)] = join.column_int64(2);
      classes.insert(join.column_text(1));
    }
  }

  // Rows in task-type order.
  for (auto& [type, acc] : by_type) {
    TaskTypeStats row;
    row.task_type = type;
    row.occurrences = acc.occurrences;
    fill_histogram(row, acc.durations);
    if (auto it = failures.find(type); it != failures.end()) row.failures = it->second;
    table.rows.push_back(std::move(row));
  }
  std::sort(
      table.rows.begin(), table.rows.end(),
      [](const TaskTypeStats& a, const TaskTypeStats& b) { return a.task_type < b.task_type; });
  table.failure_classes.assign(classes.begin(), classes.end());
  return table;
}

std::string format_stats(const StatsTable& table) {
  // Header and cells first, then column widths.
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header = {"Task", "Occurrences", "Time histogram (s)"};
  for (const auto& c : table.failure_classes) header.push_back(internal::printable(c));
  cells.push_back(header);
  for (const auto& row : table.rows) {
    std::vector<std::string> line = {internal::printable(row.task_type),
                                     std::to_string(row.occurrences), histogram_cell(row)};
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
