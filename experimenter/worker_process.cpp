// WorkerProcess: Boost.Process child in its own group, asynchronous line reading, exit.
#include "experimenter/worker_process.h"

#include <dirent.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/read.hpp>
#include <boost/process/extend.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace autoexp::experimenter {

namespace bp = boost::process;
namespace asio = boost::asio;

namespace {

constexpr std::size_t kReadChunk = 64 * 1024;

// Runs in the forked child before exec: the child dies with the supervisor thread that
// started it, so a SIGKILLed supervisor leaves no worker behind (grandchildren are
// killed by group on resume).
struct DieWithParent : bp::extend::handler {
  template <class Executor>
  void on_exec_setup(Executor&) const {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
  }
};

bool is_executable(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::filesystem::path resolve_command(const std::string& command,
                                      const std::map<std::string, std::string>& env) {
  if (command.empty()) return {};
  if (command.find('/') != std::string::npos)
    return is_executable(command) ? std::filesystem::path(command) : std::filesystem::path();
  const auto it = env.find("PATH");
  const std::string path = it == env.end() ? "/usr/local/bin:/usr/bin:/bin" : it->second;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const auto candidate = std::filesystem::path(dir) / command;
    if (is_executable(candidate)) return candidate;
  }
  return {};
}

bool process_group_alive(int pgid) {
  if (pgid <= 0) return false;
  if (::kill(-pgid, 0) != 0 && errno == ESRCH) return false;
  // Members exist, but they may all be zombies: look at their state.
  DIR* proc = ::opendir("/proc");
  if (!proc) return true;
  bool alive = false;
  while (dirent* entry = ::readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    char path[300];
    std::snprintf(path, sizeof path, "/proc/%s/stat", entry->d_name);
    std::FILE* f = std::fopen(path, "r");
    if (!f) continue;
    char buffer[1024];
    const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
    std::fclose(f);
    buffer[n] = '\0';
    // Format: pid (comm) state ppid pgrp ... ; comm may hold spaces and parentheses.
    const char* close = std::strrchr(buffer, ')');
    if (!close) continue;
    char state = 0;
    int ppid = 0, pgrp = 0;
    if (std::sscanf(close + 1, " %c %d %d", &state, &ppid, &pgrp) != 3) continue;
    if (pgrp == pgid && state != 'Z' && state != 'X') {
      alive = true;
      break;
    }
  }
  ::closedir(proc);
  return alive;
}

WorkerProcess::WorkerProcess(asio::io_context& io, LineHandler on_line, EndHandler on_end)
    : io_(io),
      on_line_(std::move(on_line)),
      on_end_(std::move(on_end)),
      out_pipe_(io),
      err_pipe_(io),
      drain_timer_(io),
      out_buf_(kReadChunk),
      err_buf_(kReadChunk) {}

WorkerProcess::~WorkerProcess() {
  *alive_token_ = false;
  close();
  if (child_ && child_->valid() && !exited_) {
    // Teardown normally reaped it already; never leave a zombie or a running child.
    signal_group(SIGKILL);
    std::error_code ec;
    child_->wait(ec);
  }
  if (child_) child_->detach();  // already reaped: keep ~child from signalling a stale pid
}

std::optional<std::string> WorkerProcess::start(const ProcessSpec& spec) {
  const auto exe = resolve_command(spec.command, spec.env);
  if (exe.empty()) return "command not found or not executable: '" + spec.command + "'";

  bp::environment env;
  for (const auto& [key, value] : spec.env) env[key] = value;
  group_ = std::make_unique<bp::group>();
  std::error_code ec;
  const std::weak_ptr<bool> token = alive_token_;
  child_ = std::make_unique<bp::child>(
      bp::exe = exe.string(), bp::args = spec.args, bp::std_in<bp::null, bp::std_out> out_pipe_,
      bp::std_err > err_pipe_, bp::env = env, bp::start_dir = spec.working_dir.string(), *group_,
      DieWithParent{}, io_,
      bp::on_exit =
          [this, token](int, const std::error_code&) {
            if (token.expired() || !*token.lock()) return;
            const int status = child_->native_exit_code();
            if (WIFSIGNALED(status))
              end_.signal = WTERMSIG(status);
            else
              end_.exit_code = WEXITSTATUS(status);
            exited_ = true;
            drain_timer_.expires_after(kDrainTime);
            drain_timer_.async_wait([this, token](const boost::system::error_code& e) {
              if (e || token.expired() || !*token.lock()) return;
              out_eof_ = err_eof_ = true;  // a grandchild holds the pipes: stop waiting
              maybe_finish();
            });
            maybe_finish();
          },
      ec);
  if (ec) {
    // A failed exec leaves a zombie: reap it before reporting.
    if (child_->id() > 0) {
      int status = 0;
      ::waitpid(child_->id(), &status, 0);
    }
    child_->detach();
    child_.reset();
    exited_ = true;
    return "cannot start '" + exe.string() + "': " + ec.message();
  }
  pgid_ = static_cast<int>(group_->native_handle());
  read_more(Stream::kStdout);
  read_more(Stream::kStderr);
  return std::nullopt;
}

void WorkerProcess::read_more(Stream stream) {
  auto& pipe = stream == Stream::kStdout ? out_pipe_ : err_pipe_;
  auto& buf = stream == Stream::kStdout ? out_buf_ : err_buf_;
  const std::weak_ptr<bool> token = alive_token_;
  pipe.async_read_some(asio::buffer(buf),
                       [this, token, stream](const boost::system::error_code& ec, std::size_t n) {
                         if (token.expired() || !*token.lock()) return;
                         if (n > 0) on_data(stream, n);
                         if (ec)
                           on_eof(stream);
                         else
                           read_more(stream);
                       });
}

void WorkerProcess::on_data(Stream stream, std::size_t size) {
  auto& buf = stream == Stream::kStdout ? out_buf_ : err_buf_;
  auto& partial = stream == Stream::kStdout ? out_partial_ : err_partial_;
  const char* data = buf.data();
  const char* end = data + size;
  while (data < end) {
    const char* newline = static_cast<const char*>(std::memchr(data, '\n', end - data));
    if (!newline) {
      partial.append(data, end);
      while (partial.size() >= kMaxLine) {  // an endless line is delivered in pieces
        on_line_(stream, partial.substr(0, kMaxLine));
        partial.erase(0, kMaxLine);
      }
      return;
    }
    if (partial.empty()) {
      on_line_(stream, std::string(data, newline));
    } else {
      partial.append(data, newline);
      on_line_(stream, partial);
      partial.clear();
    }
    data = newline + 1;
  }
}

void WorkerProcess::on_eof(Stream stream) {
  auto& partial = stream == Stream::kStdout ? out_partial_ : err_partial_;
  if (!partial.empty()) {  // the last line had no newline
    on_line_(stream, partial);
    partial.clear();
  }
  (stream == Stream::kStdout ? out_eof_ : err_eof_) = true;
  maybe_finish();
}

void WorkerProcess::maybe_finish() {
  if (ended_ || !exited_ || !out_eof_ || !err_eof_) return;
  ended_ = true;
  drain_timer_.cancel();
  on_end_(end_);
}

void WorkerProcess::signal_group(int signal_number) const {
  if (pgid_ > 0) ::kill(-pgid_, signal_number);
}

bool WorkerProcess::group_alive() const { return process_group_alive(pgid_); }

void WorkerProcess::close() {
  boost::system::error_code ec;
  if (out_pipe_.is_open()) out_pipe_.close(ec);
  if (err_pipe_.is_open()) err_pipe_.close(ec);
  drain_timer_.cancel();
}

}  // namespace autoexp::experimenter
