// load_episode: reads every row of one memory from the EM tables.
#include "recorder/episode_data.h"

#include <fmt/format.h>

#include "recorder/error.h"
#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {

namespace {

using internal::Statement;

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

}  // namespace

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

}  // namespace autoexp::recorder
