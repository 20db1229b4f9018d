// Helpers shared by the experimenter tests: test data paths and scratch directories.
#pragma once

#include <filesystem>
#include <string>

#include "experimenter/experiment.h"

namespace autoexp::experimenter::testing {

/// tests/experimenter/testdata (absolute).
std::filesystem::path testdata();
/// A fresh, empty scratch directory under the build tree, unique per call.
std::filesystem::path scratch_dir(const std::string& name);
/// Parses YAML text as if it were a file in testdata/ (relative commands resolve there).
Experiment experiment_from(const std::string& yaml);
/// The built `autoexp` program.
std::filesystem::path autoexp_binary();

}  // namespace autoexp::experimenter::testing
