// The tablesetter's `run` sub-command: one table-setting episode as the supervisor's worker
// (DESIGN.md supervisor <-> worker contract).
#pragma once

#include <CLI/CLI.hpp>

namespace autoexp::scenario::tablesetter {

/// Registers `run` on `app`.
void add_run_command(CLI::App& app);

}  // namespace autoexp::scenario::tablesetter
