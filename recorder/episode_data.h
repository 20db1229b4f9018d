// One episodic memory held in memory: every row of the EM tables (recorder/schema.sql) that
// belongs to it. Loaded from and stored to any file with that schema (episode.db or the
// campaign archive); the OWL importer produces it and the exporters consume it.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "recorder/value.h"

namespace autoexp::recorder {

/// Outcome class of a successful context (thesis Table 5.2 "Success").
inline constexpr const char* kSuccessOutcome = "Success";
/// Failure class of a context that was still open when its parent ended.
inline constexpr const char* kAbortedFailure = "Aborted";

/// A task context (node of the task tree). Times in simulated seconds unless *_wall.
struct ContextRecord {
  std::int64_t id = 0;         // 1, 2, ... in begin order (depth-first pre-order)
  std::int64_t parent_id = 0;  // 0 for a top-level context
  std::int64_t sibling_index = 0;
  std::string task_type;
  std::string owl_class = "CRAMAction";
  double start_sim = 0;
  std::optional<double> end_sim;  // nullopt while open
  std::optional<double> start_wall, end_wall;
  std::optional<bool> success;  // nullopt while open
  std::string failure_class;    // "" unless success == false
  std::string individual;       // OWL name, "" = derived on export
};

/// An annotated parameter of a context.
struct ParameterRecord {
  std::int64_t context_id = 0;
  std::int64_t seq = 0;  // annotation order within the memory, from 1
  ParameterKind kind = ParameterKind::kRtp;
  std::string name;
  Value value;
  std::int64_t latest_context = 0;  // highest context id begun at annotation time
  std::optional<double> time_sim, time_wall;
};

/// A designator: a nested key/value tree kept as JSON text.
struct DesignatorRecord {
  std::int64_t id = 0;
  std::string owl_class = "CRAMDesignator";
  std::string body = "{}";
  std::optional<double> time_sim, time_wall;
  std::string individual;
};

/// A designator attached to a context with a purpose.
struct DesignatorUseRecord {
  std::int64_t seq = 0;
  std::int64_t designator_id = 0;
  std::int64_t context_id = 0;
  std::string purpose;
  std::optional<double> time_sim, time_wall;
};

/// Two designators equated: `later_id` describes the same thing as `earlier_id`.
struct DesignatorLinkRecord {
  std::int64_t earlier_id = 0;
  std::int64_t later_id = 0;
  std::optional<double> time_sim, time_wall;
};

/// A failure thrown in a context.
struct FailureRecord {
  std::int64_t id = 0;
  std::int64_t context_id = 0;
  std::string failure_class;
  std::string message;
  std::optional<double> time_sim, time_wall;
  std::string individual;
};

/// What a context did with a failure.
enum class FailureAction { kCaught, kRethrown };

/// One catch or rethrow of a failure by a context.
struct FailureHandlingRecord {
  std::int64_t seq = 0;
  std::int64_t failure_id = 0;
  std::int64_t context_id = 0;
  FailureAction action = FailureAction::kCaught;
  std::optional<double> time_sim, time_wall;
};

/// An object attached to a context with a purpose (objectActedOn, ...).
struct ObjectRecord {
  std::int64_t seq = 0;
  std::int64_t context_id = 0;
  std::string purpose;
  std::string name;
  std::string object_type;
  std::string properties = "{}";  // JSON object
  std::optional<double> time_sim, time_wall;
  std::string individual;
};

/// A camera image file taken while a context ran.
struct ImageRecord {
  std::int64_t seq = 0;
  std::int64_t context_id = 0;
  std::string file;
  std::string camera;
  std::optional<double> time_sim, time_wall;
  std::string individual;
};

/// A stored (throttled) transform: child_frame_id's pose in pose.frame at time_sim.
struct TransformRecord {
  std::int64_t seq = 0;
  std::string child_frame_id;
  Pose pose;  // pose.frame = parent frame id
  double time_sim = 0;
  std::optional<double> time_wall;
};

/// One whole memory. Vectors are in table key order (ids, seq).
struct EpisodeData {
  std::string source_key;
  std::string origin;
  bool complete = false;
  std::string outcome;
  std::string individual;
  std::optional<double> start_sim, end_sim, start_wall, end_wall;
  std::vector<std::pair<std::string, std::string>> metadata;  // sorted by key
  std::vector<ContextRecord> contexts;                        // by id
  std::vector<ParameterRecord> parameters;                    // by seq
  std::vector<DesignatorRecord> designators;                  // by id
  std::vector<DesignatorUseRecord> designator_uses;           // by seq
  std::vector<DesignatorLinkRecord> designator_links;
  std::vector<FailureRecord> failures;                  // by id
  std::vector<FailureHandlingRecord> failure_handling;  // by seq
  std::vector<ObjectRecord> objects;                    // by seq
  std::vector<ImageRecord> images;                      // by seq
  std::vector<TransformRecord> transforms;              // by seq
};

/// Summary row of em_episodes.
struct EpisodeSummary {
  std::int64_t id = 0;
  std::string source_key;
  std::string origin;
  bool complete = false;
  std::string outcome;
  std::optional<double> start_sim, end_sim;
  std::int64_t task_count = 0;
  std::int64_t failure_count = 0;
};

/// All memories in `db`, by id. Throws RecorderError when `db` has no EM tables.
std::vector<EpisodeSummary> list_episodes(sqlite3* db);

/// Reads memory `episode_id` from `db`. Throws RecorderError when it does not exist or a
/// row is malformed (the message names the table and row).
EpisodeData load_episode(sqlite3* db, std::int64_t episode_id);

/// Checks that `data` is a consistent memory: contexts numbered 1..n, parents begun before
/// their children, sibling order dense, references (parameters, uses, failures, ...) naming
/// existing contexts, designators and failures. Throws RecorderError(`file`, what is wrong).
void validate_episode(const EpisodeData& data, const std::string& file);

/// Writes `data` as a new memory with data.source_key into `db` (which must have the EM
/// tables), inside a SAVEPOINT: on error nothing is written. Returns the new em_episodes.id.
/// task_count and failure_count are taken from the data. Does not check for duplicates of
/// source_key (the UNIQUE constraint does).
std::int64_t store_episode(sqlite3* db, const EpisodeData& data);

/// em_episodes.id of the memory with `source_key`, or nullopt.
std::optional<std::int64_t> find_episode(sqlite3* db, const std::string& source_key);

}  // namespace autoexp::recorder
