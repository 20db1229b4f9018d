// Read-only SQLite access for the experience learners.
#include "learners/internal/sqlite_read.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace autoexp::learners::internal {

namespace {

std::string file_of(sqlite3* db) {
  const char* name = sqlite3_db_filename(db, "main");
  return name ? name : "";
}

[[noreturn]] void fail(sqlite3* db, std::string_view what) {
  throw std::runtime_error(fmt::format("{}: {}: {}", file_of(db), what, sqlite3_errmsg(db)));
}

}  // namespace

SqliteHandle open_read_only(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("no such archive file");
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  SqliteHandle db(raw);
  if (rc != SQLITE_OK) {
    throw std::runtime_error(
        fmt::format("cannot open: {}", raw ? sqlite3_errmsg(raw) : "out of memory"));
  }
  sqlite3_busy_timeout(db.get(), 10000);
  // Reading the schema proves that it is a database at all.
  if (sqlite3_exec(db.get(), "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) !=
      SQLITE_OK) {
    throw std::runtime_error(fmt::format("not an SQLite archive: {}", sqlite3_errmsg(db.get())));
  }
  return db;
}

bool has_table(sqlite3* db, std::string_view name) {
  Query q(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  q.bind(1, name);
  return q.step();
}

Query::Query(sqlite3* db, std::string_view sql) : db_(db) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &raw, nullptr) !=
      SQLITE_OK) {
    fail(db, fmt::format("cannot prepare '{}'", sql));
  }
  stmt_.reset(raw);
}

Query& Query::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_.get(), index, value) != SQLITE_OK) fail(db_, "bind");
  return *this;
}

Query& Query::bind(int index, std::string_view value) {
  if (sqlite3_bind_text(stmt_.get(), index, value.data(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK) {
    fail(db_, "bind");
  }
  return *this;
}

Query& Query::bind_null(int index) {
  if (sqlite3_bind_null(stmt_.get(), index) != SQLITE_OK) fail(db_, "bind");
  return *this;
}

bool Query::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, "query failed");
}

std::int64_t Query::integer(int column) const { return sqlite3_column_int64(stmt_.get(), column); }

std::optional<std::int64_t> Query::optional_integer(int column) const {
  if (sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_int64(stmt_.get(), column);
}

std::string Query::text(int column) const {
  const unsigned char* t = sqlite3_column_text(stmt_.get(), column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace autoexp::learners::internal
