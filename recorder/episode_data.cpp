// Reading, checking and writing whole episodic memories (EpisodeData) in the EM tables.
#include "recorder/episode_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "recorder/error.h"
#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"
#include "recorder/internal/summary.h"

namespace autoexp::recorder {

namespace {

using internal::Statement;

const char* action_name(FailureAction action) {
  return action == FailureAction::kCaught ? "caught" : "rethrown";
}

void bind_value(Statement& stmt, int index, const Value& value) {
  switch (value.index()) {
    case 0:
      stmt.bind(index, std::get<double>(value));
      break;
    case 1:
      stmt.bind_static(index, std::get<std::string>(value));
      break;
    case 2:
      stmt.bind(index, std::get<bool>(value) ? 1 : 0);
      break;
    default:
      stmt.bind(index, std::string_view(pose_to_json(std::get<Pose>(value))));
      break;
  }
}

// Reads the value column `column` of type name `type`; throws with `where` on mismatch.
Value read_value(const Statement& stmt, int column, const std::string& type, sqlite3* db,
                 const std::string& where) {
  const int sql_type = stmt.column_type(column);
  if (type == "number" && (sql_type == SQLITE_FLOAT || sql_type == SQLITE_INTEGER)) {
    return stmt.column_double(column);
  }
  if (type == "bool" && sql_type == SQLITE_INTEGER) return stmt.column_int64(column) != 0;
  if (type == "nominal" && sql_type == SQLITE_TEXT) return stmt.column_text(column);
  if (type == "pose" && sql_type == SQLITE_TEXT) {
    if (auto pose = pose_from_json(stmt.column_text(column))) return *pose;
  }
  throw RecorderError(internal::database_name(db),
                      fmt::format("{}: value does not fit value_type '{}'", where, type));
}

std::optional<bool> optional_bool(const Statement& stmt, int column) {
  if (stmt.column_is_null(column)) return std::nullopt;
  return stmt.column_int64(column) != 0;
}

double wall_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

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

EpisodeData load_episode(sqlite3* db, std::int64_t episode_id) {
  internal::ReadTransaction transaction(db);
  internal::require_schema(db);
  EpisodeData data;

  // The episode row.
  {
    Statement stmt(db,
                   "SELECT source_key, origin, complete, outcome, individual, start_sim, "
                   "end_sim, start_wall, end_wall FROM em_episodes WHERE id = ?");
    stmt.bind(1, episode_id);
    if (!stmt.step()) {
      throw RecorderError(internal::database_name(db),
                          fmt::format("has no episode {}", episode_id));
    }
    data.source_key = stmt.column_text(0);
    data.origin = stmt.column_text(1);
    data.complete = stmt.column_int64(2) != 0;
    data.outcome = stmt.column_text(3);
    data.individual = stmt.column_text(4);
    data.start_sim = stmt.column_optional_double(5);
    data.end_sim = stmt.column_optional_double(6);
    data.start_wall = stmt.column_optional_double(7);
    data.end_wall = stmt.column_optional_double(8);
  }

  // Metadata.
  {
    Statement stmt(db, "SELECT key, value FROM em_metadata WHERE episode_id = ? ORDER BY key");
    stmt.bind(1, episode_id);
    while (stmt.step()) data.metadata.emplace_back(stmt.column_text(0), stmt.column_text(1));
  }

  // Task contexts.
  {
    Statement stmt(db,
                   "SELECT id, parent_id, sibling_index, task_type, owl_class, start_sim, "
                   "end_sim, start_wall, end_wall, success, failure_class, individual "
                   "FROM em_contexts WHERE episode_id = ? ORDER BY id");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      ContextRecord c;
      c.id = stmt.column_int64(0);
      c.parent_id = stmt.column_int64(1);
      c.sibling_index = stmt.column_int64(2);
      c.task_type = stmt.column_text(3);
      c.owl_class = stmt.column_text(4);
      c.start_sim = stmt.column_double(5);
      c.end_sim = stmt.column_optional_double(6);
      c.start_wall = stmt.column_optional_double(7);
      c.end_wall = stmt.column_optional_double(8);
      c.success = optional_bool(stmt, 9);
      c.failure_class = stmt.column_text(10);
      c.individual = stmt.column_text(11);
      data.contexts.push_back(std::move(c));
    }
  }

