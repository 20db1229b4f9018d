// `autoexp ask`: the thesis's high-level questions (3.2, 5.6, 7.2) answered from SQL over
// the task trees of a campaign archive. Each answer is a JSON value (what --json prints);
// format_answer turns it into readable text.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experimenter/ask_archive.h"

namespace CLI {
class App;
}

namespace autoexp::experimenter {

/// What every question is asked about.
struct AskScope {
  std::optional<std::int64_t> campaign;  ///< default: the latest campaign
  std::string task;                      ///< task type to look at ("" = the question's default)
};

/// "What are good spots to stand at for grasping objects of TYPE (from LOC)?": the grasp
/// task's base poses relative to the object (RTP base_pose_relative) clustered (K-means,
/// silhouette), each spot with centre (x, y m; yaw deg), spread, attempts and success rate
/// with a Wilson 95% interval, best first. Default task: the type that records relative
/// base poses most often. AskError for an unknown object type or location (lists known).
nlohmann::json ask_where_to_stand(const AskArchive& archive, const AskScope& scope,
                                  const std::string& object_type,
                                  const std::optional<std::string>& location);

/// "Which objects are especially difficult to grasp with which arm from where?": failure
/// rates of the task grouped by the given dimensions (object, location, arm, or any RTP
/// name), with attempts, failures by class and Wilson intervals, hardest first. Default
/// task: as for where-to-stand. Groups with fewer than `min_attempts` are left out.
nlohmann::json ask_hardest(const AskArchive& archive, const AskScope& scope,
                           const std::vector<std::string>& dimensions, int min_attempts = 1);

/// "Where were objects of TYPE found?": successful searches (task type with an own location
/// RTP whose name says search/find/perceive; override with scope.task) by location, overall
/// and by each task-variance dimension of the episode (the context).
nlohmann::json ask_where_found(const AskArchive& archive, const AskScope& scope,
                               const std::string& object_type);

/// A narrative of episode `episode_id` (episodes.id): each task in order with its
/// parameters, duration and outcome, failures thrown and who caught, rethrew or handled
/// them. `max_depth` < 0 = all levels.
nlohmann::json ask_what_happened(const AskArchive& archive, std::int64_t episode_id,
                                 int max_depth = -1);

/// The failure chain of every failed task of an episode: from the top-most failed context
/// down to the failures thrown at the bottom, with each catch and rethrow; plus failures
/// that were caught and recovered from.
nlohmann::json ask_why_failed(const AskArchive& archive, std::int64_t episode_id);

/// Readable text of any answer above (dispatches on its "question" field).
std::string format_answer(const nlohmann::json& answer);

/// Registers `autoexp ask QUESTION ...` (where-to-stand, hardest, where-found, what-happened,
/// why-failed), each with --json.
void add_ask_command(CLI::App& app);

}  // namespace autoexp::experimenter
