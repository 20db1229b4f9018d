// The episode state machine: workers in order, line monitoring, teardown, cleaners.
#include "experimenter/episode_runner.h"

#include <signal.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <stdexcept>

#include "experimenter/line_matcher.h"
#include "experimenter/worker_process.h"

extern char** environ;

namespace autoexp::experimenter {

namespace asio = boost::asio;
using SteadyClock = std::chrono::steady_clock;

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kTimeout:
      return "timeout";
    case RunStatus::kQuithook:
      return "quithook";
    case RunStatus::kCrashed:
      return "crashed";
    case RunStatus::kSetupFailed:
      return "setup-failed";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

bool is_infrastructure_failure(RunStatus status) {
  return status == RunStatus::kTimeout || status == RunStatus::kCrashed ||
         status == RunStatus::kSetupFailed;
}

double wall_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

std::map<std::string, std::string> episode_environment(const EpisodeRequest& r) {
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  std::string path = env.count("PATH") ? env["PATH"] : "/usr/local/bin:/usr/bin:/bin";
  for (auto it = r.extra_path.rbegin(); it != r.extra_path.rend(); ++it) path = *it + ":" + path;
  env["PATH"] = path;
  env["AUTOEXP_CAMPAIGN"] = std::to_string(r.campaign_id);
  env["AUTOEXP_EPISODE"] = std::to_string(r.episode_index);
  env["AUTOEXP_SEED"] = std::to_string(r.seed);
  env["AUTOEXP_VARIANCE"] =
      r.variance.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  env["AUTOEXP_EPISODE_DIR"] = r.episode_dir.string();
  env["AUTOEXP_MODELS"] = r.models;
  return env;
}

namespace {

constexpr auto kTick = std::chrono::milliseconds(50);
// How long a successful episode's workers may take to exit by themselves before SIGTERM.
constexpr std::chrono::duration<double> kVoluntaryExit{0.2};

std::string describe_end(const ProcessEnd& end) {
  if (end.signal)
    return "killed by signal " + std::to_string(*end.signal) + " (" +
           std::string(::strsignal(*end.signal)) + ")";
  return "exited with status " + std::to_string(end.exit_code.value_or(-1));
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// One watched process (worker or cleaner) and its bookkeeping.
struct Slot {
  const WorkerSpec* spec = nullptr;
  bool is_cleaner = false;
  WorkerResult result;
  std::unique_ptr<ChecklistTracker> checklist;
  std::unique_ptr<WorkerProcess> process;
  std::unique_ptr<asio::steady_timer> timeout;
  SteadyClock::time_point started;
  bool ready = false;  // checklist complete (or, without checklist, exited with 0)
  bool ended = false;
  std::string label() const {
    return (is_cleaner ? "cleaner " : "worker ") + std::to_string(result.position) + " (" +
           spec->command + ")";
  }
};

class EpisodeRun {
 public:
  explicit EpisodeRun(const EpisodeRequest& request) : r_(request), ticker_(io_) {}

  EpisodeResult run() {
    result_.started_at = wall_now();
    open_log();
    env_ = episode_environment(r_);
    arm_ticker();

    // Workers in order; each waits for the checklist of the one before.
    const auto& workers = r_.experiment->workers;
    for (std::size_t i = 0; i < workers.size(); ++i)
      slots_.push_back(make_slot(workers[i], static_cast<int>(i), false));
    for (auto& slot : slots_) {
      if (!start(slot)) break;
      run_until([&] { return slot.ready || failed_ || stop_requested(); });
      if (failed_ || stop_requested()) break;
    }
    if (!failed_ && stop_requested()) {
      failed_ = true;
      result_.status = RunStatus::kInterrupted;
      result_.failure_detail = "supervisor interrupted";
    }
    // A successful episode's workers usually exit by themselves right after their last
    // line: give them a moment before the SIGTERM.
    if (!failed_) wait_for_exit(0, slots_.size(), kVoluntaryExit);
    teardown(0, slots_.size());

    // Cleaners in order, after every episode.
    const auto& cleaners = r_.experiment->cleaners;
    for (std::size_t i = 0; i < cleaners.size(); ++i) {
      slots_.push_back(make_slot(cleaners[i], static_cast<int>(i), true));
      run_cleaner(slots_.back());
    }

    for (auto& slot : slots_) result_.workers.push_back(slot.result);
    result_.ended_at = wall_now();
    if (log_) std::fclose(log_);
    return std::move(result_);
  }

 private:
  Slot make_slot(const WorkerSpec& spec, int position, bool is_cleaner) {
    Slot slot;
    slot.spec = &spec;
    slot.is_cleaner = is_cleaner;
    slot.result.role = is_cleaner ? "cleaner" : "worker";
    slot.result.position = position;
    slot.result.command = spec.command;
    slot.result.argv = spec.parameters;
    if (spec.append_variance)
      slot.result.argv.push_back(
          r_.variance.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    return slot;
  }

  // --- starting and watching ------------------------------------------------------------

  bool start(Slot& slot) {
    slot.checklist = std::make_unique<ChecklistTracker>(slot.spec->checklist);
    slot.process = std::make_unique<WorkerProcess>(
        io_, [this, &slot](Stream s, const std::string& line) { on_line(slot, s, line); },
        [this, &slot](const ProcessEnd& end) { on_end(slot, end); });
    ProcessSpec spec;
    spec.command = slot.spec->command;
    if (spec.command.find('/') != std::string::npos && spec.command.front() != '/')
      spec.command = (r_.command_dir / spec.command).lexically_normal().string();
    spec.args = slot.result.argv;
    spec.env = env_;
    spec.working_dir = r_.episode_dir;
    slot.started = SteadyClock::now();
    slot.result.started_at = wall_now();
    if (auto error = slot.process->start(spec)) {
      slot.ended = true;
      slot.result.ended_at = wall_now();
      slot.result.missing = slot.checklist->missing();
      log_line(slot, "supervisor", *error);
      if (slot.is_cleaner) {
        slot.result.status = "setup-failed";
        cleaner_failed(slot, *error);
      } else {
        fail(RunStatus::kSetupFailed, slot, *error);
      }
      return false;
    }
    slot.result.status = "running";
    publish_groups();
    const double limit =
        slot.is_cleaner ? (slot.spec->timeout_s > 0 ? slot.spec->timeout_s : r_.cleaner_timeout_s)
                        : slot.spec->timeout_s;
    if (limit > 0) {
      slot.timeout = std::make_unique<asio::steady_timer>(io_);
      slot.timeout->expires_after(
          std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(limit)));
      slot.timeout->async_wait([this, &slot, limit](const boost::system::error_code& ec) {
        if (ec || slot.ready || tearing_down_) return;
        const std::string detail = "checklist incomplete after " + format_seconds(limit) +
                                   " s timeout; missing: " + missing_text(slot);
        slot.result.status = "timeout";
        if (slot.is_cleaner)
          cleaner_failed(slot, detail);
        else
          fail(RunStatus::kTimeout, slot, detail);
      });
    }
    return true;
  }

  void on_line(Slot& slot, Stream stream, const std::string& line) {
    log_line(slot, stream == Stream::kStdout ? "out" : "err", line);
    const double t = std::chrono::duration<double>(SteadyClock::now() - slot.started).count();
    if (!slot.ready && slot.spec->has_checklist) {
      for (const auto& name : slot.checklist->feed(line, t)) {
        for (const auto& item : slot.spec->checklist)
          if (item.name == name && !item.message.empty()) log_line(slot, "ok", item.message);
      }
      if (slot.checklist->complete()) mark_ready(slot);
    }
    if (!slot.is_cleaner && !tearing_down_ && !failed_) {
      if (const MatchItem* hook = first_quithook(slot.spec->quithooks, line)) {
        slot.result.quithook = hook->name;
        slot.result.status = "quithook";
        fail(RunStatus::kQuithook, slot,
             "quit hook '" + hook->name + "' matched" +
                 (hook->message.empty() ? std::string() : " (" + hook->message + ")") + ": " +
                 line.substr(0, 200));
      }
    }
  }

  void mark_ready(Slot& slot) {
    slot.ready = true;
    if (slot.result.status == "running") slot.result.status = "completed";
    if (slot.timeout) slot.timeout->cancel();
  }

  void on_end(Slot& slot, const ProcessEnd& end) {
    slot.ended = true;
    slot.result.ended_at = wall_now();
    slot.result.exit_code = end.exit_code;
    slot.result.signal = end.signal;
    slot.result.checklist_times = slot.checklist->ticked();
    slot.result.missing = slot.checklist->missing();
    log_line(slot, "supervisor", describe_end(end) + (tearing_down_ ? " (teardown)" : ""));
    publish_groups();
    if (slot.ready) return;
    if (!slot.spec->has_checklist && end.exit_code == 0) {
      mark_ready(slot);
      return;
    }
    if (tearing_down_) {
      if (slot.result.status == "running") slot.result.status = "stopped";
      return;
    }
    std::string detail = describe_end(end);
    RunStatus status = RunStatus::kCrashed;
    if (slot.spec->has_checklist) {
      detail += " before its checklist completed; missing: " + missing_text(slot);
      if (end.exit_code == 0) status = RunStatus::kSetupFailed;
    }
    if (slot.result.status == "running") slot.result.status = to_string(status);
    if (slot.is_cleaner)
      cleaner_failed(slot, detail);
    else
      fail(status, slot, detail);
  }

  void fail(RunStatus status, Slot& slot, const std::string& detail) {
    if (failed_) return;
    failed_ = true;
    result_.status = status;
    result_.failure_worker = slot.label();
    result_.failure_detail = detail;
    if (slot.result.status == "running" || slot.result.status == "not-started")
      slot.result.status = to_string(status);
    log_line(slot, "supervisor", std::string("episode ") + to_string(status) + ": " + detail);
  }

  void cleaner_failed(Slot& slot, const std::string& detail) {
    if (!result_.cleaners_ok) return;
    result_.cleaners_ok = false;
    result_.cleaner_failure = slot.label() + ": " + detail;
  }

  // --- cleaners ---------------------------------------------------------------------------

  void run_cleaner(Slot& slot) {
    if (!start(slot)) return;
    run_until([&] { return slot.ready || slot.ended || slot.result.status == "timeout"; });
    // A cleaner that finished its checklist exits by itself; give it the grace period.
    if (slot.ready)
      wait_for_exit(slots_.size() - 1, slots_.size(),
                    std::chrono::duration<double>(r_.grace_period_s));
    teardown(slots_.size() - 1, slots_.size());
  }

  // --- teardown ---------------------------------------------------------------------------

  // Runs the loop until every started process in [from, to) ended, or `limit` passed.
  void wait_for_exit(std::size_t from, std::size_t to, std::chrono::duration<double> limit) {
    const auto deadline =
        SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(limit);
    run_until([&] {
      if (SteadyClock::now() >= deadline) return true;
      for (std::size_t i = from; i < to; ++i)
        if (slots_[i].process && slots_[i].process->process_group() > 0 && !slots_[i].ended)
          return false;
      return true;
    });
  }

  // SIGTERM to every group in [from, to), SIGKILL to what is left after the grace period.
  void teardown(std::size_t from, std::size_t to) {
    tearing_down_ = true;
    for (std::size_t i = from; i < to; ++i) {
      Slot& s = slots_[i];
      if (s.timeout) s.timeout->cancel();
      if (s.process && s.process->process_group() > 0) s.process->signal_group(SIGTERM);
    }
    const auto deadline =
        SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                 std::chrono::duration<double>(r_.grace_period_s));
    bool checked_groups = false;
    SteadyClock::time_point last_check{};
    run_until([&] {
      const auto now = SteadyClock::now();
      if (now >= deadline) return true;
      for (std::size_t i = from; i < to; ++i)
        if (slots_[i].process && slots_[i].process->process_group() > 0 && !slots_[i].ended)
          return false;
      // Leaders are gone; grandchildren may not be. Scan /proc at most once per tick.
      if (checked_groups && now - last_check < kTick) return false;
      checked_groups = true;
      last_check = now;
      for (std::size_t i = from; i < to; ++i)
        if (slots_[i].process && slots_[i].process->group_alive()) return false;
      return true;
    });
    for (std::size_t i = from; i < to; ++i) {
      Slot& s = slots_[i];
      if (s.process && s.process->process_group() > 0 && (!s.ended || s.process->group_alive()))
        s.process->signal_group(SIGKILL);
    }
    const auto kill_deadline = SteadyClock::now() + std::chrono::seconds(10);
    run_until([&] {
      for (std::size_t i = from; i < to; ++i)
        if (slots_[i].process && slots_[i].process->process_group() > 0 && !slots_[i].ended)
          return SteadyClock::now() >= kill_deadline;
      return true;
    });
    for (std::size_t i = from; i < to; ++i) {
      Slot& s = slots_[i];
      if (s.process) s.process->close();
      if (s.result.status == "running") s.result.status = "stopped";
    }
    drain();
    tearing_down_ = false;
    publish_groups();
  }

  // Lets cancelled handlers run so that nothing refers to closed pipes afterwards.
  void drain() {
    io_.poll();
    io_.restart();
  }

  // --- event loop -------------------------------------------------------------------------

  template <class Predicate>
  void run_until(Predicate done) {
    while (!done()) {
      if (io_.stopped()) io_.restart();
      io_.run_one();
    }
  }

  void arm_ticker() {
    ticker_.expires_after(kTick);
    ticker_.async_wait([this](const boost::system::error_code& ec) {
      if (!ec) arm_ticker();
    });
  }

  bool stop_requested() const { return r_.stop && r_.stop->load(); }

  void publish_groups() {
    if (!r_.on_process_groups) return;
    std::vector<int> groups;
    for (const auto& s : slots_)
      if (s.process && s.process->process_group() > 0 && !(s.ended && !s.process->group_alive()))
        groups.push_back(s.process->process_group());
    if (groups != published_groups_) {
      published_groups_ = groups;
      r_.on_process_groups(groups);
    }
  }

  // --- log and tail -----------------------------------------------------------------------

  void open_log() {
    std::error_code ec;
    std::filesystem::create_directories(r_.episode_dir, ec);
    if (ec)
      throw std::runtime_error(r_.episode_dir.string() +
                               ": cannot create episode directory: " + ec.message());
    log_ = std::fopen((r_.episode_dir / "episode.log").c_str(), "w");
    if (!log_)
      throw std::runtime_error((r_.episode_dir / "episode.log").string() + ": cannot write log");
    start_ = SteadyClock::now();
  }

  void log_line(const Slot& slot, const char* stream, const std::string& line) {
    const double t = std::chrono::duration<double>(SteadyClock::now() - start_).count();
    char prefix[96];
    std::snprintf(prefix, sizeof prefix, "[%s %d %s] ", slot.is_cleaner ? "cleaner" : "worker",
                  slot.result.position, stream);
    if (log_) std::fprintf(log_, "%10.3f %s%s\n", t, prefix, line.c_str());
    if (r_.tail_lines <= 0) return;
    if (result_.tail.size() >= static_cast<std::size_t>(r_.tail_lines)) result_.tail.pop_front();
    std::string entry = prefix;
    entry.append(line, 0, std::min<std::size_t>(line.size(), 4096));
    result_.tail.push_back(std::move(entry));
  }

  static std::string format_seconds(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", s);
    return buffer;
  }

  static std::string missing_text(const Slot& slot) {
    const auto missing = slot.checklist->missing();
    return missing.empty() ? std::string("(none)") : join(missing);
  }

  const EpisodeRequest& r_;
  asio::io_context io_;
  asio::steady_timer ticker_;
  std::map<std::string, std::string> env_;
  std::deque<Slot> slots_;  // deque: handlers keep references to slots
  EpisodeResult result_;
  bool failed_ = false;
  bool tearing_down_ = false;
  SteadyClock::time_point start_{};
  std::FILE* log_ = nullptr;
  std::vector<int> published_groups_;
};

}  // namespace

EpisodeResult run_episode(const EpisodeRequest& request) {
  if (!request.experiment) throw std::logic_error("run_episode: no experiment");
  EpisodeRun run(request);
  return run.run();
}

}  // namespace autoexp::experimenter
