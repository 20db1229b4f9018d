// Creation and checking of the EM tables.
#include "recorder/internal/schema.h"

#include <fmt/format.h>

#include "recorder/error.h"
#include "recorder/ingest.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {
extern const char* const kSchemaSql;
}

namespace autoexp::recorder::internal {

const char* schema_sql() { return kSchemaSql; }

int require_schema(sqlite3* db) {
  if (!table_exists(db, "em_schema") || !table_exists(db, "em_episodes")) {
    throw RecorderError(database_name(db),
                        "is not an autoexp archive or episode.db (no em_schema/em_episodes table)");
  }
  Statement stmt(db, "SELECT version FROM em_schema");
  if (!stmt.step()) throw RecorderError(database_name(db), "em_schema has no version row");
  const auto version = stmt.column_int64(0);
  if (version < kOldestReadableSchemaVersion || version > kSchemaVersion) {
    throw RecorderError(database_name(db),
                        fmt::format("has EM schema version {}, expected {} to {}", version,
                                    kOldestReadableSchemaVersion, kSchemaVersion));
  }
  return static_cast<int>(version);
}

}  // namespace autoexp::recorder::internal

namespace autoexp::recorder {

void ensure_schema(sqlite3* db) {
  // Fast path (the supervisor calls this before every ingest): already current.
  {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT version FROM em_schema", -1, &raw, nullptr) == SQLITE_OK) {
      const bool current = sqlite3_step(raw) == SQLITE_ROW &&
                           sqlite3_column_int64(raw, 0) == internal::kSchemaVersion;
      sqlite3_finalize(raw);
      if (current) return;
    } else {
      sqlite3_finalize(raw);
    }
  }
  internal::Savepoint savepoint(db, "recorder_ensure_schema");
  internal::exec(db, internal::schema_sql());
  internal::Statement count(db, "SELECT count(*) FROM em_schema");
  count.step();
  if (count.column_int64(0) == 0) {
    internal::Statement insert(db, "INSERT INTO em_schema (version) VALUES (?)");
    insert.bind(1, internal::kSchemaVersion).run();
  } else if (internal::require_schema(db) == 1) {
    // 1 -> 2: summary rows for statistics (em_task_summary was just created).
    internal::exec(db,
                   "ALTER TABLE em_episodes ADD COLUMN summarized INTEGER NOT NULL DEFAULT 0; "
                   "UPDATE em_schema SET version = 2;");
  }
  savepoint.release();
}

}  // namespace autoexp::recorder
