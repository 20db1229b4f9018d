// One worker or cleaner process under watch: started with Boost.Process in a process group
// of its own, stdout and stderr read asynchronously and split into lines, exit observed.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/process.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace autoexp::experimenter {

/// What a process start needs. argv[0] is resolved before starting (PATH lookup unless it
/// holds a '/'); `env` is the complete environment.
struct ProcessSpec {
  std::string command;
  std::vector<std::string> args;
  std::map<std::string, std::string> env;
  std::filesystem::path working_dir;
};

/// Which output stream a line came from.
enum class Stream { kStdout, kStderr };

/// How a process ended: exactly one of exit_code / signal is set once it has ended.
struct ProcessEnd {
  std::optional<int> exit_code;
  std::optional<int> signal;
};

/// A running process whose lines and end are delivered as callbacks on the io_context's
/// thread. Lines longer than kMaxLine bytes are delivered in kMaxLine pieces; a last line
/// without newline is delivered at end of file. `on_end` fires once, after the exit and
/// after both pipes reached end of file, or kDrainTime after the exit when a grandchild
/// keeps a pipe open.
class WorkerProcess {
 public:
  static constexpr std::size_t kMaxLine = 64 * 1024;
  static constexpr std::chrono::milliseconds kDrainTime{500};

  using LineHandler = std::function<void(Stream, const std::string&)>;
  using EndHandler = std::function<void(const ProcessEnd&)>;

  WorkerProcess(boost::asio::io_context& io, LineHandler on_line, EndHandler on_end);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Starts the process. Returns an error text (command not found, exec failure) instead
  /// of starting; no process is left behind then.
  std::optional<std::string> start(const ProcessSpec& spec);

  /// The process group id (= pid of the leader), or -1 before start.
  int process_group() const { return pgid_; }
  bool ended() const { return ended_; }
  /// Sends `signal_number` to every process of the group (no-op when it is empty).
  void signal_group(int signal_number) const;
  /// True while any non-zombie process of the group exists (grandchildren included).
  bool group_alive() const;
  /// Closes the pipes and stops watching (after teardown).
  void close();

 private:
  void read_more(Stream stream);
  void on_data(Stream stream, std::size_t size);
  void on_eof(Stream stream);
  void maybe_finish();

  boost::asio::io_context& io_;
  LineHandler on_line_;
  EndHandler on_end_;
  boost::process::async_pipe out_pipe_, err_pipe_;
  std::unique_ptr<boost::process::group> group_;
  std::unique_ptr<boost::process::child> child_;
  boost::asio::steady_timer drain_timer_;
  std::vector<char> out_buf_, err_buf_;
  std::string out_partial_, err_partial_;
  bool out_eof_ = false, err_eof_ = false, exited_ = false, ended_ = false;
  ProcessEnd end_;
  int pgid_ = -1;
  std::shared_ptr<bool> alive_token_ = std::make_shared<bool>(true);
};

/// True while any non-zombie process with process group `pgid` exists (scans /proc; PID 1
/// does not reap orphans on these machines, so kill(-pgid, 0) alone would see zombies).
bool process_group_alive(int pgid);

/// Resolves `command` to an executable path: as given when it holds a '/', else via PATH
/// taken from `env`. Empty when not found or not executable.
std::filesystem::path resolve_command(const std::string& command,
                                      const std::map<std::string, std::string>& env);

}  // namespace autoexp::experimenter
