// The episodic-memory recording API (thesis Table 5.1) that robot plans call: task contexts
// as RAII scopes, typed parameters, designators, failures thrown/caught/rethrown, objects,
// images, throttled transforms and metadata. Calls only enqueue; a background writer
// stores them in episode.db in transactions.
#pragma once

#include <atomic>
#include <concepts>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "recorder/recorder_options.h"
#include "recorder/value.h"

namespace autoexp::recorder {

namespace internal {
class EventQueue;
class EpisodeWriter;
struct Event;
}  // namespace internal

/// Id of a task context within its memory (1, 2, ... in begin order).
struct ContextId {
  std::int64_t value = 0;
  bool operator==(const ContextId&) const = default;
};
/// Id of a designator within its memory.
struct DesignatorId {
  std::int64_t value = 0;
  bool operator==(const DesignatorId&) const = default;
};
/// Id of a failure instance within its memory.
struct FailureId {
  std::int64_t value = 0;
  bool operator==(const FailureId&) const = default;
};

/// A parameter value as the plan writes it: any arithmetic type (stored as a number), bool,
/// text (nominal) or Pose. Exists so that rtp("arm", "left") is a nominal, not a bool.
class ValueArg {
 public:
  template <typename T>
  requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) ValueArg(T number)
      : value_(static_cast<double>(number)) {}
  ValueArg(bool flag) : value_(flag) {}
  ValueArg(const char* text) : value_(std::string(text)) {}
  ValueArg(std::string_view text) : value_(std::string(text)) {}
  ValueArg(std::string text) : value_(std::move(text)) {}
  ValueArg(Pose pose) : value_(std::move(pose)) {}
  ValueArg(Value value) : value_(std::move(value)) {}
  Value take() && { return std::move(value_); }

 private:
  Value value_;
};

class Recorder;

/// An open task context. Ends when destroyed: with success on normal scope exit; when an
/// exception unwinds the scope, with the failure class of the newest failure added (or
/// rethrown) in it or below it and not caught since, or "UnhandledException" if there is
/// none. succeed()/fail()/end() end it explicitly. Ending a context first ends its open
/// children (with failure class "Aborted"). Move-only; use on the recorder's plan thread;
/// must not outlive its Recorder.
class ContextScope {
 public:
  ContextScope(ContextScope&& other) noexcept;
  ContextScope& operator=(ContextScope&&) = delete;
  ContextScope(const ContextScope&) = delete;
  ~ContextScope();

  ContextId id() const { return id_; }
  /// True until this context ended (explicitly, by its scope or because its parent ended).
  bool is_open() const;

  /// annotate-parameter on this context.
  ContextScope& rtp(std::string_view name, ValueArg value);
  ContextScope& argument(std::string_view name, ValueArg value);
  ContextScope& result(std::string_view name, ValueArg value);
  ContextScope& annotate(ParameterKind kind, std::string_view name, ValueArg value);

  /// add-designator: records `body` (a nested key/value tree) as a new designator used by
  /// this context for `purpose` (perceptionRequest, perceptionResult, ...).
  DesignatorId add_designator(nlohmann::json body, std::string_view purpose,
                              std::string_view owl_class = "CRAMDesignator");
  /// Attaches an already recorded designator to this context for `purpose`.
  void use_designator(DesignatorId designator, std::string_view purpose);
  /// add-failure: a failure of class `failure_class` thrown in this context.
  FailureId add_failure(std::string_view failure_class, std::string_view message = {});
  /// catch-failure: this context caught `failure` and tries to handle it.
  void catch_failure(FailureId failure);
  /// rethrow-failure: this context could not handle `failure` (caught before) and rethrows.
  void rethrow_failure(FailureId failure);
  /// add-object: an object this context used for `purpose` (objectActedOn, ...), with its
  /// KnowRob class and optional properties (JSON object: pose, extents, ...).
  void add_object(std::string_view name, std::string_view object_type,
                  std::string_view purpose = "objectActedOn", nlohmann::json properties = {});
  /// add-image: an image file (path as you want it stored) taken by `camera` now.
  void add_image(std::string_view file, std::string_view camera);

  /// Begins a child context; this must be the innermost open context.
  ContextScope child(std::string_view task_type, std::string_view owl_class = "CRAMAction");

  /// Ends with success.
  void succeed();
  /// add_failure(failure_class, message) and ends with that failure class.
  FailureId fail(std::string_view failure_class, std::string_view message = {});
  /// Ends with the given result; failure_class is ignored on success.
  void end(bool success, std::string_view failure_class = {});

 private:
  friend class Recorder;
  ContextScope(Recorder* recorder, ContextId id);
  Recorder* recorder_;
  ContextId id_;
  int uncaught_at_begin_;
};

