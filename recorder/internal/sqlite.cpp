// SQLite RAII helpers: opening, statements, savepoints, errors as RecorderError.
#include "recorder/internal/sqlite.h"

#include <fmt/format.h>

#include "recorder/error.h"

namespace autoexp::recorder::internal {

std::string database_name(sqlite3* db) {
  const char* name = sqlite3_db_filename(db, "main");
  return name ? std::string(name) : std::string();
}

void throw_sqlite_error(sqlite3* db, std::string_view what) {
  throw RecorderError(database_name(db), fmt::format("{}: {}", what, sqlite3_errmsg(db)));
}

DbHandle open_database(const std::filesystem::path& file, OpenMode mode) {
  std::error_code ec;
  if (mode != OpenMode::kCreate && !std::filesystem::exists(file, ec)) {
    throw RecorderError(file.string(), "does not exist");
  }
  int flags = SQLITE_OPEN_NOMUTEX;
  switch (mode) {
    case OpenMode::kReadOnly:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case OpenMode::kReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case OpenMode::kCreate:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, flags, nullptr);
  DbHandle db(raw);
  if (rc != SQLITE_OK) {
    throw RecorderError(
        file.string(), fmt::format("cannot open: {}", raw ? sqlite3_errmsg(raw) : "out of memory"));
  }
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, 10000);
  // Reading the schema catches "file is not a database" here rather than at first use.
  char* message = nullptr;
  if (sqlite3_exec(raw, "SELECT count(*) FROM sqlite_schema", nullptr, nullptr, &message) !=
      SQLITE_OK) {
    std::string text = message ? message : sqlite3_errmsg(raw);
    sqlite3_free(message);
    throw RecorderError(file.string(), fmt::format("cannot read: {}", text));
  }
  return db;
}

void exec(sqlite3* db, std::string_view sql) {
  std::string text(sql);
  char* message = nullptr;
  if (sqlite3_exec(db, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string detail = message ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    const auto first_line = text.substr(0, text.find('\n'));
    throw RecorderError(database_name(db), fmt::format("{} (in \"{}\")", detail, first_line));
  }
}

bool table_exists(sqlite3* db, std::string_view name) {
  Statement stmt(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?");
  stmt.bind(1, name);
  return stmt.step();
}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT,
                         &raw, nullptr) != SQLITE_OK) {
    throw_sqlite_error(db, fmt::format("cannot prepare \"{}\"", sql));
  }
  stmt_.reset(raw);
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_.get(), index, value) != SQLITE_OK) throw_sqlite_error(db_, "bind");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (sqlite3_bind_double(stmt_.get(), index, value) != SQLITE_OK) throw_sqlite_error(db_, "bind");
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  // An empty view may have a null data pointer, which SQLite would store as NULL.
  const char* data = value.data() ? value.data() : "";
  if (sqlite3_bind_text64(stmt_.get(), index, data, value.size(), SQLITE_TRANSIENT, SQLITE_UTF8) !=
      SQLITE_OK) {
    throw_sqlite_error(db_, "bind");
  }
  return *this;
}

Statement& Statement::bind_static(int index, std::string_view value) {
  const char* data = value.data() ? value.data() : "";
  if (sqlite3_bind_text64(stmt_.get(), index, data, value.size(), SQLITE_STATIC, SQLITE_UTF8) !=
      SQLITE_OK) {
    throw_sqlite_error(db_, "bind");
  }
  return *this;
}

Statement& Statement::bind(int index, const std::optional<double>& value) {
  return value ? bind(index, *value) : bind_null(index);
}

Statement& Statement::bind_null(int index) {
  if (sqlite3_bind_null(stmt_.get(), index) != SQLITE_OK) throw_sqlite_error(db_, "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string sql = sqlite3_sql(stmt_.get());
  const std::string message = sqlite3_errmsg(db_);
  sqlite3_reset(stmt_.get());
  throw RecorderError(database_name(db_),
                      fmt::format("{} (in \"{}\")", message, sql.substr(0, 60)));
}

void Statement::run() {
  step();
  sqlite3_reset(stmt_.get());
}

void Statement::reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::int64_t Statement::column_int64(int column) const {
  return sqlite3_column_int64(stmt_.get(), column);
}

double Statement::column_double(int column) const {
  return sqlite3_column_double(stmt_.get(), column);
}

std::string Statement::column_text(int column) const {
  const auto* text = sqlite3_column_text(stmt_.get(), column);
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  return text ? std::string(reinterpret_cast<const char*>(text), size) : std::string();
}

std::optional<double> Statement::column_optional_double(int column) const {
  if (column_is_null(column)) return std::nullopt;
  return column_double(column);
}

bool Statement::column_is_null(int column) const {
  return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL;
}

int Statement::column_type(int column) const { return sqlite3_column_type(stmt_.get(), column); }

namespace {

std::string values_clause(std::string_view head, int columns, int rows) {
  std::string row = "(";
  for (int c = 0; c < columns; ++c) row += c == 0 ? "?" : ",?";
  row += ")";
  std::string sql(head);
  for (int r = 0; r < rows; ++r) {
    if (r > 0) sql += ',';
    sql += row;
  }
  return sql;
}

}  // namespace

RowBatch::RowBatch(sqlite3* db, std::string_view insert_head, int columns, std::size_t total_rows,
                   int rows_per_statement)
    : columns_(columns),
      rows_per_statement_(rows_per_statement),
      multi_rows_(total_rows / static_cast<std::size_t>(rows_per_statement) *
                  static_cast<std::size_t>(rows_per_statement)),
      single_(db, values_clause(insert_head, columns, 1)) {
  if (multi_rows_ > 0) multi_.emplace(db, values_clause(insert_head, columns, rows_per_statement));
}

void RowBatch::next() {
  if (in_multi()) {
    ++done_;
    if (++position_ == rows_per_statement_) {
      multi_->run();
      position_ = 0;
    }
  } else {
    single_.run();
    ++done_;
  }
}

Savepoint::Savepoint(sqlite3* db, std::string name) : db_(db), name_(std::move(name)) {
  exec(db_, "SAVEPOINT " + name_);
}

Savepoint::~Savepoint() {
  if (!open_) return;
  // Roll back to the savepoint and drop it; errors here leave nothing better to do.
  const std::string sql = "ROLLBACK TO " + name_ + "; RELEASE " + name_;
  sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
}

void Savepoint::release() {
  exec(db_, "RELEASE " + name_);
  open_ = false;
}

ReadTransaction::ReadTransaction(sqlite3* db) : db_(db), owner_(sqlite3_get_autocommit(db) != 0) {
  if (owner_) exec(db_, "BEGIN");
}

ReadTransaction::~ReadTransaction() {
  if (owner_) sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
}

}  // namespace autoexp::recorder::internal
