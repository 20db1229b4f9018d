// One real campaign archive for the morning tests, and running programs without a shell.
#include "morning_support.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "autoexp/build_info.h"
#include "test_support.h"

extern char** environ;

namespace autoexp::experimenter::testing {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string stamp() {
  const fs::path bin = fs::path(kBuildDir) / "bin";
  std::string s;
  for (const char* name : {"autoexp", "morning_worker"})
    s += std::to_string(fs::last_write_time(bin / name).time_since_epoch().count()) + " ";
  return s + std::to_string(
                 std::hash<std::string>{}(read_file(testdata() / "morning" / "tablesetting.yaml")));
}

}  // namespace

ProgramRun run_program(const std::vector<std::string>& argv,
                       const std::vector<std::string>& extra_env, const fs::path& cwd) {
  const fs::path dir = scratch_dir("program");
  const fs::path out = dir / "out", err = dir / "err";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    for (const auto& kv : extra_env) ::putenv(const_cast<char*>(kv.c_str()));
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execve(args[0], args.data(), environ);
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProgramRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  fs::remove_all(dir);
  return r;
}

fs::path morning_archive() {
  const fs::path dir = fs::path(kBuildDir) / "test-scratch" / "experimenter" / "morning-campaign";
  fs::create_directories(dir);
  const fs::path archive = dir / "archive.db";
  const int lock = ::open((dir / "lock").c_str(), O_RDWR | O_CREAT, 0644);
  ::flock(lock, LOCK_EX);
  const std::string want = stamp();
  if (!fs::exists(archive) || read_file(dir / "stamp") != want) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().filename() != "lock") fs::remove_all(entry.path());
    const auto r = run_program(
        {autoexp_binary().string(), "run", (testdata() / "morning" / "tablesetting.yaml").string(),
         "--archive", archive.string()},
        {}, dir);
    if (r.exit_code != 0) {
      ::close(lock);
      throw std::runtime_error("autoexp run failed (" + std::to_string(r.exit_code) +
                               "): " + r.err);
    }
    std::ofstream(dir / "stamp") << want;
  }
  ::close(lock);
  return archive;
}

}  // namespace autoexp::experimenter::testing
