// RAII wrappers of SQLite connections and prepared statements used throughout the
// recorder; every failing return code becomes a RecorderError naming the database file.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace autoexp::recorder::internal {

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
/// An owned connection.
using DbHandle = std::unique_ptr<sqlite3, DbCloser>;

/// How open_database opens a file.
enum class OpenMode {
  kReadOnly,   // must exist; never written
  kReadWrite,  // must exist
  kCreate,     // created when missing
};

/// Opens `file`; throws RecorderError ("does not exist", "not a database", ...).
DbHandle open_database(const std::filesystem::path& file, OpenMode mode);

/// The main database file name of `db` (for messages); "" for in-memory databases.
std::string database_name(sqlite3* db);

/// Throws RecorderError with the connection's last error message after `what`.
[[noreturn]] void throw_sqlite_error(sqlite3* db, std::string_view what);

/// Runs one or more SQL statements without results.
void exec(sqlite3* db, std::string_view sql);

/// True when table `name` exists in the main schema of `db`.
bool table_exists(sqlite3* db, std::string_view name);

/// A prepared statement. Bind indices are 1-based, column indices 0-based.
class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  Statement(Statement&&) noexcept = default;
  Statement& operator=(Statement&&) noexcept = default;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  /// Binds a copy of `value`.
  Statement& bind(int index, std::string_view value);
  /// Binds `value` without copying: it must stay alive and unchanged until the next
  /// step()/run()/reset() finished.
  Statement& bind_static(int index, std::string_view value);
  Statement& bind(int index, const std::optional<double>& value);
  Statement& bind_null(int index);

  /// Advances; true while a row is available, false when done. Throws on error.
  bool step();
  /// Steps a statement that returns no row, then resets it for the next use (bindings
  /// stay: rebind every parameter before the next run).
  void run();
  /// Resets and clears bindings.
  void reset();

  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  std::optional<double> column_optional_double(int column) const;
  bool column_is_null(int column) const;
  /// SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB or SQLITE_NULL.
  int column_type(int column) const;

  sqlite3_stmt* get() const { return stmt_.get(); }

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }
  };
  sqlite3* db_;
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

/// Inserts `total_rows` rows through multi-row INSERT statements, `rows_per_statement`
/// rows at a time, and a one-row statement for the remainder (SQLite does less work per
/// row that way). For each row: bind its columns at offset() + 1 ... offset() + columns
/// on statement(), then call next().
class RowBatch {
 public:
  /// `insert_head` is "INSERT INTO table (columns...) VALUES ".
  RowBatch(sqlite3* db, std::string_view insert_head, int columns, std::size_t total_rows,
           int rows_per_statement = 16);
  Statement& statement() { return in_multi() ? *multi_ : single_; }
  int offset() const { return in_multi() ? position_ * columns_ : 0; }
  /// The current row is bound; runs the statement when it is full.
  void next();

 private:
  bool in_multi() const { return multi_ && done_ < multi_rows_; }
  int columns_, rows_per_statement_;
  std::size_t multi_rows_, done_ = 0;
  int position_ = 0;
  std::optional<Statement> multi_;
  Statement single_;
};

/// A SAVEPOINT that rolls back unless release() is called; nests inside any transaction.
class Savepoint {
 public:
  Savepoint(sqlite3* db, std::string name);
  ~Savepoint();
  Savepoint(const Savepoint&) = delete;
  Savepoint& operator=(const Savepoint&) = delete;
  /// Makes the changes part of the enclosing transaction (or commits when there is none).
  void release();

 private:
  sqlite3* db_;
  std::string name_;
  bool open_ = true;
};

/// Holds one read transaction over several statements (so that SQLite takes its locks and
/// validates its page cache once, not per statement). Does nothing inside a transaction.
class ReadTransaction {
 public:
  explicit ReadTransaction(sqlite3* db);
  ~ReadTransaction();
  ReadTransaction(const ReadTransaction&) = delete;
  ReadTransaction& operator=(const ReadTransaction&) = delete;

 private:
  sqlite3* db_;
  bool owner_;
};

}  // namespace autoexp::recorder::internal
