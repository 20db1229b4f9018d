// store_episode: writes one memory into the EM tables inside a SAVEPOINT.
#include "recorder/episode_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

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

double wall_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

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
    internal::RowBatch batch(db,
                             "INSERT INTO em_contexts (episode_id, id, parent_id, sibling_index, "
                             "task_type, owl_class, start_sim, end_sim, start_wall, end_wall, "
                             "success, failure_class, individual) VALUES ",
                             13, data.contexts.size());
    for (const auto& c : data.contexts) {
      Statement& stmt = batch.statement();
      const int o = batch.offset();
      stmt.bind(o + 1, episode_id)
          .bind(o + 2, c.id)
          .bind(o + 3, c.parent_id)
          .bind(o + 4, c.sibling_index)
          .bind_static(o + 5, c.task_type)
          .bind_static(o + 6, c.owl_class)
          .bind(o + 7, c.start_sim)
          .bind(o + 8, c.end_sim)
          .bind(o + 9, c.start_wall)
          .bind(o + 10, c.end_wall);
      if (c.success) {
        stmt.bind(o + 11, *c.success ? 1 : 0);
      } else {
        stmt.bind_null(o + 11);
      }
      stmt.bind_static(o + 12, c.failure_class).bind_static(o + 13, c.individual);
      batch.next();
    }
  }
  {
    // In key order (context, seq): appending to the B-tree is cheaper than inserting.
    std::vector<const ParameterRecord*> ordered;
    ordered.reserve(data.parameters.size());
    for (const auto& p : data.parameters) ordered.push_back(&p);
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto* a, const auto* b) { return a->context_id < b->context_id; });
    // Pose values are bound as text that must live until their statement runs.
    std::vector<std::string> pose_texts;
    pose_texts.reserve(data.parameters.size());
    internal::RowBatch batch(db,
                             "INSERT INTO em_parameters (episode_id, context_id, seq, kind, name, "
                             "value_type, value, latest_context, time_sim, time_wall) VALUES ",
                             10, ordered.size());
    for (const auto* pp : ordered) {
      const ParameterRecord& p = *pp;
      Statement& stmt = batch.statement();
      const int o = batch.offset();
      stmt.bind(o + 1, episode_id)
          .bind(o + 2, p.context_id)
          .bind(o + 3, p.seq)
          .bind_static(o + 4, to_string(p.kind))
          .bind_static(o + 5, p.name)
          .bind_static(o + 6, value_type_name(p.value));
      if (const auto* pose = std::get_if<Pose>(&p.value)) {
        pose_texts.push_back(pose_to_json(*pose));
        stmt.bind_static(o + 7, pose_texts.back());
      } else {
        bind_value(stmt, o + 7, p.value);
      }
      stmt.bind(o + 8, p.latest_context).bind(o + 9, p.time_sim).bind(o + 10, p.time_wall);
      batch.next();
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
    internal::RowBatch batch(db,
                             "INSERT INTO em_transforms (episode_id, seq, frame_id, "
                             "child_frame_id, time_sim, time_wall, x, y, z, qx, qy, qz, qw) "
                             "VALUES ",
                             13, data.transforms.size());
    for (const auto& t : data.transforms) {
      Statement& stmt = batch.statement();
      const int o = batch.offset();
      stmt.bind(o + 1, episode_id)
          .bind(o + 2, t.seq)
          .bind_static(o + 3, t.pose.frame)
          .bind_static(o + 4, t.child_frame_id)
          .bind(o + 5, t.time_sim)
          .bind(o + 6, t.time_wall)
          .bind(o + 7, t.pose.x)
          .bind(o + 8, t.pose.y)
          .bind(o + 9, t.pose.z)
          .bind(o + 10, t.pose.qx)
          .bind(o + 11, t.pose.qy)
          .bind(o + 12, t.pose.qz)
          .bind(o + 13, t.pose.qw);
      batch.next();
    }
  }
  internal::store_summary(db, episode_id, internal::summarize(data));
  savepoint.release();
  return episode_id;
}

}  // namespace autoexp::recorder
