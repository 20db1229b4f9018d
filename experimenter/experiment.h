// The experiment description: the thesis's YAML format (section 5.8.2) plus autoexp's
// `campaign:` additions, as plain structs. Parsing and validation live in
// experiment_parser.h; sampling of the task variance in variance.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace autoexp::experimenter {

/// How a checklist item or quit hook template is compared with one output line.
enum class MatchMode {
  kMatch,       ///< the whole line equals the template
  kContains,    ///< the line contains the template
  kBeginsWith,  ///< the line starts with the template
};

/// One checklist item or quit hook: `name`, `matchmode`, `template`, `message`.
struct MatchItem {
  std::string name;
  MatchMode mode = MatchMode::kContains;
  std::string pattern;  ///< the YAML `template`
  std::string message;  ///< printed when it matches; may be empty
};

/// A worker (or cleaner) process: started in order, its output watched line by line.
struct WorkerSpec {
  std::string command;                  ///< executable; PATH lookup unless it holds a '/'
  std::vector<std::string> parameters;  ///< argv[1..], passed without a shell
  /// Items that must all be seen (any order). When the YAML has no `checklist`, the worker's
  /// checklist completes when it exits with status 0 (autoexp's rule for one-shot programs).
  std::vector<MatchItem> checklist;
  bool has_checklist = false;
  std::vector<MatchItem> quithooks;  ///< any match tears the episode down (workers only)
  double timeout_s = 0;              ///< wall seconds to complete the checklist; 0 = no limit
  bool append_variance = false;      ///< append the variance JSON as the last argument
};

/// The value types of a task variance (thesis 5.8.2).
enum class VarianceType { kMultipleChoice, kChoice, kPercentageRange, kIntegerRange };

/// How range variances are drawn: uniform, or a normal centred in the range with
/// sigma = width/6, truncated to the range by rejection.
enum class Distribution { kUniform, kNormal };

/// One `items` entry: a human label and the symbol that is passed to the workers.
struct VarianceItem {
  std::string label;
  std::string symbol;
};

/// One entry of `task-variances`.
struct TaskVariance {
  std::string name;
  std::string label;
  VarianceType type = VarianceType::kChoice;
  std::vector<VarianceItem> items;    ///< choice types only
  bool allow_empty = false;           ///< multiple-choice only
  std::optional<double> mean_amount;  ///< multiple-choice only: expected number of items
  double range_lo = 0, range_hi = 0;  ///< range types only (value-range)
  Distribution distribution = Distribution::kUniform;  ///< range types only
  /// Default for choice types: the chosen symbols (exactly one for `choice`).
  std::vector<std::string> default_symbols;
  /// Default for range types: [lo, hi]; a scalar default gives lo == hi. Without variance
  /// the value is drawn from this sub-range with the same distribution.
  double default_lo = 0, default_hi = 0;
};

/// `learning:` under `campaign:` — when models are rebuilt (see the experience-loop issue).
/// Batches are episode indices [b*N, (b+1)*N); batch b > 0 runs with the models learned from
/// batches < b. Placeholders in `command`: {archive} {out} {campaign} {until} (episodes with
/// index < until are the learner's data) {autoexp} (this program).
struct LearningSchedule {
  int batch_episodes = 0;            ///< N: rebuild after every batch of N episodes; 0 = never
  std::string nightly_at;            ///< local time "HH:MM" for a nightly rebuild; empty = none
  std::vector<std::string> command;  ///< learner argv; empty = `{autoexp} learn ...`
  double control_share = 0;          ///< share of each batch > 0 re-running batch-0 seeds
  double timeout_s = 3600;           ///< wall seconds a learner run may take
};

/// `slurm:` under `campaign:` — how the Slurm backend submits episodes.
struct SlurmSettings {
  std::string partition;                 ///< sbatch --partition; empty = the cluster's default
  int array_parallelism = 0;             ///< at most N array tasks at once (%N); 0 = no limit
  int episodes_per_task = 1;             ///< episodes run one after the other by one array task
  std::vector<std::string> sbatch_args;  ///< extra sbatch arguments, e.g. "--time=01:00:00"
  double poll_interval_s = 1.0;          ///< how often the supervisor looks at jobs and results
};

/// autoexp's additions under `campaign:`; each can be overridden on the command line.
struct CampaignConfig {
  int episodes = 10;                  ///< episodes in the campaign
  int jobs = 1;                       ///< episodes run at once
  std::optional<std::uint64_t> seed;  ///< campaign seed; absent = drawn once and stored
  std::filesystem::path archive;      ///< archive file; empty = runs/<experiment>/archive.db
  int retries = 0;                    ///< re-runs of infrastructure failures per episode
  double grace_period_s = 5;          ///< wall seconds between SIGTERM and SIGKILL
  double cleaner_timeout_s = 300;     ///< wall seconds a cleaner may take
  int max_cleaner_failures = 3;       ///< consecutive cleaner failures that stop the campaign
  int output_tail_lines = 250;        ///< output lines kept per episode attempt
  std::string backend = "local";      ///< "local" (process pool) or "slurm"
  LearningSchedule learning;
  SlurmSettings slurm;
};

/// `meta-information`: who is responsible for the description.
struct MetaInformation {
  std::string author, email, website, version;
};

/// One `changelog` entry.
struct ChangelogEntry {
  std::string author, email, date;
  std::vector<std::string> changeset;
};

/// A whole experiment description, validated.
struct Experiment {
  std::filesystem::path file;  ///< where it was loaded from (absolute)
  std::string text;            ///< the file's exact contents
  MetaInformation meta;
  std::vector<ChangelogEntry> changelog;
  std::vector<TaskVariance> variances;  ///< in file order
  std::vector<WorkerSpec> workers;
  std::vector<WorkerSpec> cleaners;
  CampaignConfig campaign;
};

/// The YAML spelling of a match mode ("match", "contains", "beginswith").
const char* to_string(MatchMode mode);
/// The YAML spelling of a variance type ("multiple-choice", "choice", ...).
const char* to_string(VarianceType type);

}  // namespace autoexp::experimenter
