// Slurm command-line clients via Boost.Process, both output streams read asynchronously.
#include "experimenter/slurm_client.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/read.hpp>
#include <boost/process.hpp>

#include <sstream>

namespace autoexp::experimenter {

namespace bp = boost::process;

CommandOutput run_command(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::logic_error("run_command: empty argv");
  const auto exe = bp::search_path(argv[0]);
  if (exe.empty()) throw SlurmError(argv[0] + ": command not found (is Slurm installed?)");
  boost::asio::io_context io;
  std::future<std::string> out, err;
  std::error_code ec;
  bp::child child(exe, std::vector<std::string>(argv.begin() + 1, argv.end()),
                  bp::std_in<bp::null, bp::std_out> out, bp::std_err > err, io, ec);
  if (ec) throw SlurmError(argv[0] + ": cannot start: " + ec.message());
  io.run();
  child.wait();
  CommandOutput result;
  result.exit_code = child.exit_code();
  result.out = out.get();
  result.err = err.get();
  return result;
}

SlurmState classify_slurm_state(const std::string& state) {
  for (const char* s : {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
                        "REQUEUE_FED", "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT",
                        "RESV_DEL_HOLD", "SPECIAL_EXIT", "STOPPED"})
    if (state == s) return SlurmState::kActive;
  if (state == "COMPLETED") return SlurmState::kCompleted;
  for (const char* s : {"FAILED", "NODE_FAIL", "BOOT_FAIL", "OUT_OF_MEMORY", "PREEMPTED"})
    if (state == s) return SlurmState::kCrashed;
  if (state == "TIMEOUT" || state == "DEADLINE") return SlurmState::kTimeout;
  if (state.rfind("CANCELLED", 0) == 0) return SlurmState::kCancelled;
  return SlurmState::kUnknown;
}

std::string sbatch(const std::vector<std::string>& args, const std::string& script) {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(script);
  const CommandOutput r = run_command(argv);
  std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (r.exit_code != 0 || id.empty())
    throw SlurmError("sbatch failed (exit " + std::to_string(r.exit_code) + "): " + r.err);
  return id;
}

namespace {

// Expands "3", "2-5" or "2-5%2" into task indices.
std::vector<int> expand_tasks(std::string spec) {
  std::vector<int> tasks;
  spec = spec.substr(0, spec.find('%'));
  std::stringstream parts(spec);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto dash = part.find('-');
    try {
      if (dash == std::string::npos) {
        tasks.push_back(std::stoi(part));
      } else {
        for (int i = std::stoi(part.substr(0, dash)); i <= std::stoi(part.substr(dash + 1)); ++i)
          tasks.push_back(i);
      }
    } catch (const std::exception&) {
    }
  }
  return tasks;
}

std::string field(const std::string& record, const std::string& key) {
  const auto at = record.find(" " + key + "=");
  const auto start =
      at == std::string::npos ? (record.rfind(key + "=", 0) == 0 ? 0 : std::string::npos) : at + 1;
  if (start == std::string::npos) return {};
  const auto value = start + key.size() + 1;
  return record.substr(value, record.find(' ', value) - value);
}

}  // namespace

std::map<int, std::string> array_task_states(const std::string& job_id) {
  std::map<int, std::string> states;
  // Finished tasks the controller still remembers, then live ones (they win).
  const CommandOutput shown = run_command({"scontrol", "-o", "show", "job", job_id});
  if (shown.exit_code == 0) {
    std::stringstream lines(shown.out);
    for (std::string line; std::getline(lines, line);) {
      const std::string state = field(line, "JobState");
      for (int task : expand_tasks(field(line, "ArrayTaskId"))) states[task] = state;
    }
  }
  const CommandOutput queued = run_command({"squeue", "-h", "-r", "-j", job_id, "-o", "%K %T"});
  if (queued.exit_code == 0) {
    std::stringstream lines(queued.out);
    for (std::string line; std::getline(lines, line);) {
      std::stringstream words(line);
      std::string task, state;
      if (words >> task >> state)
        for (int t : expand_tasks(task)) states[t] = state;
    }
  }
  return states;
}

std::string find_job_by_name(const std::string& name) {
  const CommandOutput r = run_command({"squeue", "-h", "--name=" + name, "-o", "%F"});
  if (r.exit_code == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  const CommandOutput s = run_command({"scontrol", "-o", "show", "job"});
  std::stringstream lines(s.out);
  for (std::string line; std::getline(lines, line);)
    if (field(line, "JobName") == name) {
      const std::string array = field(line, "ArrayJobId");
      return array.empty() ? field(line, "JobId") : array;
    }
  return {};
}

void scancel(const std::string& job_id) {
  const CommandOutput r = run_command({"scancel", job_id});
  if (r.exit_code != 0) throw SlurmError("scancel " + job_id + " failed: " + r.err);
}

}  // namespace autoexp::experimenter
