// Learned failure handling (issue 8): which recovery strategies followed a caught failure of
// a task and then succeeded. The plans record each WithFailureHandling context with the
// failures it caught and a "strategy" annotation per recovery tried; a strategy recovered
// when it was the last one tried in a context that ended successfully.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"

namespace autoexp::learners {

/// How often one strategy was tried for a (task, failure class) and how often it recovered.
struct StrategyRecord {
  std::string strategy;
  std::int64_t tries = 0;
  std::int64_t recoveries = 0;
  double rate = 0;  ///< (recoveries + 1) / (tries + 2)
};

/// Key: the task type whose handler caught it and the failure class.
using StrategyKey = std::pair<std::string, std::string>;

/// Strategies per key, best rate first (then name).
using FailureStrategies = std::map<StrategyKey, std::vector<StrategyRecord>>;

/// Counts the strategies of the memories of `set`; `handler_task` is the context type of the
/// recorded failure handlers.
FailureStrategies learn_failure_strategies(const ExperienceSet& set,
                                           const std::string& handler_task = "WithFailureHandling");

/// {"format": "autoexp-failure-strategies", "version": 1, "strategies": [...]}
nlohmann::json failure_strategies_json(const FailureStrategies& strategies);

}  // namespace autoexp::learners
