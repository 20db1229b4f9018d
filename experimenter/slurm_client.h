// The Slurm commands the backend uses (sbatch, squeue, scontrol, scancel), run as child
// processes with their output captured. SLURM_CONF and PATH come from the environment.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoexp::experimenter {

/// A Slurm command failed; the message holds the command and its stderr.
class SlurmError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Exit status and output of a finished command.
struct CommandOutput {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `argv` (no shell), waits, returns its output. Throws SlurmError when it cannot start.
CommandOutput run_command(const std::vector<std::string>& argv);

/// What the supervisor makes of a Slurm job state.
enum class SlurmState { kActive, kCompleted, kCrashed, kTimeout, kCancelled, kUnknown };

/// PENDING/RUNNING/... → active; COMPLETED; FAILED, NODE_FAIL, BOOT_FAIL, OUT_OF_MEMORY,
/// PREEMPTED → crashed; TIMEOUT, DEADLINE → timeout; CANCELLED; anything else unknown.
SlurmState classify_slurm_state(const std::string& state);

/// `sbatch --parsable ARGS... SCRIPT`; returns the job id.
std::string sbatch(const std::vector<std::string>& args, const std::string& script);
/// State name per array task index of job `job_id` (squeue for live tasks, scontrol for
/// finished ones still known to the controller). Tasks Slurm no longer knows are absent.
std::map<int, std::string> array_task_states(const std::string& job_id);
/// The id of the job named `name`, or "" when Slurm knows none.
std::string find_job_by_name(const std::string& name);
/// `scancel JOB`.
void scancel(const std::string& job_id);

}  // namespace autoexp::experimenter
