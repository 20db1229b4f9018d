// Listing, finding and checking episodic memories in the EM tables (loading and storing
// are in episode_load.cpp and episode_store.cpp).
#include "recorder/episode_data.h"

#include <fmt/format.h>

#include <set>

#include "recorder/error.h"
#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {

using internal::Statement;

std::vector<EpisodeSummary> list_episodes(sqlite3* db) {
  internal::require_schema(db);
  Statement stmt(db,
                 "SELECT id, source_key, origin, complete, outcome, start_sim, end_sim, "
                 "task_count, failure_count FROM em_episodes ORDER BY id");
  std::vector<EpisodeSummary> out;
  while (stmt.step()) {
    EpisodeSummary s;
    s.id = stmt.column_int64(0);
    s.source_key = stmt.column_text(1);
    s.origin = stmt.column_text(2);
    s.complete = stmt.column_int64(3) != 0;
    s.outcome = stmt.column_text(4);
    s.start_sim = stmt.column_optional_double(5);
    s.end_sim = stmt.column_optional_double(6);
    s.task_count = stmt.column_int64(7);
    s.failure_count = stmt.column_int64(8);
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<std::int64_t> find_episode(sqlite3* db, const std::string& source_key) {
  Statement stmt(db, "SELECT id FROM em_episodes WHERE source_key = ?");
  stmt.bind(1, std::string_view(source_key));
  if (!stmt.step()) return std::nullopt;
  return stmt.column_int64(0);
}

void validate_episode(const EpisodeData& data, const std::string& file) {
  const auto fail = [&file](const std::string& what) { throw RecorderError(file, what); };
  const auto n = static_cast<std::int64_t>(data.contexts.size());
  const auto has_context = [n](std::int64_t id) { return id >= 1 && id <= n; };

  // Contexts: ids 1..n, parents earlier, sibling indices dense per parent.
  std::vector<std::int64_t> child_count(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t i = 0; i < n; ++i) {
    const auto& c = data.contexts[static_cast<std::size_t>(i)];
    if (c.id != i + 1)
      fail(fmt::format("em_contexts: expected context id {}, found {}", i + 1, c.id));
    if (c.parent_id < 0 || c.parent_id >= c.id) {
      fail(fmt::format("em_contexts id {}: parent {} did not begin before it", c.id, c.parent_id));
    }
    auto& count = child_count[static_cast<std::size_t>(c.parent_id)];
    if (c.sibling_index != count) {
      fail(fmt::format("em_contexts id {}: sibling_index {}, expected {}", c.id, c.sibling_index,
                       count));
    }
    ++count;
    if (c.task_type.empty()) fail(fmt::format("em_contexts id {}: empty task_type", c.id));
    if (c.success.has_value() != c.end_sim.has_value()) {
      fail(fmt::format("em_contexts id {}: success and end_sim must both be set or unset", c.id));
    }
  }

  // References from the other tables.
  for (const auto& p : data.parameters) {
    if (!has_context(p.context_id)) {
      fail(fmt::format("em_parameters seq {}: no context {}", p.seq, p.context_id));
    }
  }
  std::set<std::int64_t> designator_ids;
  for (const auto& d : data.designators) designator_ids.insert(d.id);
  for (const auto& u : data.designator_uses) {
    if (!has_context(u.context_id) || !designator_ids.count(u.designator_id)) {
      fail(fmt::format("em_designator_uses seq {}: no context {} or designator {}", u.seq,
                       u.context_id, u.designator_id));
    }
  }
  for (const auto& l : data.designator_links) {
    if (!designator_ids.count(l.earlier_id) || !designator_ids.count(l.later_id)) {
      fail(fmt::format("em_designator_links {}->{}: no such designator", l.earlier_id, l.later_id));
    }
  }
  std::set<std::int64_t> failure_ids;
  for (const auto& f : data.failures) {
    if (!has_context(f.context_id)) {
      fail(fmt::format("em_failures id {}: no context {}", f.id, f.context_id));
    }
    failure_ids.insert(f.id);
  }
  for (const auto& h : data.failure_handling) {
    if (!has_context(h.context_id) || !failure_ids.count(h.failure_id)) {
      fail(fmt::format("em_failure_handling seq {}: no context {} or failure {}", h.seq,
                       h.context_id, h.failure_id));
    }
  }
  for (const auto& o : data.objects) {
    if (!has_context(o.context_id)) {
      fail(fmt::format("em_objects seq {}: no context {}", o.seq, o.context_id));
    }
  }
  for (const auto& i : data.images) {
    if (!has_context(i.context_id)) {
      fail(fmt::format("em_images seq {}: no context {}", i.seq, i.context_id));
    }
  }
}

}  // namespace autoexp::recorder
