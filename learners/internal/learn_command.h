// Registration of `autoexp learn` (learners/learn.h does the work).
#pragma once

#include <CLI/CLI.hpp>

namespace autoexp::learners::internal {

/// Adds the `learn` sub-command to `app`.
void add_learn_command(CLI::App& app);

}  // namespace autoexp::learners::internal
