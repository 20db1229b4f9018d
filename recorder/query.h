// The learners' view of an archive: every instance of a task type with its own parameters,
// the parameters active in its ancestors (thesis 5.5.1: "active RTPs handed down from
// parent nodes"), its outcome class and its duration.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recorder/value.h"

namespace autoexp::recorder {

/// Outcome class of a failed context that recorded no failure class.
inline constexpr const char* kUnnamedFailure = "Failure";

/// A parameter as seen from one task instance.
struct ActiveParameter {
  ParameterKind kind = ParameterKind::kRtp;
  std::string name;
  Value value;
  std::int64_t context_id = 0;  // the context that annotated it
  std::string task_type;        // that context's task type
  int depth = 0;                // 0: the instance itself, 1: its parent, 2: grandparent, ...
};

/// One task context of the requested type.
struct TaskInstance {
  std::int64_t episode_id = 0;  // em_episodes.id
  std::int64_t context_id = 0;  // id within the memory
  std::string task_type;
  std::vector<std::string> path;           // task types from the top-level context down to
                                           // this one (inclusive)
  std::vector<ActiveParameter> own;        // its own parameters, in annotation order
  std::vector<ActiveParameter> inherited;  // ancestors' parameters that were annotated before
                                           // this context began: nearest ancestor first, each
                                           // ancestor's in annotation order
  std::string outcome;                     // kSuccessOutcome, the failure class, or "" if the
                                           // context never ended (killed worker)
  double start_sim = 0;                    // simulated seconds
  std::optional<double> duration_s;        // end - start, simulated seconds; nullopt if open
};

/// What to fetch.
struct TaskQuery {
  /// Task type (taskContext) to return; "" returns every context.
  std::string task_type;
  /// Memories to search (em_episodes.id); empty searches all.
  std::vector<std::int64_t> episodes;
  /// Which parameters count. RTPs by default; memories imported from the thesis tools
  /// carry their plan parameters as kArgument (OWL "parameter-X").
  std::vector<ParameterKind> kinds = {ParameterKind::kRtp};
  /// Memories whose worker died while recording are skipped unless this is true.
  bool include_incomplete_episodes = false;
  /// Contexts that never ended are skipped unless this is true.
  bool include_open_contexts = false;
};

/// All matching instances, ordered by (episode_id, context_id). Throws RecorderError when
/// `db` has no EM tables.
std::vector<TaskInstance> query_task_instances(sqlite3* db, const TaskQuery& query);

/// The instance's parameters with shadowing applied: its own first (annotation order; a
/// later annotation of the same name replaces an earlier one in place), then inherited
/// ones whose name is not yet present, nearest ancestor first.
std::vector<ActiveParameter> active_parameters(const TaskInstance& instance);

/// A task type and how often it occurs.
struct TaskTypeCount {
  std::string task_type;
  std::int64_t occurrences = 0;
};

/// Every task type in `db` with its number of contexts, by name.
std::vector<TaskTypeCount> list_task_types(sqlite3* db);

}  // namespace autoexp::recorder
