// ingest_episode: checks a worker's episode.db and copies its one memory into the archive.
#include "recorder/ingest.h"

#include <fmt/format.h>

#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {

namespace {

using internal::Statement;

// Runs PRAGMA quick_check on `db`; throws with its first complaint.
void check_integrity(sqlite3* db, const std::string& file) {
  Statement stmt(db, "PRAGMA quick_check");
  std::string first;
  int problems = 0;
  while (stmt.step()) {
    const auto line = stmt.column_text(0);
    if (line == "ok") continue;
    if (problems++ == 0) first = line;
  }
  if (problems > 0) {
    throw RecorderError(
        file, fmt::format("damaged database ({} problem(s); first: {})", problems, first));
  }
}

IngestResult result_of(sqlite3* archive, std::int64_t id, bool already_present) {
  Statement stmt(archive, "SELECT task_count, complete, outcome FROM em_episodes WHERE id = ?");
  stmt.bind(1, id);
  stmt.step();
  return IngestResult{id, already_present, stmt.column_int64(0), stmt.column_int64(1) != 0,
                      stmt.column_text(2)};
}

}  // namespace

IngestResult ingest_episode(sqlite3* archive, const std::filesystem::path& episode_db,
                            const std::string& source_key) {
  const std::string file = episode_db.string();
  if (source_key.empty()) throw RecorderError(file, "ingest needs a non-empty source key");
  try {
    internal::Savepoint savepoint(archive, "recorder_ingest");
    ensure_schema(archive);

    // Idempotence: a source key ingested before changes nothing.
    if (const auto existing = find_episode(archive, source_key)) {
      savepoint.release();
      return result_of(archive, *existing, true);
    }

    // Read the episode file completely before writing anything.
    const auto source = internal::open_database(episode_db, internal::OpenMode::kReadWrite);
    internal::ReadTransaction reading(source.get());
    check_integrity(source.get(), file);
    internal::require_schema(source.get());
    const auto episodes = list_episodes(source.get());
    if (episodes.size() != 1) {
      throw RecorderError(file, fmt::format("holds {} episodes in em_episodes, expected exactly 1",
                                            episodes.size()));
    }
    EpisodeData data = load_episode(source.get(), episodes.front().id);
    validate_episode(data, file);
    data.source_key = source_key;
    data.origin = file;

    const auto id = store_episode(archive, data);
    savepoint.release();
    return IngestResult{id, false, static_cast<std::int64_t>(data.contexts.size()), data.complete,
                        data.outcome};
  } catch (const RecorderError& e) {
    // Name the episode file even when the archive side failed.
    if (e.file() == file) throw;
    throw RecorderError(file, fmt::format("cannot ingest: {}", e.what()));
  }
}

}  // namespace autoexp::recorder
