// Merging the episodes' failure taxonomies and mapping learned strategies onto their nodes.
#include "learners/failure_taxonomy_learning.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "learners/proportion_interval.h"

namespace autoexp::learners {

namespace {

struct Counts {
  long tried = 0;
  long recovered = 0;
  long repeated = 0;   ///< retries that failed at the same node again
  long escalated = 0;  ///< tries after which the construct was left by a failure after all
  long tried_with_escalation = 0;  ///< the tries of memories that record "escalated"
};

struct MergedNode {
  int parent = -1;
  std::string level;
  std::string value;
  long occurrences = 0;
  std::map<std::string, Counts> strategies;
};

double laplace_rate(const Counts& c) {
  return (static_cast<double>(c.recovered) + 1.0) / (static_cast<double>(c.tried) + 2.0);
}

// The learned strategy of one node, or "" when its evidence does not decide. Strategies tried
// fewer than min_tries times are not judged yet; "escalate" never recovers where it is used.
std::string learned_strategy(const MergedNode& node, const TaxonomyLearningOptions& options) {
  if (node.level != "details") return {};
  const std::pair<const std::string, Counts>* best = nullptr;
  const std::pair<const std::string, Counts>* least_tried = nullptr;
  std::size_t alternatives = 0;
  for (const auto& entry : node.strategies) {
    if (entry.first == "escalate") continue;
    ++alternatives;
    if (entry.second.tried < options.min_tries) {
      if (!least_tried || entry.second.tried < least_tried->second.tried) least_tried = &entry;
    } else if (!best || laplace_rate(entry.second) > laplace_rate(best->second)) {
      best = &entry;
    }
  }
  if (!best) return {};  // nothing judged: the plan's own handlers decide
  if (laplace_rate(best->second) >= options.futile_rate)
    return alternatives > 1 ? best->first : std::string();  // the proven one, if there is a choice
  // Everything judged is futile here: try an alternative not judged yet, else hand the
  // failure to the parent at once — but only where the construct let a failure out after
  // (nearly) every try anyway (in memories that do not record that: where the strategies
  // kept repeating the same failure). A strategy that moves on (next location) or gives up
  // (give up the task) is not credited when a later step succeeds, and escalating it would
  // end the search or the whole table instead: there the construct mostly does not escalate.
  if (least_tried) return least_tried->first;
  for (const auto& [name, c] : node.strategies) {
    if (name == "escalate" || c.tried < options.min_tries) continue;
    // A rescue seen here proves the way out: handing the failure on would lose it, and what
    // the parent does instead (searching the rest of the kitchen for an object lying here
    // unseen at the first look) costs more than the retry.
    if (c.recovered > 0) return {};
    const bool repeating = 2 * c.repeated >= c.tried;
    if (c.tried_with_escalation >= options.min_tries) {
      // Recorded escalations decide: a construct that survived its retries (gave the task
      // up, say) must not be made to let the failure out, out of the top plan even; nor
      // one that may survive them often enough, for all the evidence shows.
      const long kept = c.tried_with_escalation - c.escalated;
      const double kept_bound =
          wilson_interval(kept, c.tried_with_escalation, options.hopeless_z).second;
      if (kept_bound >= options.hopeless_rate) return {};
    } else if (!repeating) {
      return {};  // older memories: only repeating the same failure shows futility
    }
  }
  return "escalate";
}

// Reads an integer field of a recorded taxonomy node.
long count_field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return 0;
  if (!j.at(key).is_number_integer())
    throw ExperienceError(where, fmt::format("{}: expected an integer", key));
  return j.at(key).get<long>();
}

}  // namespace

