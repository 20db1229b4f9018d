// The `autoexp` sub-commands that learners/ provides, registered on the shared CLI11 app.
#pragma once

#include <CLI/CLI.hpp>

namespace autoexp::learners {

/// Adds this module's sub-commands to `app`. A command signals a non-zero exit code by
/// throwing CLI::RuntimeError(code) after printing its own one-line error.
void add_commands(CLI::App& app);

}  // namespace autoexp::learners
