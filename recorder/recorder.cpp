// Recorder and ContextScope: the plan-thread side of recording (ids, the open-context stack,
// in-flight failures) and the background writer thread.
#include "recorder/recorder.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "recorder/error.h"
#include "recorder/export.h"
#include "recorder/internal/episode_writer.h"
#include "recorder/internal/event_queue.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {

namespace {

constexpr const char* kUnhandledException = "UnhandledException";

double wall_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

// ---------------------------------------------------------------------------------------
// ContextScope

ContextScope::ContextScope(Recorder* recorder, ContextId id)
    : recorder_(recorder), id_(id), uncaught_at_begin_(std::uncaught_exceptions()) {}

ContextScope::ContextScope(ContextScope&& other) noexcept
    : recorder_(other.recorder_), id_(other.id_), uncaught_at_begin_(other.uncaught_at_begin_) {
  other.recorder_ = nullptr;
}

ContextScope::~ContextScope() {
  if (!recorder_ || !recorder_->is_open(id_)) return;
  if (std::uncaught_exceptions() > uncaught_at_begin_) {
    recorder_->end_unwinding(id_);
    return;
  }
  try {
    recorder_->end_context(id_, true);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoexp recorder: cannot end context %lld: %s\n",
                 static_cast<long long>(id_.value), e.what());
  }
}

bool ContextScope::is_open() const { return recorder_ && recorder_->is_open(id_); }

ContextScope& ContextScope::rtp(std::string_view name, ValueArg value) {
  return annotate(ParameterKind::kRtp, name, std::move(value));
}
ContextScope& ContextScope::argument(std::string_view name, ValueArg value) {
  return annotate(ParameterKind::kArgument, name, std::move(value));
}
ContextScope& ContextScope::result(std::string_view name, ValueArg value) {
  return annotate(ParameterKind::kResult, name, std::move(value));
}
ContextScope& ContextScope::annotate(ParameterKind kind, std::string_view name, ValueArg value) {
  recorder_->annotate(id_, kind, name, std::move(value));
  return *this;
}

DesignatorId ContextScope::add_designator(nlohmann::json body, std::string_view purpose,
                                          std::string_view owl_class) {
  return recorder_->add_designator(id_, std::move(body), purpose, owl_class);
}
void ContextScope::use_designator(DesignatorId designator, std::string_view purpose) {
  recorder_->use_designator(id_, designator, purpose);
}
FailureId ContextScope::add_failure(std::string_view failure_class, std::string_view message) {
  return recorder_->add_failure(id_, failure_class, message);
}
void ContextScope::catch_failure(FailureId failure) { recorder_->catch_failure(id_, failure); }
void ContextScope::rethrow_failure(FailureId failure) { recorder_->rethrow_failure(id_, failure); }
void ContextScope::add_object(std::string_view name, std::string_view object_type,
                              std::string_view purpose, nlohmann::json properties) {
  recorder_->add_object(id_, name, object_type, purpose, std::move(properties));
}
void ContextScope::add_image(std::string_view file, std::string_view camera) {
  recorder_->add_image(id_, file, camera);
}

ContextScope ContextScope::child(std::string_view task_type, std::string_view owl_class) {
  if (!(recorder_->current_context() == id_)) {
    throw std::logic_error("ContextScope::child: context is not the innermost open one");
  }
  return recorder_->begin_context(task_type, owl_class);
}

void ContextScope::succeed() { recorder_->end_context(id_, true); }

FailureId ContextScope::fail(std::string_view failure_class, std::string_view message) {
  const FailureId failure = recorder_->add_failure(id_, failure_class, message);
  recorder_->end_context(id_, false, failure_class);
  return failure;
}

void ContextScope::end(bool success, std::string_view failure_class) {
  recorder_->end_context(id_, success, failure_class);
}

// ---------------------------------------------------------------------------------------
// Recorder: construction, writer thread, shutdown