nlohmann::json learn_failure_taxonomy(const ExperienceSet& set,
                                      const TaxonomyLearningOptions& options) {
  std::vector<MergedNode> nodes{MergedNode{-1, "root", "any failed task", 0, {}}};
  std::map<std::tuple<int, std::string, std::string>, int> index;  // (parent, level, value)
  for (std::size_t e = 0; e < set.memories.size(); ++e) {
    const auto& metadata = set.memories[e].metadata;
    const auto it = std::find_if(metadata.begin(), metadata.end(),
                                 [](const auto& kv) { return kv.first == "failure-taxonomy"; });
    if (it == metadata.end()) continue;
    const std::string episode =
        fmt::format("episode {} (em_episodes.id)", set.episodes.at(e).em_episode_id);
    const nlohmann::json taxonomy = nlohmann::json::parse(it->second, nullptr, false);
    if (!taxonomy.is_object() || !taxonomy.contains("nodes") || !taxonomy.at("nodes").is_array())
      throw ExperienceError(episode, "failure-taxonomy metadata: expected {\"nodes\": [...]}");
    std::vector<int> merged_id;  // recorded id -> merged id
    for (const auto& n : taxonomy.at("nodes")) {
      const std::string where =
          fmt::format("{}: failure-taxonomy nodes[{}]", episode, merged_id.size());
      if (!n.is_object() || !n.contains("level") || !n.contains("value") ||
          !n.at("level").is_string() || !n.at("value").is_string())
        throw ExperienceError(where, "expected an object with level and value strings");
      int id = 0;
      if (merged_id.empty()) {
        if (n.at("level") != "root") throw ExperienceError(where, "expected the root first");
      } else {
        const long parent = count_field(n, "parent", where);
        if (parent < 0 || parent >= static_cast<long>(merged_id.size()))
          throw ExperienceError(where, "parent: expected the id of an earlier node");
        const int merged_parent = merged_id[static_cast<std::size_t>(parent)];
        const auto key = std::make_tuple(merged_parent, n.at("level").get<std::string>(),
                                         n.at("value").get<std::string>());
        auto [slot, fresh] = index.emplace(key, static_cast<int>(nodes.size()));
        if (fresh) nodes.push_back({merged_parent, std::get<1>(key), std::get<2>(key), 0, {}});
        id = slot->second;
      }
      merged_id.push_back(id);
      MergedNode& m = nodes[static_cast<std::size_t>(id)];
      m.occurrences += count_field(n, "occurrences", where);
      if (n.contains("strategies") && n.at("strategies").is_object()) {
        for (const auto& [name, stats] : n.at("strategies").items()) {
          m.strategies[name].tried += count_field(stats, "tried", where);
          m.strategies[name].recovered += count_field(stats, "recovered", where);
          m.strategies[name].repeated += count_field(stats, "repeated", where);
          if (stats.contains("escalated")) {
            m.strategies[name].escalated += count_field(stats, "escalated", where);
            m.strategies[name].tried_with_escalation += count_field(stats, "tried", where);
          }
        }
      }
    }
  }

  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const MergedNode& n = nodes[i];
    nlohmann::json strategies = nlohmann::json::object();
    for (const auto& [name, c] : n.strategies)
      strategies[name] = {{"tried", c.tried},
                          {"recovered", c.recovered},
                          {"repeated", c.repeated},
                          {"escalated", c.escalated}};
    const std::string learned = learned_strategy(n, options);
    list.push_back(
        {{"id", i},
         {"parent", n.parent},
         {"level", n.level},
         {"value", n.value},
         {"strategy", learned.empty() ? nlohmann::json(nullptr) : nlohmann::json(learned)},
         {"occurrences", n.occurrences},
         {"strategies", std::move(strategies)}});
  }
  return {{"format", "autoexp-failure-taxonomy"},
          {"version", 1},
          {"learned",
           {{"min_tries", options.min_tries},
            {"futile_rate", options.futile_rate},
            {"hopeless_rate", options.hopeless_rate},
            {"hopeless_z", options.hopeless_z},
            {"episodes", set.memories.size()}}},
          {"nodes", std::move(list)}};
}

}  // namespace autoexp::learners