  // Parameters, in annotation order.
  {
    Statement stmt(db,
                   "SELECT context_id, seq, kind, name, value_type, value, latest_context, "
                   "time_sim, time_wall FROM em_parameters WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      ParameterRecord p;
      p.context_id = stmt.column_int64(0);
      p.seq = stmt.column_int64(1);
      const std::string where = fmt::format("em_parameters row seq {}", p.seq);
      const auto kind = parse_parameter_kind(stmt.column_text(2));
      if (!kind) {
        throw RecorderError(internal::database_name(db),
                            fmt::format("{}: unknown kind '{}'", where, stmt.column_text(2)));
      }
      p.kind = *kind;
      p.name = stmt.column_text(3);
      p.value = read_value(stmt, 5, stmt.column_text(4), db, where);
      p.latest_context = stmt.column_int64(6);
      p.time_sim = stmt.column_optional_double(7);
      p.time_wall = stmt.column_optional_double(8);
      data.parameters.push_back(std::move(p));
    }
  }

  // Designators, their uses and links.
  {
    Statement stmt(db,
                   "SELECT id, owl_class, body, time_sim, time_wall, individual "
                   "FROM em_designators WHERE episode_id = ? ORDER BY id");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      DesignatorRecord d;
      d.id = stmt.column_int64(0);
      d.owl_class = stmt.column_text(1);
      d.body = stmt.column_text(2);
      d.time_sim = stmt.column_optional_double(3);
      d.time_wall = stmt.column_optional_double(4);
      d.individual = stmt.column_text(5);
      data.designators.push_back(std::move(d));
    }
  }
  {
    Statement stmt(db,
                   "SELECT seq, designator_id, context_id, purpose, time_sim, time_wall "
                   "FROM em_designator_uses WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      DesignatorUseRecord u;
      u.seq = stmt.column_int64(0);
      u.designator_id = stmt.column_int64(1);
      u.context_id = stmt.column_int64(2);
      u.purpose = stmt.column_text(3);
      u.time_sim = stmt.column_optional_double(4);
      u.time_wall = stmt.column_optional_double(5);
      data.designator_uses.push_back(std::move(u));
    }
  }
  {
    Statement stmt(db,
                   "SELECT earlier_id, later_id, time_sim, time_wall FROM em_designator_links "
                   "WHERE episode_id = ? ORDER BY earlier_id, later_id");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      DesignatorLinkRecord l;
      l.earlier_id = stmt.column_int64(0);
      l.later_id = stmt.column_int64(1);
      l.time_sim = stmt.column_optional_double(2);
      l.time_wall = stmt.column_optional_double(3);
      data.designator_links.push_back(l);
    }
  }

  // Failures and their handling.
  {
    Statement stmt(db,
                   "SELECT id, context_id, failure_class, message, time_sim, time_wall, "
                   "individual FROM em_failures WHERE episode_id = ? ORDER BY id");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      FailureRecord f;
      f.id = stmt.column_int64(0);
      f.context_id = stmt.column_int64(1);
      f.failure_class = stmt.column_text(2);
      f.message = stmt.column_text(3);
      f.time_sim = stmt.column_optional_double(4);
      f.time_wall = stmt.column_optional_double(5);
      f.individual = stmt.column_text(6);
      data.failures.push_back(std::move(f));
    }
  }
  {
    Statement stmt(db,
                   "SELECT seq, failure_id, context_id, action, time_sim, time_wall "
                   "FROM em_failure_handling WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      FailureHandlingRecord h;
      h.seq = stmt.column_int64(0);
      h.failure_id = stmt.column_int64(1);
      h.context_id = stmt.column_int64(2);
      const auto action = stmt.column_text(3);
      if (action == "caught") {
        h.action = FailureAction::kCaught;
      } else if (action == "rethrown") {
        h.action = FailureAction::kRethrown;
      } else {
        throw RecorderError(internal::database_name(db),
                            fmt::format("em_failure_handling row seq {}: action '{}' is neither "
                                        "'caught' nor 'rethrown'",
                                        h.seq, action));
      }
      h.time_sim = stmt.column_optional_double(4);
      h.time_wall = stmt.column_optional_double(5);
      data.failure_handling.push_back(h);
    }
  }

  // Objects and images.
  {
    Statement stmt(db,
                   "SELECT seq, context_id, purpose, name, object_type, properties, time_sim, "
                   "time_wall, individual FROM em_objects WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      ObjectRecord o;
      o.seq = stmt.column_int64(0);
      o.context_id = stmt.column_int64(1);
      o.purpose = stmt.column_text(2);
      o.name = stmt.column_text(3);
      o.object_type = stmt.column_text(4);
      o.properties = stmt.column_text(5);
      o.time_sim = stmt.column_optional_double(6);
      o.time_wall = stmt.column_optional_double(7);
      o.individual = stmt.column_text(8);
      data.objects.push_back(std::move(o));
    }
  }
  {
    Statement stmt(db,
                   "SELECT seq, context_id, file, camera, time_sim, time_wall, individual "
                   "FROM em_images WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      ImageRecord i;
      i.seq = stmt.column_int64(0);
      i.context_id = stmt.column_int64(1);
      i.file = stmt.column_text(2);
      i.camera = stmt.column_text(3);
      i.time_sim = stmt.column_optional_double(4);
      i.time_wall = stmt.column_optional_double(5);
      i.individual = stmt.column_text(6);
      data.images.push_back(std::move(i));
    }
  }

  // Transforms.
  {
    Statement stmt(db,
                   "SELECT seq, frame_id, child_frame_id, time_sim, time_wall, x, y, z, qx, qy, "
                   "qz, qw FROM em_transforms WHERE episode_id = ? ORDER BY seq");
    stmt.bind(1, episode_id);
    while (stmt.step()) {
      TransformRecord t;
      t.seq = stmt.column_int64(0);
      t.pose.frame = stmt.column_text(1);
      t.child_frame_id = stmt.column_text(2);
      t.time_sim = stmt.column_double(3);
      t.time_wall = stmt.column_optional_double(4);
      t.pose.x = stmt.column_double(5);
      t.pose.y = stmt.column_double(6);
      t.pose.z = stmt.column_double(7);
      t.pose.qx = stmt.column_double(8);
      t.pose.qy = stmt.column_double(9);
      t.pose.qz = stmt.column_double(10);
      t.pose.qw = stmt.column_double(11);
      data.transforms.push_back(std::move(t));
    }
  }
  return data;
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