/// Records episodic memories into one episode.db. Construction creates the file (EM schema,
/// WAL journal) and the first memory synchronously, so a bad path throws here; every
/// recording call afterwards only stamps the event with the injected clock and wall time
/// and queues it (blocking only while the queue is full). A background thread commits
/// batches at least every commit_period, so a SIGKILLed process leaves a readable file
/// whose memory is flagged incomplete; finish() (or the destructor) marks it complete and
/// turns the file into a single self-contained database (journal mode DELETE).
///
/// Thread use: call from one plan thread at a time (the "current context" is the innermost
/// open one of that thread). Errors of the writer (disk full, ...) are rethrown as
/// RecorderError by the next call.
class Recorder {
 public:
  /// Throws RecorderError when the file cannot be created or already holds
  /// options.source_key; std::invalid_argument when options.clock is empty.
  explicit Recorder(RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// begin-context: a new context of `task_type` inside the innermost open context (or at
  /// top level). `owl_class` is its KnowRob class in OWL exports.
  ContextScope begin_context(std::string_view task_type, std::string_view owl_class = "CRAMAction");
  /// end-context by id (see ContextScope::end); ends the open children of `context` first.
  void end_context(ContextId context, bool success, std::string_view failure_class = {});
  /// The innermost open context; throws std::logic_error when none is open.
  ContextId current_context() const;
  /// True while `context` is open.
  bool is_open(ContextId context) const;

  /// The calls of ContextScope, applied to context `context`.
  void annotate(ContextId context, ParameterKind kind, std::string_view name, ValueArg value);
  DesignatorId add_designator(ContextId context, nlohmann::json body, std::string_view purpose,
                              std::string_view owl_class = "CRAMDesignator");
  void use_designator(ContextId context, DesignatorId designator, std::string_view purpose);
  FailureId add_failure(ContextId context, std::string_view failure_class,
                        std::string_view message = {});
  void catch_failure(ContextId context, FailureId failure);
  void rethrow_failure(ContextId context, FailureId failure);
  void add_object(ContextId context, std::string_view name, std::string_view object_type,
                  std::string_view purpose = "objectActedOn", nlohmann::json properties = {});
  void add_image(ContextId context, std::string_view file, std::string_view camera);

  /// Convenience: annotate the innermost open context.
  void rtp(std::string_view name, ValueArg value);

  /// equate-designators: `later` describes the same entity as `earlier`.
  void equate_designators(DesignatorId earlier, DesignatorId later);

  /// A transform sample: `child_frame`'s pose in pose.frame (metres, unit quaternion) now.
  /// Stored only if it passes the tf throttle (RecorderOptions::throttle).
  void record_transform(std::string_view child_frame, const Pose& pose);

  /// set-meta-data: key/value of the current memory (replaces an earlier value).
  void set_metadata(std::string_view key, std::string_view value);
  /// The task outcome as the worker sees it (metadata "outcome"), e.g. "success",
  /// "failed: ObjectNotFound"; ingest reports it to the supervisor.
  void set_outcome(std::string_view outcome) { set_metadata("outcome", outcome); }

  /// start-new-experiment: ends open contexts ("Aborted"), closes the current memory as
  /// complete and starts a new one named `source_key` in the same file.
  void start_new_episode(std::string_view source_key);

  /// Blocks until everything recorded so far is committed; rethrows writer errors.
  void flush();

  /// export-planlog: flushes, then writes episode.owl, episode.dot, tf.json and
  /// logged_designators.json of the current memory into `directory` (created if missing).
  void export_files(const std::filesystem::path& directory);

  /// Ends open contexts ("Aborted"), marks the memory complete, commits, stops the writer
  /// and closes the file. Idempotent; recording calls afterwards throw std::logic_error.
  void finish();

  /// The episode file.
  const std::filesystem::path& episode_db() const { return options_.episode_db; }

 private:
  friend class ContextScope;
  struct Open {
    std::int64_t id;
    std::int64_t children = 0;
    std::int64_t pending_failure = 0;  // newest failure in flight here, 0 = none
  };

  void push(internal::Event&& event, bool urgent = false);
  const std::string* intern(std::string_view name);
  double sim_now() const;
  const Open& open_context(ContextId context) const;
  Open& open_context(ContextId context);
  void end_open_contexts();
  void end_unwinding(ContextId context) noexcept;
  void reset_counters();
  void writer_loop();
  void check_running() const;

  RecorderOptions options_;
  std::unique_ptr<internal::EventQueue> queue_;
  std::unique_ptr<internal::EpisodeWriter> writer_;
  std::thread thread_;
  bool finished_ = false;

  // Plan-thread state of the current memory.
  std::vector<Open> stack_;
  std::int64_t top_level_children_ = 0;
  std::int64_t next_context_ = 1;
  std::int64_t next_parameter_ = 1;
  std::int64_t next_designator_ = 1;
  std::int64_t next_designator_use_ = 1;
  std::int64_t next_failure_ = 1;
  std::int64_t next_failure_handling_ = 1;
  std::int64_t next_object_ = 1;
  std::int64_t next_image_ = 1;
  std::vector<std::string> failure_classes_;  // by failure id - 1

  // Names shared with the writer thread: only this thread inserts, and inserting never
  // moves an element, so the writer may read the strings it was handed at any time.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_set<std::string, NameHash, std::equal_to<>> names_;

  // Writer-thread error, rethrown on the plan thread.
  std::atomic<bool> writer_failed_{false};
  mutable std::mutex error_mutex_;
  std::exception_ptr writer_error_;
};

}  // namespace autoexp::recorder
