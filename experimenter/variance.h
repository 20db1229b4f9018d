// Sampling of the task variance of one episode (thesis 5.8.2), deterministic in the seed.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "experimenter/experiment.h"

namespace autoexp::experimenter {

/// Thrown for a `--set NAME=VALUE` that names no variance or gives a value it cannot take.
class VarianceOverrideError : public std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Options of one draw.
struct VarianceOptions {
  bool use_defaults = false;                     ///< `--no-variance`: defaults only
  std::map<std::string, std::string> overrides;  ///< `--set NAME=VALUE`, as given
};

/// Draws one value per variance from generators seeded by `episode_seed` (one stream per
/// variance name, so adding a variance does not change the others). Returns a JSON object
/// with sorted keys: choice → symbol string; multiple-choice → array of symbols in item
/// order; [percentage, range] → number; [integer, range] → integer.
///  - multiple-choice: each item is taken with probability 1/2, or mean-amount/|items|
///    when mean-amount is set; an empty draw is redrawn unless allow-empty.
///  - ranges: uniform, or for `distribution: normal` a normal centred in the range with
///    sigma = width/6, truncated to the range by rejection (integers: rounded draws from
///    [lo-0.5, hi+0.5)).
///  - without variance, ranges draw from the default [lo, hi] (a scalar default is fixed).
nlohmann::json sample_variance(const std::vector<TaskVariance>& variances,
                               std::uint64_t episode_seed, const VarianceOptions& options);

/// Checks `--set` overrides against the variances; throws VarianceOverrideError.
void validate_overrides(const std::vector<TaskVariance>& variances,
                        const std::map<std::string, std::string>& overrides);

}  // namespace autoexp::experimenter
