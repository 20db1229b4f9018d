// EpisodeWriter: prepared statements per event type, applied in batch transactions.
#include "recorder/internal/episode_writer.h"

#include <fmt/format.h>

#include <algorithm>

#include "recorder/error.h"
#include "recorder/ingest.h"

namespace autoexp::recorder::internal {

namespace {

std::string dump_json(const nlohmann::json& j) {
  // Invalid UTF-8 in designator strings must not stop the recording: replace it.
  if (j.is_null()) return "{}";
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

const char* action_name(FailureAction action) {
  return action == FailureAction::kCaught ? "caught" : "rethrown";
}

}  // namespace

EpisodeWriter::EpisodeWriter(const std::filesystem::path& file, const std::string& source_key,
                             const std::vector<std::pair<std::string, std::string>>& metadata,
                             const Stamp& stamp, const TransformThrottle& throttle)
    : file_(file.string()), db_(open_database(file, OpenMode::kCreate)), throttle_(throttle) {
  sqlite3* db = db_.get();
  // WAL: readers see committed batches; a killed writer leaves a log SQLite replays.
  exec(db, "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
  exec(db, "BEGIN IMMEDIATE");
  try {
    ensure_schema(db);
    begin_episode(source_key, stamp);
    for (const auto& [key, value] : metadata) set_metadata(key, value);
    exec(db, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }

  insert_context_.emplace(db,
                          "INSERT INTO em_contexts (episode_id, id, parent_id, sibling_index, "
                          "task_type, owl_class, start_sim, start_wall, end_sim, end_wall, "
                          "success, failure_class) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
  end_context_.emplace(db,
                       "UPDATE em_contexts SET end_sim = ?, end_wall = ?, success = ?, "
                       "failure_class = ? WHERE episode_id = ? AND id = ?");
  insert_parameter_.emplace(db,
                            "INSERT INTO em_parameters (episode_id, context_id, seq, kind, name, "
                            "value_type, value, latest_context, time_sim, time_wall) "
                            "VALUES (?,?,?,?,?,?,?,?,?,?)");
  insert_designator_.emplace(db,
                             "INSERT INTO em_designators (episode_id, id, owl_class, body, "
                             "time_sim, time_wall) VALUES (?,?,?,?,?,?)");
  insert_designator_use_.emplace(db,
                                 "INSERT INTO em_designator_uses (episode_id, seq, "
                                 "designator_id, context_id, purpose, time_sim, time_wall) "
                                 "VALUES (?,?,?,?,?,?,?)");
  insert_designator_link_.emplace(db,
                                  "INSERT OR IGNORE INTO em_designator_links (episode_id, "
                                  "earlier_id, later_id, time_sim, time_wall) "
                                  "VALUES (?,?,?,?,?)");
  insert_failure_.emplace(db,
                          "INSERT INTO em_failures (episode_id, id, context_id, failure_class, "
                          "message, time_sim, time_wall) VALUES (?,?,?,?,?,?,?)");
  insert_failure_handling_.emplace(db,
                                   "INSERT INTO em_failure_handling (episode_id, seq, "
                                   "failure_id, context_id, action, time_sim, time_wall) "
                                   "VALUES (?,?,?,?,?,?,?)");
  insert_object_.emplace(db,
                         "INSERT INTO em_objects (episode_id, seq, context_id, purpose, name, "
                         "object_type, properties, time_sim, time_wall) "
                         "VALUES (?,?,?,?,?,?,?,?,?)");
  insert_image_.emplace(db,
                        "INSERT INTO em_images (episode_id, seq, context_id, file, camera, "
                        "time_sim, time_wall) VALUES (?,?,?,?,?,?,?)");
  insert_transform_.emplace(db,
                            "INSERT INTO em_transforms (episode_id, seq, frame_id, "
                            "child_frame_id, time_sim, time_wall, x, y, z, qx, qy, qz, qw) "
                            "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
}

EpisodeWriter::~EpisodeWriter() = default;

void EpisodeWriter::begin_episode(const std::string& source_key, const Stamp& stamp) {
  Statement exists(db_.get(), "SELECT id FROM em_episodes WHERE source_key = ?");
  exists.bind(1, std::string_view(source_key));
  if (exists.step()) {
    throw RecorderError(file_, fmt::format("already holds a memory named '{}'", source_key));
  }
  Statement insert(db_.get(),
                   "INSERT INTO em_episodes (source_key, complete, start_sim, start_wall, "
                   "stored_wall) VALUES (?, 0, ?, ?, ?)");
  insert.bind(1, std::string_view(source_key))
      .bind(2, stamp.sim)
      .bind(3, stamp.wall)
      .bind(4, stamp.wall);
  insert.run();
  episode_id_ = sqlite3_last_insert_rowid(db_.get());
  transform_seq_ = 0;
  throttle_.clear();
}

void EpisodeWriter::end_episode(const Stamp& stamp) {
  Statement update(db_.get(),
                   "UPDATE em_episodes SET complete = 1, end_sim = ?, end_wall = ?, "
                   "task_count = (SELECT count(*) FROM em_contexts WHERE episode_id = ?3), "
                   "failure_count = (SELECT count(*) FROM em_failures WHERE episode_id = ?3) "
                   "WHERE id = ?3");
  update.bind(1, stamp.sim).bind(2, stamp.wall).bind(3, episode_id_);
  update.run();
}

void EpisodeWriter::set_metadata(const std::string& key, const std::string& value) {
  if (!upsert_metadata_) {
    upsert_metadata_.emplace(db_.get(),
                             "INSERT OR REPLACE INTO em_metadata (episode_id, key, value) "
                             "VALUES (?,?,?)");
  }
  upsert_metadata_->bind(1, episode_id_)
      .bind(2, std::string_view(key))
      .bind(3, std::string_view(value));
  upsert_metadata_->run();
  if (key == "outcome") {
    Statement update(db_.get(), "UPDATE em_episodes SET outcome = ? WHERE id = ?");
    update.bind(1, std::string_view(value)).bind(2, episode_id_);
    update.run();
  }
}

void EpisodeWriter::apply(const Event& event) {
  const Stamp& s = event.stamp;
  const std::int64_t e = episode_id_;
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, EpisodeBegin>) {
          begin_episode(p.source_key, s);
        } else if constexpr (std::is_same_v<T, EpisodeEnd>) {
          end_episode(s);
        } else if constexpr (std::is_same_v<T, ContextBegin>) {
          // Written when it ends in this batch (one insert), or as open at the commit.
          pending_begins_.emplace(p.id, &event);
        } else if constexpr (std::is_same_v<T, ContextEnd>) {
          const auto pending = pending_begins_.find(p.id);
          if (pending != pending_begins_.end()) {
            insert_context(*pending->second, &event);
            pending_begins_.erase(pending);
            return;
          }
          end_context_->bind(1, s.sim)
              .bind(2, s.wall)
              .bind(3, p.success ? 1 : 0)
              .bind_static(4, p.failure_class)  // "" on success (set by the recorder)
              .bind(5, e)
              .bind(6, p.id);
          end_context_->run();
        } else if constexpr (std::is_same_v<T, Parameter>) {
          auto& st = *insert_parameter_;
          st.bind(1, e)
              .bind(2, p.context_id)
              .bind(3, p.seq)
              .bind(4, to_string(p.kind))
              .bind_static(5, *p.name)
              .bind(6, value_type_name(p.value));
          switch (p.value.index()) {
            case 0:
              st.bind(7, std::get<double>(p.value));
              break;
            case 1:
              st.bind_static(7, std::get<std::string>(p.value));
              break;
            case 2:
              st.bind(7, std::get<bool>(p.value) ? 1 : 0);
              break;
            default:
              st.bind(7, std::string_view(pose_to_json(std::get<Pose>(p.value))));
              break;
          }
          st.bind(8, p.latest_context).bind(9, s.sim).bind(10, s.wall);
          st.run();
        } else if constexpr (std::is_same_v<T, Designator>) {
          insert_designator_->bind(1, e)
              .bind(2, p.id)
              .bind_static(3, *p.owl_class)
              .bind(4, std::string_view(dump_json(p.body)))
              .bind(5, s.sim)
              .bind(6, s.wall);
          insert_designator_->run();
        } else if constexpr (std::is_same_v<T, DesignatorUse>) {
          insert_designator_use_->bind(1, e)
              .bind(2, p.seq)
              .bind(3, p.designator_id)
              .bind(4, p.context_id)
              .bind_static(5, *p.purpose)
              .bind(6, s.sim)
              .bind(7, s.wall);
          insert_designator_use_->run();
        } else if constexpr (std::is_same_v<T, DesignatorLink>) {
          insert_designator_link_->bind(1, e)
              .bind(2, p.earlier_id)
              .bind(3, p.later_id)
              .bind(4, s.sim)
              .bind(5, s.wall);
          insert_designator_link_->run();
        } else if constexpr (std::is_same_v<T, Failure>) {
          insert_failure_->bind(1, e)
              .bind(2, p.id)
              .bind(3, p.context_id)
              .bind_static(4, p.failure_class)
              .bind_static(5, p.message)
              .bind(6, s.sim)
              .bind(7, s.wall);
          insert_failure_->run();
        } else if constexpr (std::is_same_v<T, FailureHandling>) {
          insert_failure_handling_->bind(1, e)
              .bind(2, p.seq)
              .bind(3, p.failure_id)
              .bind(4, p.context_id)
              .bind(5, std::string_view(action_name(p.action)))
              .bind(6, s.sim)
              .bind(7, s.wall);
          insert_failure_handling_->run();
        } else if constexpr (std::is_same_v<T, Object>) {
          insert_object_->bind(1, e)
              .bind(2, p.seq)
              .bind(3, p.context_id)
              .bind_static(4, p.purpose)
              .bind_static(5, p.name)
              .bind_static(6, p.object_type)
              .bind(7, std::string_view(dump_json(p.properties)))
              .bind(8, s.sim)
              .bind(9, s.wall);
          insert_object_->run();
        } else if constexpr (std::is_same_v<T, Image>) {
          insert_image_->bind(1, e)
              .bind(2, p.seq)
              .bind(3, p.context_id)
              .bind_static(4, p.file)
              .bind_static(5, p.camera)
              .bind(6, s.sim)
              .bind(7, s.wall);
          insert_image_->run();
        } else if constexpr (std::is_same_v<T, Transform>) {
          if (!throttle_.keep(*p.child_frame_id, p.pose, s.sim)) return;
          insert_transform_->bind(1, e)
              .bind(2, ++transform_seq_)
              .bind_static(3, p.pose.frame)
              .bind_static(4, *p.child_frame_id)
              .bind(5, s.sim)
              .bind(6, s.wall)
              .bind(7, p.pose.x)
              .bind(8, p.pose.y)
              .bind(9, p.pose.z)
              .bind(10, p.pose.qx)
              .bind(11, p.pose.qy)
              .bind(12, p.pose.qz)
              .bind(13, p.pose.qw);
          insert_transform_->run();
        } else if constexpr (std::is_same_v<T, Metadata>) {
          set_metadata(p.key, p.value);
        } else if constexpr (std::is_same_v<T, Flush>) {
          // Fulfilled by apply_batch after the commit.
        }
      },
      event.payload);
}

void EpisodeWriter::insert_context(const Event& begin, const Event* end) {
  const auto& b = std::get<ContextBegin>(begin.payload);
  auto& st = *insert_context_;
  st.bind(1, episode_id_)
      .bind(2, b.id)
      .bind(3, b.parent_id)
      .bind(4, b.sibling_index)
      .bind_static(5, *b.task_type)
      .bind_static(6, *b.owl_class)
      .bind(7, begin.stamp.sim)
      .bind(8, begin.stamp.wall);
  if (end) {
    const auto& e = std::get<ContextEnd>(end->payload);
    st.bind(9, end->stamp.sim).bind(10, end->stamp.wall).bind(11, e.success ? 1 : 0);
    st.bind_static(12, e.failure_class);  // "" on success (set by the recorder)
  } else {
    st.bind_null(9).bind_null(10).bind_null(11).bind(12, std::string_view());
  }
  st.run();
}

void EpisodeWriter::write_pending_contexts() {
  // Still open at the end of the batch: stored as open, in id order, so a crash shows them.
  std::vector<std::pair<std::int64_t, const Event*>> open(pending_begins_.begin(),
                                                          pending_begins_.end());
  std::sort(open.begin(), open.end());
  for (const auto& [id, event] : open) insert_context(*event, nullptr);
  pending_begins_.clear();
}

void EpisodeWriter::apply_batch(std::vector<Event>& batch) {
  sqlite3* db = db_.get();
  std::vector<std::shared_ptr<std::promise<void>>> flushes;
  try {
    exec(db, "BEGIN IMMEDIATE");
    for (const auto& event : batch) {
      if (const auto* flush = std::get_if<Flush>(&event.payload)) {
        flushes.push_back(flush->done);
      } else {
        // A memory boundary: its contexts belong to the memory being closed.
        if (std::holds_alternative<EpisodeEnd>(event.payload) ||
            std::holds_alternative<EpisodeBegin>(event.payload)) {
          write_pending_contexts();
        }
        apply(event);
      }
    }
    write_pending_contexts();
    exec(db, "COMMIT");
  } catch (...) {
    pending_begins_.clear();
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    const auto error = std::current_exception();
    for (auto& event : batch) {
      if (auto* flush = std::get_if<Flush>(&event.payload)) flush->done->set_exception(error);
    }
    throw;
  }
  for (auto& f : flushes) f->set_value();
}

void EpisodeWriter::close() {
  if (!db_) return;
  // Release the statements before the journal-mode switch (it needs no open statements).
  insert_context_.reset();
  end_context_.reset();
  insert_parameter_.reset();
  insert_designator_.reset();
  insert_designator_use_.reset();
  insert_designator_link_.reset();
  insert_failure_.reset();
  insert_failure_handling_.reset();
  insert_object_.reset();
  insert_image_.reset();
  insert_transform_.reset();
  upsert_metadata_.reset();
  exec(db_.get(), "PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE;");
  db_.reset();
}

}  // namespace autoexp::recorder::internal
