// Counting recoveries of caught failures.
#include "learners/failure_strategies.h"

#include <algorithm>

#include "recorder/episode_data.h"

namespace autoexp::learners {

FailureStrategies learn_failure_strategies(const ExperienceSet& set,
                                           const std::string& handler_task) {
  std::map<StrategyKey, std::map<std::string, std::pair<std::int64_t, std::int64_t>>> counts;
  for (const auto& m : set.memories) {
    std::map<std::int64_t, const recorder::ContextRecord*> contexts;
    for (const auto& c : m.contexts) contexts[c.id] = &c;
    std::map<std::int64_t, const recorder::FailureRecord*> failures;
    for (const auto& f : m.failures) failures[f.id] = &f;
    // Per handler context: caught failure classes and strategies, in order.
    std::map<std::int64_t, std::vector<std::string>> caught, tried;
    for (const auto& h : m.failure_handling) {
      if (h.action != recorder::FailureAction::kCaught) continue;
      auto f = failures.find(h.failure_id);
      if (f != failures.end()) caught[h.context_id].push_back(f->second->failure_class);
    }
    for (const auto& p : m.parameters) {
      if (p.name != "strategy") continue;
      if (const auto* s = std::get_if<std::string>(&p.value)) tried[p.context_id].push_back(*s);
    }
    for (const auto& [context_id, strategies] : tried) {
      auto c = contexts.find(context_id);
      if (c == contexts.end() || c->second->task_type != handler_task) continue;
      auto parent = contexts.find(c->second->parent_id);
      const std::string owner = parent == contexts.end() ? "" : parent->second->task_type;
      const auto& classes = caught[context_id];
      const bool succeeded = c->second->success.value_or(false);
      for (std::size_t i = 0; i < strategies.size(); ++i) {
        const std::string failure = i < classes.size() ? classes[i] : std::string("Failure");
        auto& n = counts[{owner, failure}][strategies[i]];
        ++n.first;
        if (succeeded && i + 1 == strategies.size()) ++n.second;
      }
    }
  }
  FailureStrategies out;
  for (const auto& [key, by_strategy] : counts) {
    auto& v = out[key];
    for (const auto& [name, n] : by_strategy) {
      v.push_back({name, n.first, n.second,
                   (static_cast<double>(n.second) + 1) / (static_cast<double>(n.first) + 2)});
    }
    std::sort(v.begin(), v.end(), [](const StrategyRecord& a, const StrategyRecord& b) {
      if (a.rate != b.rate) return a.rate > b.rate;
      return a.strategy < b.strategy;
    });
  }
  return out;
}

nlohmann::json failure_strategies_json(const FailureStrategies& strategies) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, records] : strategies) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& s : records) {
      r.push_back({{"strategy", s.strategy},
                   {"tries", s.tries},
                   {"recoveries", s.recoveries},
                   {"rate", s.rate}});
    }
    list.push_back({{"task", key.first}, {"failure", key.second}, {"strategies", std::move(r)}});
  }
  return {{"format", "autoexp-failure-strategies"}, {"version", 1}, {"strategies", list}};
}

}  // namespace autoexp::learners