Recorder::Recorder(RecorderOptions options) : options_(std::move(options)) {
  if (!options_.clock) throw std::invalid_argument("RecorderOptions::clock is required");
  queue_ = std::make_unique<internal::EventQueue>(options_.queue_capacity);
  const internal::Stamp stamp{sim_now(), wall_now()};
  writer_ = std::make_unique<internal::EpisodeWriter>(options_.episode_db, options_.source_key,
                                                      options_.metadata, stamp, options_.throttle);
  thread_ = std::thread([this] { writer_loop(); });
}

Recorder::~Recorder() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoexp recorder: %s\n", e.what());
  }
}

void Recorder::writer_loop() {
  std::vector<internal::Event> batch;
  while (queue_->pop_all(batch, options_.commit_period)) {
    if (batch.empty()) continue;
    if (!writer_failed_.load(std::memory_order_relaxed)) {
      try {
        writer_->apply_batch(batch);
      } catch (...) {
        std::lock_guard lock(error_mutex_);
        writer_error_ = std::current_exception();
        writer_failed_.store(true);
      }
    } else {
      // The file is unusable; keep draining so that producers never block forever.
      for (auto& event : batch) {
        if (auto* flush = std::get_if<internal::Flush>(&event.payload)) {
          std::lock_guard lock(error_mutex_);
          flush->done->set_exception(writer_error_);
        }
      }
    }
    batch.clear();
  }
}

void Recorder::check_running() const {
  if (finished_) throw std::logic_error("Recorder: recording after finish()");
  if (writer_failed_.load(std::memory_order_relaxed)) {
    std::lock_guard lock(error_mutex_);
    std::rethrow_exception(writer_error_);
  }
}

void Recorder::push(internal::Event&& event, bool urgent) {
  check_running();
  queue_->push(std::move(event), urgent);
}

double Recorder::sim_now() const { return options_.clock(); }

const std::string* Recorder::intern(std::string_view name) {
  auto it = names_.find(name);
  if (it == names_.end()) it = names_.emplace(name).first;
  return &*it;
}

void Recorder::finish() {
  if (finished_) return;
  std::exception_ptr error;
  try {
    end_open_contexts();
    push(internal::Event{{sim_now(), wall_now()}, internal::EpisodeEnd{}});
    flush();
  } catch (...) {
    error = std::current_exception();
  }
  finished_ = true;
  queue_->close();
  if (thread_.joinable()) thread_.join();
  try {
    writer_->close();
  } catch (...) {
    if (!error) error = std::current_exception();
  }
  if (error) std::rethrow_exception(error);
}

void Recorder::flush() {
  auto done = std::make_shared<std::promise<void>>();
  auto future = done->get_future();
  push(internal::Event{{sim_now(), wall_now()}, internal::Flush{done}}, /*urgent=*/true);
  future.get();
}

void Recorder::export_files(const std::filesystem::path& directory) {
  flush();
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw RecorderError(directory.string(), "cannot create directory: " + ec.message());
  const auto db = internal::open_database(options_.episode_db, internal::OpenMode::kReadOnly);
  const auto episodes = list_episodes(db.get());
  const EpisodeData data = load_episode(db.get(), episodes.back().id);
  write_text_file(directory / "episode.owl", export_owl(data));
  write_text_file(directory / "episode.dot", export_dot(data));
  write_text_file(directory / "tf.json", export_tf_json(data));
  write_text_file(directory / "logged_designators.json", export_designators_json(data));
}

// ---------------------------------------------------------------------------------------
// Recorder: the task tree

ContextScope Recorder::begin_context(std::string_view task_type, std::string_view owl_class) {
  if (task_type.empty() || owl_class.empty()) {
    throw std::invalid_argument("begin_context: empty task type or class");
  }
  check_running();
  const std::int64_t id = next_context_++;
  std::int64_t parent = 0;
  std::int64_t sibling = 0;
  if (stack_.empty()) {
    sibling = top_level_children_++;
  } else {
    parent = stack_.back().id;
    sibling = stack_.back().children++;
  }
  stack_.push_back(Open{id});
  push(internal::Event{
      {sim_now(), wall_now()},
      internal::ContextBegin{id, parent, sibling, intern(task_type), intern(owl_class)}});
  return ContextScope(this, ContextId{id});
}

