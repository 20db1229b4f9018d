// The background writer's database side: applies batches of recorded events to an
// episode.db, one transaction per batch, with the tf throttle in front of em_transforms.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "recorder/internal/event.h"
#include "recorder/internal/sqlite.h"
#include "recorder/internal/tf_throttle.h"
#include "recorder/recorder_options.h"

namespace autoexp::recorder::internal {

class EpisodeWriter {
 public:
  /// Opens (creating if needed) `file` with the EM schema in WAL mode and starts the memory
  /// `source_key` with `metadata` at time `stamp`. Throws RecorderError (bad path,
  /// duplicate source key, not an episode file).
  EpisodeWriter(const std::filesystem::path& file, const std::string& source_key,
                const std::vector<std::pair<std::string, std::string>>& metadata,
                const Stamp& stamp, const TransformThrottle& throttle);
  ~EpisodeWriter();
  EpisodeWriter(const EpisodeWriter&) = delete;
  EpisodeWriter& operator=(const EpisodeWriter&) = delete;

  /// Applies `batch` in one transaction and fulfils its Flush promises after the commit.
  /// On error rolls the batch back, fails the promises and throws RecorderError.
  void apply_batch(std::vector<Event>& batch);

  /// Checkpoints the write-ahead log and switches the file to journal mode DELETE, so that
  /// episode.db is one self-contained file; then closes it.
  void close();

 private:
  void apply(const Event& event);
  void begin_episode(const std::string& source_key, const Stamp& stamp);
  void end_episode(const Stamp& stamp);
  void set_metadata(const std::string& key, const std::string& value);
  // Inserts the context of `begin`, ended by `end` (nullptr: still open).
  void insert_context(const Event& begin, const Event* end);
  void write_pending_contexts();

  std::string file_;
  DbHandle db_;
  TfThrottle throttle_;
  std::int64_t episode_id_ = 0;
  std::int64_t transform_seq_ = 0;
  // Contexts begun in the current batch and not yet written (events live in the batch).
  std::unordered_map<std::int64_t, const Event*> pending_begins_;
  std::optional<Statement> insert_context_, end_context_, insert_parameter_, insert_designator_,
      insert_designator_use_, insert_designator_link_, insert_failure_, insert_failure_handling_,
      insert_object_, insert_image_, insert_transform_, upsert_metadata_;
};

}  // namespace autoexp::recorder::internal
