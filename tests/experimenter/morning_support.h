// Shared by the report, ask, replay and export tests: one real campaign of the deterministic
// test worker (morning_worker) run by the real `autoexp run`, made once per build and reused
// by every test process; and a helper to run programs and capture their output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace autoexp::experimenter::testing {

/// The archive of that campaign (24 episodes, 2 jobs, seed 20240607). Rebuilt when the
/// autoexp or morning_worker binaries or the experiment file changed; guarded by a lock file
/// so that parallel test processes make it once.
std::filesystem::path morning_archive();

/// What a program did.
struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
};
/// Runs `argv` (argv[0] is the program path) with extra environment entries, waits, and
/// returns its exit code and output. No shell is involved. Runs in `cwd` when given.
ProgramRun run_program(const std::vector<std::string>& argv,
                       const std::vector<std::string>& extra_env = {},
                       const std::filesystem::path& cwd = {});

}  // namespace autoexp::experimenter::testing