void Recorder::end_context(ContextId context, bool success, std::string_view failure_class) {
  check_running();
  open_context(context);  // throws when not open
  const internal::Stamp stamp{sim_now(), wall_now()};
  // Children still open were cut short by their parent's end.
  while (stack_.back().id != context.value) {
    push(internal::Event{stamp, internal::ContextEnd{stack_.back().id, false, kAbortedFailure}});
    stack_.pop_back();
  }
  const std::int64_t pending = stack_.back().pending_failure;
  stack_.pop_back();
  std::string cls;
  if (!success)
    cls = failure_class.empty() ? std::string(kUnhandledException) : std::string(failure_class);
  push(internal::Event{stamp, internal::ContextEnd{context.value, success, std::move(cls)}});
  // A failure in flight continues into the parent when this context failed.
  if (!success && pending != 0 && !stack_.empty()) stack_.back().pending_failure = pending;
}

void Recorder::end_unwinding(ContextId context) noexcept {
  try {
    const std::int64_t pending = open_context(context).pending_failure;
    const std::string cls = pending != 0
                                ? failure_classes_.at(static_cast<std::size_t>(pending - 1))
                                : std::string(kUnhandledException);
    end_context(context, false, cls);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoexp recorder: cannot end context %lld: %s\n",
                 static_cast<long long>(context.value), e.what());
  }
}

void Recorder::end_open_contexts() {
  if (stack_.empty()) return;
  const internal::Stamp stamp{sim_now(), wall_now()};
  while (!stack_.empty()) {
    push(internal::Event{stamp, internal::ContextEnd{stack_.back().id, false, kAbortedFailure}});
    stack_.pop_back();
  }
}

ContextId Recorder::current_context() const {
  if (stack_.empty()) throw std::logic_error("Recorder: no open task context");
  return ContextId{stack_.back().id};
}

bool Recorder::is_open(ContextId context) const {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
    if (it->id == context.value) return true;
  }
  return false;
}

const Recorder::Open& Recorder::open_context(ContextId context) const {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
    if (it->id == context.value) return *it;
  }
  throw std::logic_error("Recorder: context " + std::to_string(context.value) + " is not open");
}

Recorder::Open& Recorder::open_context(ContextId context) {
  return const_cast<Open&>(static_cast<const Recorder*>(this)->open_context(context));
}

// ---------------------------------------------------------------------------------------
// Recorder: annotations

void Recorder::annotate(ContextId context, ParameterKind kind, std::string_view name,
                        ValueArg value) {
  if (name.empty()) throw std::invalid_argument("annotate: empty parameter name");
  open_context(context);
  push(internal::Event{{sim_now(), wall_now()},
                       internal::Parameter{context.value, next_parameter_++, next_context_ - 1,
                                           kind, intern(name), std::move(value).take()}});
}

void Recorder::rtp(std::string_view name, ValueArg value) {
  annotate(current_context(), ParameterKind::kRtp, name, std::move(value));
}

DesignatorId Recorder::add_designator(ContextId context, nlohmann::json body,
                                      std::string_view purpose, std::string_view owl_class) {
  if (purpose.empty() || owl_class.empty()) {
    throw std::invalid_argument("add_designator: empty purpose or class");
  }
  open_context(context);
  const internal::Stamp stamp{sim_now(), wall_now()};
  const std::int64_t id = next_designator_++;
  push(internal::Event{stamp, internal::Designator{id, intern(owl_class), std::move(body)}});
  push(internal::Event{
      stamp, internal::DesignatorUse{next_designator_use_++, id, context.value, intern(purpose)}});
  return DesignatorId{id};
}

void Recorder::use_designator(ContextId context, DesignatorId designator,
                              std::string_view purpose) {
  if (purpose.empty()) throw std::invalid_argument("use_designator: empty purpose");
  open_context(context);
  if (designator.value < 1 || designator.value >= next_designator_) {
    throw std::logic_error("Recorder: unknown designator " + std::to_string(designator.value));
  }
  push(internal::Event{{sim_now(), wall_now()},
                       internal::DesignatorUse{next_designator_use_++, designator.value,
                                               context.value, intern(purpose)}});
}

