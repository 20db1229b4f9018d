// The supervisor's side of the campaign archive (SQLite, WAL): campaigns, episodes,
// attempts and worker runs (experimenter/schema.sql). Only the supervisor writes it; every
// state change is one transaction, so a kill at any moment leaves a consistent archive.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experimenter/episode_runner.h"
#include "experimenter/provenance.h"

struct sqlite3;

namespace autoexp::experimenter {

namespace internal {
class Connection;
}

/// A campaign row.
struct CampaignRecord {
  std::int64_t id = 0;
  std::string name;
  std::string experiment_file;
  std::string experiment_text;
  std::string experiment_sha256;
  nlohmann::json settings = nlohmann::json::object();  ///< what identifies the campaign
  std::uint64_t seed = 0;
  int episodes_planned = 0;
  std::string state = "running";  ///< running | finished | stopped
  double created_at = 0;
};

/// An episode row (one per index of a campaign).
struct EpisodeRecord {
  std::int64_t id = 0;
  std::int64_t campaign_id = 0;
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  nlohmann::json variance = nlohmann::json::object();
  std::string status = "planned";
  int attempts = 0;
  int infrastructure_failures = 0;  ///< attempts that ended in timeout/crashed/setup-failed
  std::string model_version;
  bool is_control = false;
  std::int64_t control_of_index = -1;  ///< control episodes: the batch-0 index they re-run
};

/// A model build recorded in the archive.
struct ModelVersion {
  std::string version;
  int batch = 0;  ///< the first batch that may use it
  std::filesystem::path directory;
  int source_episodes = 0;
  std::string status;  ///< built | failed
  std::string detail;
};

/// What the recorder reports after copying an episode.db into the archive.
struct IngestOutcome {
  std::optional<std::int64_t> em_episode_id;
  std::string task_outcome;
  bool complete = false;
};

/// Copies `episode_db` into the archive inside the caller's open transaction (the recorder
/// plugs in here, see recorder/ingest.h); throws on a broken file. `source_key` identifies
/// the episode ("campaign C episode I") so that a re-ingest changes nothing.
using IngestFunction = std::function<IngestOutcome(
    sqlite3* archive, const std::filesystem::path& episode_db, const std::string& source_key)>;

/// Counts of one campaign, for `autoexp status` and the progress line.
struct CampaignStatus {
  CampaignRecord campaign;
  std::map<std::string, int> by_status;  ///< episode status → count
  int episodes = 0;
  int attempts = 0;
  int retried_episodes = 0;
  int duplicates = 0;  ///< episode indices run to a final result more than once (always 0)
  int ingested = 0;    ///< episodes whose episode.db is in the archive
  double first_start = 0, last_end = 0;
};

/// The archive file, thread-safe (one connection, one writer, a mutex around each call).
class Archive {
 public:
  /// Opens or creates `path` (and its directory) and its supervisor tables.
  explicit Archive(const std::filesystem::path& path, bool create = true);
  ~Archive();
  const std::filesystem::path& path() const { return path_; }
  /// The raw connection, for modules that add their own tables (recorder).
  sqlite3* handle();

  /// The most recent campaign of `name`, if any.
  std::optional<CampaignRecord> latest_campaign(const std::string& name);
  std::optional<CampaignRecord> campaign(std::int64_t id);
  std::vector<CampaignRecord> campaigns();

  /// Creates a campaign and all its planned episodes in one transaction; returns its id.
  std::int64_t create_campaign(CampaignRecord record, const Provenance& provenance,
                               const std::vector<EpisodeRecord>& episodes);

  /// Episodes still to run (planned, running, interrupted), by index.
  std::vector<EpisodeRecord> unfinished_episodes(std::int64_t campaign_id);

  /// Marks attempts left 'running' by a killed supervisor as interrupted; returns the
  /// process groups they had recorded (to be killed before resuming).
  std::vector<int> recover_interrupted(std::int64_t campaign_id);

  /// Starts an attempt: attempt row (running), episode running, attempts + 1. Returns the
  /// attempt id.
  std::int64_t begin_attempt(const EpisodeRecord& episode, int attempt,
                             const std::filesystem::path& episode_dir);
  /// Stores the live process groups of an attempt (JSON list).
  void set_process_groups(std::int64_t attempt_id, const std::vector<int>& groups);

  /// Ends an attempt in one transaction: attempt and worker rows; when `final`, the episode
  /// gets the attempt's status and, when `episode_db` exists and `ingest` is set, its
  /// memory is ingested in the same transaction. Not final: the episode goes back to
  /// 'planned' (retry) or 'interrupted' (supervisor stopping).
  void finish_attempt(const EpisodeRecord& episode, std::int64_t attempt_id,
                      const EpisodeResult& result, bool final,
                      const std::filesystem::path& episode_db, const IngestFunction& ingest);

  void set_campaign_state(std::int64_t campaign_id, const std::string& state);

  /// Records a model build (or a failed one) of a campaign.
  void add_model_version(std::int64_t campaign_id, const ModelVersion& model);
  /// The campaign's model builds, oldest first.
  std::vector<ModelVersion> model_versions(std::int64_t campaign_id);

  // --- Slurm backend bookkeeping ---
  /// An attempt handed to a backend and not concluded yet.
  struct RunningAttempt {
    EpisodeRecord episode;
    std::int64_t attempt_id = 0;
    int attempt = 0;
    std::filesystem::path dir;
    std::string backend_job;  ///< "s<submission>:<task>"
  };
  /// Attempts of a campaign in status running that a backend owns (backend_job set).
  std::vector<RunningAttempt> running_backend_attempts(std::int64_t campaign_id);
  /// Records a submission (job id unknown yet); returns its id.
  std::int64_t add_submission(std::int64_t campaign_id, const std::string& job_name,
                              const std::filesystem::path& manifest, int tasks);
  void set_submission_job(std::int64_t submission_id, const std::string& job_id);
  struct Submission {
    std::int64_t id = 0;
    std::string job_name, job_id;
  };
  std::vector<Submission> submissions(std::int64_t campaign_id);
  /// Ties an attempt to a backend job ("s<submission>:<task>").
  void set_backend_job(std::int64_t attempt_id, const std::string& backend_job);
  /// Counts of one campaign.
  CampaignStatus status(std::int64_t campaign_id);

 private:
  std::filesystem::path path_;
  std::unique_ptr<internal::Connection> db_;
  std::mutex mutex_;
};

/// Output lines as valid UTF-8 (invalid bytes become U+FFFD), joined with '\n'.
std::string sanitize_tail(const std::deque<std::string>& lines);

}  // namespace autoexp::experimenter
