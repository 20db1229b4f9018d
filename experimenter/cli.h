// The supervisor's `autoexp` sub-commands: run, validate, status.
#pragma once

#include <CLI/CLI.hpp>

namespace autoexp::experimenter {

/// Adds run, validate and status to `app`. Commands throw CLI::RuntimeError(code) to exit
/// non-zero after printing their own error (2 = bad input, 130 = interrupted).
void add_commands(CLI::App& app);

}  // namespace autoexp::experimenter
