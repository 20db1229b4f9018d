// Copying one worker's episode.db into the campaign archive (the supervisor's side of the
// recorder), and creating the EM tables.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace autoexp::recorder {

/// Creates the recorder's tables (recorder/schema.sql, embedded) if missing. Idempotent.
/// Throws RecorderError when the tables exist with another schema version.
void ensure_schema(sqlite3* db);

/// What ingest_episode did.
struct IngestResult {
  std::int64_t em_episode_id;  // id of the memory in the archive's episode table
  bool already_present;        // true when source_key was ingested before (nothing changed)
  std::int64_t task_count;     // task contexts in the memory
  bool complete;               // false when the worker died before closing episode.db
  std::string outcome;         // task outcome recorded by the worker ("" if none)
};

/// Copies the one episode in `episode_db` into the open archive connection `archive`.
/// Works inside a SAVEPOINT so that a caller's enclosing transaction (the supervisor marks
/// the episode final in the same transaction) makes both atomic; on any error nothing is
/// written and recorder::RecorderError (file + what is wrong) is thrown.
/// Idempotent per source_key (e.g. "campaign 3 episode 17").
/// The episode.db is opened read-write so that SQLite can recover the write-ahead log a
/// killed worker left behind; its contents are not changed.
IngestResult ingest_episode(sqlite3* archive, const std::filesystem::path& episode_db,
                            const std::string& source_key);

}  // namespace autoexp::recorder
