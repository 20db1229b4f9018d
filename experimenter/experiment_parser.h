// Loading and strict validation of experiment descriptions (YAML, thesis 5.8.2 + `campaign:`).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// Every problem found in an experiment description, each as
/// "FILE:LINE:COL: what is wrong; what was expected" (1-based line and column).
class ExperimentError : public std::runtime_error {
 public:
  explicit ExperimentError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Reads and validates `file`. Unknown keys, wrong types, missing required fields, empty
/// item lists, ranges with lo > hi, defaults outside their range and duplicate names are
/// errors; all of them are collected and thrown together as ExperimentError.
Experiment load_experiment(const std::filesystem::path& file);

/// Same as load_experiment, from text; `file` is only used in messages and provenance.
Experiment parse_experiment(const std::string& text, const std::filesystem::path& file);

}  // namespace autoexp::experimenter
