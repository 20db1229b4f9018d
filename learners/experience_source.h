// Which memories of a campaign archive a model version learns from — all of them, one
// campaign, or that campaign's episodes before an index (the supervisor's batches) — and
// what the learners read of them: every finished task instance with its active parameters
// (recorder/query.h) and the whole memories (task trees, failures) for the structural models.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "recorder/episode_data.h"
#include "recorder/query.h"
#include "recorder/value.h"

namespace autoexp::learners {

/// A bad archive or selection; what() reads "ARCHIVE: what is wrong".
class ExperienceError : public std::runtime_error {
 public:
  ExperienceError(const std::string& archive, const std::string& message)
      : std::runtime_error(archive + ": " + message) {}
};

/// What to learn from.
struct ExperienceSelection {
  /// Only this campaign's episodes (campaigns.id of the supervisor's tables); all memories
  /// of the archive when unset.
  std::optional<std::int64_t> campaign;
  /// Only episodes with episode_index < this (requires `campaign`).
  std::optional<std::int64_t> until_episode;
  /// Parameter kinds that count as RTPs; empty = automatic: RTPs, or call arguments when no
  /// selected memory has any RTP (memories imported from the thesis tools, whose plan
  /// parameters OBJECT, LOCATION, DESTINATION are arguments).
  std::vector<recorder::ParameterKind> kinds;
};

/// One selected memory.
struct SourceEpisode {
  std::int64_t em_episode_id = 0;             ///< em_episodes.id
  std::string source_key;                     ///< em_episodes.source_key
  std::optional<std::int64_t> episode_index;  ///< supervisor's episode index, if any
  bool is_control = false;                    ///< a control re-run of a batch-0 seed
  std::string model_version;                  ///< models the episode ran with ("" = none)
};

/// Everything the learners read, in a deterministic order.
struct ExperienceSet {
  ExperienceSelection selection;
  /// The kinds actually used (selection.kinds resolved).
  std::vector<recorder::ParameterKind> kinds;
  /// Complete memories selected, by em_episodes.id. Memories of killed workers are skipped.
  std::vector<SourceEpisode> episodes;
  /// Every ended task context of those memories, ordered by (episode, context id); own and
  /// inherited parameters are restricted to `kinds`.
  std::vector<recorder::TaskInstance> instances;
  /// The whole memories, same order as `episodes`.
  std::vector<recorder::EpisodeData> memories;
  /// Memories the selection named but that were skipped (incomplete, or not ingested).
  std::int64_t skipped_episodes = 0;
};

/// Reads the selection from the archive at `path` (opened read-only: the supervisor may be
/// writing it). Throws ExperienceError for a missing or malformed archive, an unknown
/// campaign, --until-episode without a campaign, or an archive without EM tables.
ExperienceSet load_experience(const std::string& path, const ExperienceSelection& selection);

/// "rtp,argument" style names of kinds.
std::string kinds_text(const std::vector<recorder::ParameterKind>& kinds);

}  // namespace autoexp::learners
