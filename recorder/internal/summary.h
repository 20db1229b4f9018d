// The derived per-memory, per-task-type rows (em_task_summary) that make statistics over
// large archives fast: their encoding and their writing.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "recorder/episode_data.h"

namespace autoexp::recorder::internal {

/// Doubles as 8-byte little-endian IEEE-754 values, and back (a trailing partial value
/// is ignored).
std::string encode_doubles(const std::vector<double>& values);
void decode_doubles(std::string_view bytes, std::vector<double>& out);

/// Failure counts by class as the failures BLOB of em_task_summary, and back (appending).
std::string encode_failure_counts(const std::map<std::string, std::int64_t>& counts);
void decode_failure_counts(std::string_view bytes, std::map<std::string, std::int64_t>& out);

/// One em_task_summary row in the making.
struct TaskSummary {
  std::int64_t occurrences = 0;
  std::vector<double> durations;  // of the contexts that ended, in id order
  std::map<std::string, std::int64_t> failures;
};
/// Per task type.
using Summary = std::map<std::string, TaskSummary>;

/// The summary of a memory held in memory.
Summary summarize(const EpisodeData& data);

/// Writes the em_task_summary rows of memory `episode_id` and marks it summarized.
/// Throws RecorderError.
void store_summary(sqlite3* db, std::int64_t episode_id, const Summary& summary);

}  // namespace autoexp::recorder::internal
