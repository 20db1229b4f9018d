// Test helper: a real recorder writing a temporary episode.db, and reading the memory back.
#pragma once

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "recorder/episode_data.h"
#include "recorder/recorder.h"

namespace autoexp::scenario::plans::test {

/// A fresh directory under the system temp directory, removed when destroyed (kept when
/// AUTOEXP_KEEP_TEST_DIRS is set).
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("autoexp-plans-" + name + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    if (std::getenv("AUTOEXP_KEEP_TEST_DIRS")) return;  // for looking at a failed episode
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A recorder on a temporary episode.db with a settable simulated clock.
class RecordedEpisode {
 public:
  explicit RecordedEpisode(const std::string& name) : dir_(name) {
    recorder::RecorderOptions options;
    options.episode_db = dir_.path() / "episode.db";
    options.clock = [this] { return now; };
    recorder_.emplace(std::move(options));
  }
  recorder::Recorder& recorder() { return *recorder_; }
  /// Finishes the recorder and loads the memory.
  recorder::EpisodeData finish() {
    recorder_->finish();
    sqlite3* raw = nullptr;
    const std::string file = (dir_.path() / "episode.db").string();
    if (sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      sqlite3_close(raw);
      throw std::runtime_error("cannot open " + file);
    }
    std::unique_ptr<sqlite3, int (*)(sqlite3*)> db(raw, sqlite3_close);
    const auto episodes = recorder::list_episodes(db.get());
    return recorder::load_episode(db.get(), episodes.back().id);
  }
  const std::filesystem::path& dir() const { return dir_.path(); }
  double now = 0;

 private:
  TempDir dir_;
  std::optional<recorder::Recorder> recorder_;
};

/// The context of type `task_type` (the n-th one, 0-based), or nullptr.
inline const recorder::ContextRecord* find_context(const recorder::EpisodeData& data,
                                                   const std::string& task_type, int n = 0) {
  for (const auto& c : data.contexts) {
    if (c.task_type == task_type && n-- == 0) return &c;
  }
  return nullptr;
}

/// Number of contexts of a type.
inline int count_contexts(const recorder::EpisodeData& data, const std::string& task_type) {
  int n = 0;
  for (const auto& c : data.contexts) n += c.task_type == task_type;
  return n;
}

/// A parameter of a context by name (the last one), or nullptr.
inline const recorder::ParameterRecord* find_parameter(const recorder::EpisodeData& data,
                                                       std::int64_t context,
                                                       const std::string& name) {
  const recorder::ParameterRecord* found = nullptr;
  for (const auto& p : data.parameters) {
    if (p.context_id == context && p.name == name) found = &p;
  }
  return found;
}

}  // namespace autoexp::scenario::plans::test
