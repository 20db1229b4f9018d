// A campaign: the episodes of one experiment description run (and resumed) against an
// archive by a local pool of `jobs` episode runners.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experimenter/archive.h"
#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// The command line's view of a run; unset fields fall back to `campaign:` in the YAML.
struct RunOptions {
  std::optional<std::filesystem::path> archive;
  std::optional<int> episodes, jobs, retries;
  std::optional<std::uint64_t> seed;
  std::optional<double> grace_period_s;
  bool no_variance = false;
  std::map<std::string, std::string> overrides;  ///< --set NAME=VALUE
  bool new_campaign = false;
  std::optional<std::string> backend;  ///< "local" or "slurm" (else campaign.backend)
  std::optional<std::string> partition;
  std::optional<int> array_parallelism, episodes_per_task;
  std::vector<std::string> sbatch_args;   ///< added to campaign.slurm.sbatch-args
  std::filesystem::path autoexp_program;  ///< this program, run by Slurm array tasks
  IngestFunction ingest;                  ///< copies episode.db into the archive (recorder)
  std::vector<std::string> extra_path;    ///< prepended to the workers' PATH
  std::atomic<bool>* stop = nullptr;      ///< set from a signal handler to stop cleanly
  bool interactive = false;               ///< live progress line (TTY) instead of log lines
  std::function<void(const std::string&)> progress;  ///< receives progress text
};

/// Thrown when the archive holds an unfinished campaign of a different description or
/// settings; the message says what differs and how to proceed.
class CampaignConflict : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a run did.
struct RunSummary {
  std::int64_t campaign_id = 0;
  std::filesystem::path archive;
  bool resumed = false;
  bool already_finished = false;
  int episodes_run = 0;      ///< attempts started in this run
  bool interrupted = false;  ///< stopped by SIGINT/SIGTERM
  bool stopped_by_cleaners = false;
  std::string stop_reason;
  CampaignStatus status;
};

/// The archive path a run uses: --archive, else campaign.archive, else
/// runs/<experiment stem>/archive.db (relative to the current directory).
std::filesystem::path archive_path(const Experiment& experiment, const RunOptions& options);

/// Creates or resumes the campaign of `experiment` and runs its unfinished episodes.
/// Resume: planned, running and interrupted episodes re-run with their stored seed and
/// variance; attempts left running by a killed supervisor are marked interrupted and their
/// process groups killed first. Throws CampaignConflict (see above) and I/O errors.
RunSummary run_campaign(const Experiment& experiment, const RunOptions& options);

}  // namespace autoexp::experimenter
