// em_task_summary: durations and failure counts per memory and task type.
#include "recorder/internal/summary.h"

#include <bit>
#include <map>

#include "recorder/internal/sqlite.h"

namespace autoexp::recorder::internal {

std::string encode_doubles(const std::vector<double>& values) {
  std::string out(values.size() * 8, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(values[i]);
    for (int b = 0; b < 8; ++b)
      out[i * 8 + static_cast<std::size_t>(b)] = static_cast<char>((bits >> (8 * b)) & 0xFF);
  }
  return out;
}

void decode_doubles(std::string_view bytes, std::vector<double>& out) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t i = 0; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t bits = 0;
    for (int b = 7; b >= 0; --b) bits = (bits << 8) | p[i + static_cast<std::size_t>(b)];
    out.push_back(std::bit_cast<double>(bits));
  }
}

namespace {

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int b = 0; b < bytes; ++b) out += static_cast<char>((v >> (8 * b)) & 0xFF);
}

std::uint64_t get_le(std::string_view bytes, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int b = n - 1; b >= 0; --b) {
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(b)]);
  }
  return v;
}

}  // namespace

std::string encode_failure_counts(const std::map<std::string, std::int64_t>& counts) {
  std::string out;
  for (const auto& [cls, count] : counts) {
    put_le(out, cls.size(), 4);
    out += cls;
    put_le(out, static_cast<std::uint64_t>(count), 8);
  }
  return out;
}

void decode_failure_counts(std::string_view bytes, std::map<std::string, std::int64_t>& out) {
  std::size_t at = 0;
  while (at + 4 <= bytes.size()) {
    const auto length = static_cast<std::size_t>(get_le(bytes, at, 4));
    at += 4;
    if (at + length + 8 > bytes.size()) return;  // truncated: ignore the rest
    const std::string cls(bytes.substr(at, length));
    at += length;
    out[cls] += static_cast<std::int64_t>(get_le(bytes, at, 8));
    at += 8;
  }
}

Summary summarize(const EpisodeData& data) {
  Summary rows;
  for (const auto& c : data.contexts) {
    TaskSummary& row = rows[c.task_type];
    ++row.occurrences;
    if (c.end_sim) row.durations.push_back(*c.end_sim - c.start_sim);
  }
  for (const auto& f : data.failures) {
    const auto& type = data.contexts[static_cast<std::size_t>(f.context_id - 1)].task_type;
    ++rows[type].failures[f.failure_class];
  }
  return rows;
}

void store_summary(sqlite3* db, std::int64_t episode_id, const Summary& summary) {
  Statement insert(db,
                   "INSERT INTO em_task_summary (episode_id, task_type, occurrences, durations, "
                   "failures) VALUES (?,?,?,?,?)");
  for (const auto& [type, row] : summary) {
    const std::string durations = encode_doubles(row.durations);
    const std::string failures = encode_failure_counts(row.failures);
    insert.bind(1, episode_id).bind_static(2, type).bind(3, row.occurrences);
    if (sqlite3_bind_blob64(insert.get(), 4, durations.data(), durations.size(), SQLITE_STATIC) !=
            SQLITE_OK ||
        sqlite3_bind_blob64(insert.get(), 5, failures.data(), failures.size(), SQLITE_STATIC) !=
            SQLITE_OK) {
      throw_sqlite_error(db, "bind");
    }
    insert.run();
  }
  Statement mark(db, "UPDATE em_episodes SET summarized = 1 WHERE id = ?");
  mark.bind(1, episode_id).run();
}

}  // namespace autoexp::recorder::internal
