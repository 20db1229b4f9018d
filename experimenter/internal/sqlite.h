// A thin RAII layer over sqlite3 for the supervisor's archive code: connection, prepared
// statement with typed binds and column reads, transaction scope. Every return code is
// checked; failures throw SqliteError naming the file and the statement.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace autoexp::experimenter::internal {

class SqliteError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An open connection (owned).
class Connection {
 public:
  /// Opens (or creates, when `create`) `path`; sets WAL, foreign keys and a busy timeout.
  Connection(const std::filesystem::path& path, bool create);
  sqlite3* get() const { return db_.get(); }
  const std::filesystem::path& path() const { return path_; }
  /// Runs one or more statements without results.
  void exec(const std::string& sql);

 private:
  std::filesystem::path path_;
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db_;
};

/// A prepared statement (owned); bind indices are 1-based, column indices 0-based.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, const char* value) { return bind(index, std::string(value)); }
  Statement& bind(int index, std::nullopt_t);
  template <class T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind(index, std::nullopt);
  }
  /// Steps once: true when a row is available.
  bool step();
  /// Steps to completion (statements without rows).
  void run();
  void reset();
  std::int64_t column_int(int i) const;
  double column_double(int i) const;
  std::string column_text(int i) const;
  bool column_is_null(int i) const;

 private:
  void check(int rc, const char* what) const;
  sqlite3* db_;
  std::string sql_;
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt_;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed without commit().
class Transaction {
 public:
  explicit Transaction(Connection& db);
  ~Transaction();
  void commit();

 private:
  Connection& db_;
  bool done_ = false;
};

}  // namespace autoexp::experimenter::internal