void Recorder::equate_designators(DesignatorId earlier, DesignatorId later) {
  for (const auto id : {earlier.value, later.value}) {
    if (id < 1 || id >= next_designator_) {
      throw std::logic_error("Recorder: unknown designator " + std::to_string(id));
    }
  }
  push(internal::Event{{sim_now(), wall_now()},
                       internal::DesignatorLink{earlier.value, later.value}});
}

FailureId Recorder::add_failure(ContextId context, std::string_view failure_class,
                                std::string_view message) {
  if (failure_class.empty()) throw std::invalid_argument("add_failure: empty failure class");
  Open& open = open_context(context);
  const std::int64_t id = next_failure_++;
  failure_classes_.emplace_back(failure_class);
  open.pending_failure = id;
  push(internal::Event{
      {sim_now(), wall_now()},
      internal::Failure{id, context.value, std::string(failure_class), std::string(message)}});
  return FailureId{id};
}

void Recorder::catch_failure(ContextId context, FailureId failure) {
  Open& open = open_context(context);
  if (failure.value < 1 || failure.value >= next_failure_) {
    throw std::logic_error("Recorder: unknown failure " + std::to_string(failure.value));
  }
  if (open.pending_failure == failure.value) open.pending_failure = 0;
  push(internal::Event{{sim_now(), wall_now()},
                       internal::FailureHandling{next_failure_handling_++, failure.value,
                                                 context.value, FailureAction::kCaught}});
}

void Recorder::rethrow_failure(ContextId context, FailureId failure) {
  Open& open = open_context(context);
  if (failure.value < 1 || failure.value >= next_failure_) {
    throw std::logic_error("Recorder: unknown failure " + std::to_string(failure.value));
  }
  open.pending_failure = failure.value;
  push(internal::Event{{sim_now(), wall_now()},
                       internal::FailureHandling{next_failure_handling_++, failure.value,
                                                 context.value, FailureAction::kRethrown}});
}

void Recorder::add_object(ContextId context, std::string_view name, std::string_view object_type,
                          std::string_view purpose, nlohmann::json properties) {
  if (purpose.empty() || object_type.empty()) {
    throw std::invalid_argument("add_object: empty purpose or object type");
  }
  open_context(context);
  push(internal::Event{
      {sim_now(), wall_now()},
      internal::Object{next_object_++, context.value, std::string(purpose), std::string(name),
                       std::string(object_type), std::move(properties)}});
}

void Recorder::add_image(ContextId context, std::string_view file, std::string_view camera) {
  open_context(context);
  push(internal::Event{
      {sim_now(), wall_now()},
      internal::Image{next_image_++, context.value, std::string(file), std::string(camera)}});
}

void Recorder::record_transform(std::string_view child_frame, const Pose& pose) {
  push(internal::Event{{sim_now(), wall_now()}, internal::Transform{intern(child_frame), pose}});
}

void Recorder::set_metadata(std::string_view key, std::string_view value) {
  if (key.empty()) throw std::invalid_argument("set_metadata: empty key");
  push(internal::Event{{sim_now(), wall_now()},
                       internal::Metadata{std::string(key), std::string(value)}});
}

void Recorder::start_new_episode(std::string_view source_key) {
  if (source_key.empty()) throw std::invalid_argument("start_new_episode: empty source key");
  end_open_contexts();
  const internal::Stamp stamp{sim_now(), wall_now()};
  push(internal::Event{stamp, internal::EpisodeEnd{}});
  push(internal::Event{stamp, internal::EpisodeBegin{std::string(source_key)}});
  reset_counters();
}

void Recorder::reset_counters() {
  stack_.clear();
  top_level_children_ = 0;
  next_context_ = next_parameter_ = next_designator_ = next_designator_use_ = 1;
  next_failure_ = next_failure_handling_ = next_object_ = next_image_ = 1;
  failure_classes_.clear();
}

}  // namespace autoexp::recorder
