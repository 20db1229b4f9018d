// The embedded EM schema (recorder/schema.sql) and the checks that a file carries it.
#pragma once

#include <sqlite3.h>

namespace autoexp::recorder::internal {

/// Version stored in em_schema; bump on incompatible changes to schema.sql (and teach
/// ensure_schema to upgrade). 2 added em_episodes.summarized and em_task_summary.
inline constexpr int kSchemaVersion = 2;
/// Oldest version whose memories can still be read.
inline constexpr int kOldestReadableSchemaVersion = 1;

/// The text of recorder/schema.sql, compiled into the library.
const char* schema_sql();

/// Throws RecorderError unless `db` has the EM tables of a version this build reads
/// ("is not an autoexp archive or episode.db", "has EM schema version N, expected M");
/// returns the version.
int require_schema(sqlite3* db);

}  // namespace autoexp::recorder::internal