std::int64_t store_episode(sqlite3* db, const EpisodeData& data) {
  internal::Savepoint savepoint(db, "recorder_store_episode");

  // The episode row; its rowid keys every other row.
  std::int64_t episode_id = 0;
  {
    Statement stmt(db,
                   "INSERT INTO em_episodes (source_key, origin, complete, outcome, individual, "
                   "start_sim, end_sim, start_wall, end_wall, task_count, failure_count, "
                   "stored_wall) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    stmt.bind_static(1, data.source_key)
        .bind_static(2, data.origin)
        .bind(3, data.complete ? 1 : 0)
        .bind_static(4, data.outcome)
        .bind_static(5, data.individual)
        .bind(6, data.start_sim)
        .bind(7, data.end_sim)
        .bind(8, data.start_wall)
        .bind(9, data.end_wall)
        .bind(10, static_cast<std::int64_t>(data.contexts.size()))
        .bind(11, static_cast<std::int64_t>(data.failures.size()))
        .bind(12, wall_now());
    stmt.run();
    episode_id = sqlite3_last_insert_rowid(db);
  }

  {
    Statement stmt(db, "INSERT INTO em_metadata (episode_id, key, value) VALUES (?,?,?)");
    for (const auto& [key, value] : data.metadata) {
      stmt.bind(1, episode_id).bind_static(2, key).bind_static(3, value);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_contexts (episode_id, id, parent_id, sibling_index, task_type, "
                   "owl_class, start_sim, end_sim, start_wall, end_wall, success, failure_class, "
                   "individual) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
    for (const auto& c : data.contexts) {
      stmt.bind(1, episode_id)
          .bind(2, c.id)
          .bind(3, c.parent_id)
          .bind(4, c.sibling_index)
          .bind_static(5, c.task_type)
          .bind_static(6, c.owl_class)
          .bind(7, c.start_sim)
          .bind(8, c.end_sim)
          .bind(9, c.start_wall)
          .bind(10, c.end_wall);
      if (c.success) {
        stmt.bind(11, *c.success ? 1 : 0);
      } else {
        stmt.bind_null(11);
      }
      stmt.bind_static(12, c.failure_class).bind_static(13, c.individual);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_parameters (episode_id, context_id, seq, kind, name, "
                   "value_type, value, latest_context, time_sim, time_wall) "
                   "VALUES (?,?,?,?,?,?,?,?,?,?)");
    // In key order (context, seq): appending to the B-tree is cheaper than inserting.
    std::vector<const ParameterRecord*> ordered;
    ordered.reserve(data.parameters.size());
    for (const auto& p : data.parameters) ordered.push_back(&p);
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto* a, const auto* b) { return a->context_id < b->context_id; });
    for (const auto* pp : ordered) {
      const ParameterRecord& p = *pp;
      stmt.bind(1, episode_id)
          .bind(2, p.context_id)
          .bind(3, p.seq)
          .bind(4, to_string(p.kind))
          .bind_static(5, p.name)
          .bind(6, value_type_name(p.value));
      bind_value(stmt, 7, p.value);
      stmt.bind(8, p.latest_context).bind(9, p.time_sim).bind(10, p.time_wall);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_designators (episode_id, id, owl_class, body, time_sim, "
                   "time_wall, individual) VALUES (?,?,?,?,?,?,?)");
    for (const auto& d : data.designators) {
      stmt.bind(1, episode_id)
          .bind(2, d.id)
          .bind_static(3, d.owl_class)
          .bind_static(4, d.body)
          .bind(5, d.time_sim)
          .bind(6, d.time_wall)
          .bind_static(7, d.individual);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_designator_uses (episode_id, seq, designator_id, context_id, "
                   "purpose, time_sim, time_wall) VALUES (?,?,?,?,?,?,?)");
    for (const auto& u : data.designator_uses) {
      stmt.bind(1, episode_id)
          .bind(2, u.seq)
          .bind(3, u.designator_id)
          .bind(4, u.context_id)
          .bind_static(5, u.purpose)
          .bind(6, u.time_sim)
          .bind(7, u.time_wall);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_designator_links (episode_id, earlier_id, later_id, time_sim, "
                   "time_wall) VALUES (?,?,?,?,?)");
    for (const auto& l : data.designator_links) {
      stmt.bind(1, episode_id)
          .bind(2, l.earlier_id)
          .bind(3, l.later_id)
          .bind(4, l.time_sim)
          .bind(5, l.time_wall);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_failures (episode_id, id, context_id, failure_class, message, "
                   "time_sim, time_wall, individual) VALUES (?,?,?,?,?,?,?,?)");
    for (const auto& f : data.failures) {
      stmt.bind(1, episode_id)
          .bind(2, f.id)
          .bind(3, f.context_id)
          .bind_static(4, f.failure_class)
          .bind_static(5, f.message)
          .bind(6, f.time_sim)
          .bind(7, f.time_wall)
          .bind_static(8, f.individual);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_failure_handling (episode_id, seq, failure_id, context_id, "
                   "action, time_sim, time_wall) VALUES (?,?,?,?,?,?,?)");
    for (const auto& h : data.failure_handling) {
      stmt.bind(1, episode_id)
          .bind(2, h.seq)
          .bind(3, h.failure_id)
          .bind(4, h.context_id)
          .bind(5, std::string_view(action_name(h.action)))
          .bind(6, h.time_sim)
          .bind(7, h.time_wall);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_objects (episode_id, seq, context_id, purpose, name, "
                   "object_type, properties, time_sim, time_wall, individual) "
                   "VALUES (?,?,?,?,?,?,?,?,?,?)");
    for (const auto& o : data.objects) {
      stmt.bind(1, episode_id)
          .bind(2, o.seq)
          .bind(3, o.context_id)
          .bind_static(4, o.purpose)
          .bind_static(5, o.name)
          .bind_static(6, o.object_type)
          .bind_static(7, o.properties)
          .bind(8, o.time_sim)
          .bind(9, o.time_wall)
          .bind_static(10, o.individual);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_images (episode_id, seq, context_id, file, camera, time_sim, "
                   "time_wall, individual) VALUES (?,?,?,?,?,?,?,?)");
    for (const auto& i : data.images) {
      stmt.bind(1, episode_id)
          .bind(2, i.seq)
          .bind(3, i.context_id)
          .bind_static(4, i.file)
          .bind_static(5, i.camera)
          .bind(6, i.time_sim)
          .bind(7, i.time_wall)
          .bind_static(8, i.individual);
      stmt.run();
    }
  }
  {
    Statement stmt(db,
                   "INSERT INTO em_transforms (episode_id, seq, frame_id, child_frame_id, "
                   "time_sim, time_wall, x, y, z, qx, qy, qz, qw) "
                   "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
    for (const auto& t : data.transforms) {
      stmt.bind(1, episode_id)
          .bind(2, t.seq)
          .bind_static(3, t.pose.frame)
          .bind_static(4, t.child_frame_id)
          .bind(5, t.time_sim)
          .bind(6, t.time_wall)
          .bind(7, t.pose.x)
          .bind(8, t.pose.y)
          .bind(9, t.pose.z)
          .bind(10, t.pose.qx)
          .bind(11, t.pose.qy)
          .bind(12, t.pose.qz)
          .bind(13, t.pose.qw);
      stmt.run();
    }
  }
  internal::store_summary(db, episode_id, data);
  savepoint.release();
  return episode_id;
}

}  // namespace autoexp::recorder
