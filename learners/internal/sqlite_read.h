// Read-only access to an SQLite archive for the experience learners: an owned connection and
// prepared statements whose failures name the archive file.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace autoexp::learners::internal {

struct SqliteCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
/// An owned, read-only connection.
using SqliteHandle = std::unique_ptr<sqlite3, SqliteCloser>;

/// Opens `path` read-only; throws std::runtime_error (what is wrong, without the path) when
/// it does not exist or is not an SQLite database.
SqliteHandle open_read_only(const std::string& path);

/// True when table `name` exists in `db`.
bool has_table(sqlite3* db, std::string_view name);

/// A prepared statement (bind indices 1-based, columns 0-based).
class Query {
 public:
  Query(sqlite3* db, std::string_view sql);
  Query& bind(int index, std::int64_t value);
  Query& bind(int index, std::string_view value);
  Query& bind_null(int index);
  /// Advances; true while a row is available.
  bool step();
  std::int64_t integer(int column) const;
  std::optional<std::int64_t> optional_integer(int column) const;
  std::string text(int column) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  sqlite3* db_;
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

}  // namespace autoexp::learners::internal
