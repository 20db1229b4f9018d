// Helpers shared by the recorder tests: scratch directories, a manual clock, small queries.
#pragma once

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "recorder/internal/sqlite.h"

namespace autoexp::recorder::test {

/// A fresh, empty directory under the system temp dir, removed on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() /
        ("autoexp-recorder-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Simulated time the test sets by hand.
struct ManualClock {
  double now = 0;
  auto function() {
    return [this] { return now; };
  }
};

/// First column of the first row of `sql` as integer.
inline long long query_int(sqlite3* db, const std::string& sql) {
  internal::Statement stmt(db, sql);
  stmt.step();
  return stmt.column_int64(0);
}

/// First column of the first row of `sql` as text.
inline std::string query_text(sqlite3* db, const std::string& sql) {
  internal::Statement stmt(db, sql);
  stmt.step();
  return stmt.column_text(0);
}

}  // namespace autoexp::recorder::test
