// A read-only view of a campaign archive for the commands a researcher runs the morning
// after (report, ask, replay, export-campaign): campaigns with provenance, their episodes
// joined with the recorder's memories (success, simulated duration, failures by class),
// model versions, and the RTP naming conventions the questions rely on.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "recorder/query.h"

namespace autoexp::experimenter {

/// Bad input to a morning command (unknown archive, campaign, episode, object, ...): the
/// message is one line naming what was asked and what exists. The CLI exits with 2.
class AskError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// RTP names the generalized plans annotate (issue 7) and the questions read. Lookups
/// compare names case-insensitively with '-' and '_' equal ("object-type" == "object_type").
inline constexpr const char* kObjectTypeRtp = "object_type";
inline constexpr const char* kLocationRtp = "location";
inline constexpr const char* kArmRtp = "arm";
/// Pose RTP of a grasp: the robot base in the frame of the object (x, y metres; yaw from
/// the quaternion). Any pose RTP whose name contains "relative" is accepted too.
inline constexpr const char* kRelativeBasePoseRtp = "base_pose_relative";
/// Child frames of the robot base in the transforms table, in order of preference.
inline constexpr std::string_view kBaseFrames[] = {"base_footprint", "base_link", "robot_base",
                                                   "base"};

/// True when two parameter names are the same up to case and '-' vs '_'.
bool same_parameter_name(std::string_view a, std::string_view b);
/// The active parameter (own first, then nearest ancestor) named `name`, or nullptr.
const recorder::ActiveParameter* find_parameter(
    const std::vector<recorder::ActiveParameter>& active, std::string_view name);
/// The relative base pose among `active`: kRelativeBasePoseRtp, else the first pose whose
/// name contains "relative"; nullptr when there is none.
const recorder::ActiveParameter* find_relative_pose(
    const std::vector<recorder::ActiveParameter>& active);
/// Rotation about z of a unit quaternion, radians.
double yaw_of(const recorder::Pose& pose);
/// A nominal/number/bool parameter as display text ("" for nullptr).
std::string parameter_text(const recorder::ActiveParameter* parameter);

/// A campaign row with its provenance.
struct CampaignInfo {
  std::int64_t id = 0;
  std::string name, experiment_file, experiment_text, experiment_sha256;
  nlohmann::json settings = nlohmann::json::object();
  std::uint64_t seed = 0;
  int episodes_planned = 0;
  std::optional<std::string> git_commit;
  std::optional<bool> git_dirty;
  std::string autoexp_version, mujoco_version, ompl_version, host, state;
  double created_at = 0;  ///< wall clock, s since epoch
  std::optional<double> finished_at;
};

/// An episode row joined with its memory.
struct EpisodeInfo {
  std::int64_t id = 0;  ///< episodes.id: the id every morning command takes
  std::int64_t campaign_id = 0;
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  nlohmann::json variance = nlohmann::json::object();
  std::string model_version;  ///< "" = batch 0 (no models yet)
  std::string status;         ///< run status (completed, timeout, ...)
  int attempts = 0;
  bool is_control = false;
  std::optional<std::int64_t> control_of;
  std::optional<double> started_at, ended_at;  ///< wall clock
  std::string task_outcome;                    ///< the worker's outcome text
  std::string failure_detail;
  std::optional<std::int64_t> em_episode_id;  ///< the memory, when ingested
  // From the memory:
  std::int64_t task_count = 0;
  std::optional<double> duration_sim;  ///< simulated s from first context start to end
  /// True when the run completed and the worker's outcome is "success" (without an
  /// outcome: every top-level context of the memory succeeded).
  bool success = false;
  std::map<std::string, std::int64_t> failures;  ///< failures thrown, by class
  /// Tasks the episode placed of those it had (the memory's "tasks-placed" "k/n"; 0/0 when
  /// the worker did not record it).
  std::int64_t tasks_placed = 0, tasks_total = 0;
};

/// A model_versions row and what its directory holds.
struct ModelVersionInfo {
  std::int64_t id = 0;
  std::string version, directory, status, detail;
  double built_at = 0;
  std::int64_t source_episodes = 0;
};

/// The archive, opened read-only (nothing is ever written).
class AskArchive {
 public:
  /// Throws AskError when `path` does not exist or has no supervisor tables.
  explicit AskArchive(const std::filesystem::path& path);
  ~AskArchive();
  AskArchive(const AskArchive&) = delete;
  AskArchive& operator=(const AskArchive&) = delete;

  sqlite3* db() const { return db_.get(); }
  const std::filesystem::path& path() const { return path_; }
  /// True when the recorder's EM tables exist (some episode was ingested).
  bool has_memories() const { return has_memories_; }

  std::vector<CampaignInfo> campaigns() const;
  /// Campaign `id`, or the latest when nullopt; AskError lists the ids there are.
  CampaignInfo campaign(std::optional<std::int64_t> id) const;
  /// Every episode of a campaign, by index.
  std::vector<EpisodeInfo> episodes(std::int64_t campaign_id) const;
  /// Episode `id` (episodes.id); AskError when missing (names the valid range).
  EpisodeInfo episode(std::int64_t id) const;
  std::vector<ModelVersionInfo> model_versions(std::optional<std::int64_t> campaign_id) const;

  /// Task instances (recorder/query.h) of the campaign's ingested memories; all task types
  /// when `task_type` is empty. Open contexts are skipped.
  std::vector<recorder::TaskInstance> instances(std::int64_t campaign_id,
                                                const std::string& task_type = {}) const;
  /// memory id → episode, for the campaign's ingested episodes.
  std::map<std::int64_t, EpisodeInfo> episodes_by_memory(std::int64_t campaign_id) const;

 private:
  void load_memory_facts(std::vector<EpisodeInfo>& episodes) const;
  std::filesystem::path path_;
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db_;
  bool has_memories_ = false;
};

/// Appends `separator` (unless `out` is empty) and `item` to `out`.
void join_to(std::string& out, std::string_view separator, std::string_view item);

/// Wilson score interval of `successes` in `n` trials at 95%: {low, high}; {0, 1} for n=0.
std::pair<double, double> wilson_interval(std::int64_t successes, std::int64_t n);

}  // namespace autoexp::experimenter
