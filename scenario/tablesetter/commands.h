// The tablesetter's sub-commands (tasks, sample-problems, render, objects-xml), registered on a
// CLI11 app. Each prints its own one-line error and throws CLI::RuntimeError(code) on failure.
#pragma once

#include <CLI/CLI.hpp>

namespace autoexp::scenario::tablesetter {

/// Registers every sub-command on `app`.
void add_commands(CLI::App& app);

}  // namespace autoexp::scenario::tablesetter
