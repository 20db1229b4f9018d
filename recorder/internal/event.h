// The records the plan thread hands to the background writer, one struct per Table 5.1 call.
// Ids are assigned by the plan-thread side so that callers never wait for the database.
// Names that repeat (task types, classes, parameter names, purposes, frames) travel as
// pointers into the recorder's name table (Recorder::intern), which outlives the writer.
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "recorder/episode_data.h"
#include "recorder/value.h"

namespace autoexp::recorder::internal {

/// Simulated and wall-clock time of an event (seconds).
struct Stamp {
  double sim = 0;
  double wall = 0;
};

struct EpisodeBegin {
  std::string source_key;
};
struct EpisodeEnd {};
struct ContextBegin {
  std::int64_t id, parent_id, sibling_index;
  const std::string* task_type;
  const std::string* owl_class;
};
struct ContextEnd {
  std::int64_t id;
  bool success;
  std::string failure_class;
};
struct Parameter {
  std::int64_t context_id, seq, latest_context;
  ParameterKind kind;
  const std::string* name;
  Value value;
};
struct Designator {
  std::int64_t id;
  const std::string* owl_class;
  nlohmann::json body;
};
struct DesignatorUse {
  std::int64_t seq, designator_id, context_id;
  const std::string* purpose;
};
struct DesignatorLink {
  std::int64_t earlier_id, later_id;
};
struct Failure {
  std::int64_t id, context_id;
  std::string failure_class, message;
};
struct FailureHandling {
  std::int64_t seq, failure_id, context_id;
  FailureAction action;
};
struct Object {
  std::int64_t seq, context_id;
  std::string purpose, name, object_type;
  nlohmann::json properties;
};
struct Image {
  std::int64_t seq, context_id;
  std::string file, camera;
};
struct Transform {
  const std::string* child_frame_id;
  Pose pose;
};
struct Metadata {
  std::string key, value;
};
/// Commit everything before this event, then fulfil the promise (set_exception on error).
struct Flush {
  std::shared_ptr<std::promise<void>> done;
};

using Payload = std::variant<EpisodeBegin, EpisodeEnd, ContextBegin, ContextEnd, Parameter,
                             Designator, DesignatorUse, DesignatorLink, Failure, FailureHandling,
                             Object, Image, Transform, Metadata, Flush>;

/// One queued record.
struct Event {
  Stamp stamp;
  Payload payload;
};

}  // namespace autoexp::recorder::internal
