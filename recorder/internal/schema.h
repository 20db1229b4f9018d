// The embedded EM schema (recorder/schema.sql) and the checks that a file carries it.
#pragma once

#include <sqlite3.h>

namespace autoexp::recorder::internal {

/// Version stored in em_schema; bump on incompatible changes to schema.sql.
inline constexpr int kSchemaVersion = 1;

/// The text of recorder/schema.sql, compiled into the library.
const char* schema_sql();

/// Throws RecorderError unless `db` has the EM tables of version kSchemaVersion
/// ("is not an autoexp archive or episode.db", "has EM schema version N, expected M").
void require_schema(sqlite3* db);

}  // namespace autoexp::recorder::internal
