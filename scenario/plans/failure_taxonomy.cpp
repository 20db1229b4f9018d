// FailureTaxonomy: matching, strategy lookup, counting, merging and JSON persistence.
#include "scenario/plans/failure_taxonomy.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace autoexp::scenario::plans {

namespace {

constexpr const char* kFormat = "autoexp-failure-taxonomy";

std::string key_of(const std::string& level, const std::string& value) {
  return level + "/" + value;
}

}  // namespace

const std::vector<std::string>& FailureTaxonomy::identifying_details() {
  static const std::vector<std::string> keys{"arm", "location", "object-type", "primitive"};
  return keys;
}

std::string details_key(const nlohmann::json& details) {
  nlohmann::json picked = nlohmann::json::object();
  if (details.is_object()) {
    for (const auto& k : FailureTaxonomy::identifying_details()) {
      const auto it = details.find(k);
      if (it != details.end() && !it->is_null()) picked[k] = *it;
    }
  }
  return picked.dump();
}

FailureTaxonomy::FailureTaxonomy() {
  TaxonomyNode root;
  root.level = "root";
  root.value = "any failed task";
  nodes_.push_back(root);
}

int FailureTaxonomy::lookup(int parent, const std::string& level, const std::string& value) const {
  const auto& children = nodes_.at(static_cast<std::size_t>(parent)).children;
  const auto it = children.find(key_of(level, value));
  return it == children.end() ? -1 : it->second;
}

int FailureTaxonomy::child(int parent, const std::string& level, const std::string& value,
                           bool create) {
  const int found = lookup(parent, level, value);
  if (found >= 0 || !create) return found;
  TaxonomyNode n;
  n.id = static_cast<int>(nodes_.size());
  n.parent = parent;
  n.level = level;
  n.value = value;
  nodes_.push_back(n);
  nodes_[static_cast<std::size_t>(parent)].children[key_of(level, value)] = n.id;
  return n.id;
}

int FailureTaxonomy::observe(const std::string& parent_task, const std::string& failed_task,
                             const std::string& failure_class, const nlohmann::json& details) {
  int n = 0;
  nodes_[0].occurrences++;
  n = child(n, "parent-task", parent_task, true);
  nodes_[static_cast<std::size_t>(n)].occurrences++;
  n = child(n, "failed-task", failed_task, true);
  nodes_[static_cast<std::size_t>(n)].occurrences++;
  n = child(n, "failure", failure_class, true);
  nodes_[static_cast<std::size_t>(n)].occurrences++;
  n = child(n, "details", details_key(details), true);
  nodes_[static_cast<std::size_t>(n)].occurrences++;
  return n;
}

std::optional<std::string> FailureTaxonomy::strategy_for(int node) const {
  for (int n = node; n >= 0; n = nodes_.at(static_cast<std::size_t>(n)).parent) {
    const auto& s = nodes_.at(static_cast<std::size_t>(n)).strategy;
    if (s) return s;
  }
  return std::nullopt;
}

void FailureTaxonomy::set_strategy(int node, std::string strategy) {
  nodes_.at(static_cast<std::size_t>(node)).strategy = std::move(strategy);
}

void FailureTaxonomy::record_try(int node, const std::string& strategy) {
  for (int n = node; n >= 0; n = nodes_.at(static_cast<std::size_t>(n)).parent) {
    nodes_[static_cast<std::size_t>(n)].strategies[strategy].tried++;
  }
}

void FailureTaxonomy::record_recovery(int node, const std::string& strategy) {
  for (int n = node; n >= 0; n = nodes_.at(static_cast<std::size_t>(n)).parent) {
    nodes_[static_cast<std::size_t>(n)].strategies[strategy].recovered++;
  }
}

void FailureTaxonomy::record_repeat(int node, const std::string& strategy) {
  for (int n = node; n >= 0; n = nodes_.at(static_cast<std::size_t>(n)).parent) {
    nodes_[static_cast<std::size_t>(n)].strategies[strategy].repeated++;
  }
}

void FailureTaxonomy::record_escalation(int node, const std::string& strategy) {
  for (int n = node; n >= 0; n = nodes_.at(static_cast<std::size_t>(n)).parent) {
    nodes_[static_cast<std::size_t>(n)].strategies[strategy].escalated++;
  }
}

int FailureTaxonomy::find(const std::string& parent_task, const std::string& failed_task,
                          const std::string& failure_class, const nlohmann::json& details) const {
  int n = lookup(0, "parent-task", parent_task);
  if (n < 0 || failed_task.empty()) return n;
  n = lookup(n, "failed-task", failed_task);
  if (n < 0 || failure_class.empty()) return n;
  n = lookup(n, "failure", failure_class);
  if (n < 0 || details.is_null()) return n;
  return lookup(n, "details", details_key(details));
}

void FailureTaxonomy::merge(const FailureTaxonomy& other) {
  // Other's node id -> ours, parents before children (ids are in creation order).
  std::vector<int> map(other.nodes_.size(), 0);
  for (const auto& on : other.nodes_) {
    int mine = 0;
    if (on.parent >= 0) {
      mine = child(map[static_cast<std::size_t>(on.parent)], on.level, on.value, true);
    }
    map[static_cast<std::size_t>(on.id)] = mine;
    TaxonomyNode& n = nodes_[static_cast<std::size_t>(mine)];
    n.occurrences += on.occurrences;
    if (on.strategy) n.strategy = on.strategy;
    for (const auto& [name, stats] : on.strategies) {
      n.strategies[name].tried += stats.tried;
      n.strategies[name].recovered += stats.recovered;
      n.strategies[name].repeated += stats.repeated;
      n.strategies[name].escalated += stats.escalated;
    }
  }
}

nlohmann::json FailureTaxonomy::to_json() const {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : nodes_) {
    nlohmann::json strategies = nlohmann::json::object();
    for (const auto& [name, s] : n.strategies) {
      strategies[name] = {{"tried", s.tried},
                          {"recovered", s.recovered},
                          {"repeated", s.repeated},
                          {"escalated", s.escalated}};
    }
    nodes.push_back({{"id", n.id},
                     {"parent", n.parent},
                     {"level", n.level},
                     {"value", n.value},
                     {"strategy", n.strategy ? nlohmann::json(*n.strategy) : nlohmann::json()},
                     {"occurrences", n.occurrences},
                     {"strategies", strategies}});
  }
  return {{"format", kFormat}, {"version", 1}, {"nodes", nodes}};
}

void FailureTaxonomy::clear_counts() {
  for (auto& n : nodes_) {
    n.occurrences = 0;
    n.strategies.clear();
  }
}

FailureTaxonomy FailureTaxonomy::from_json(const nlohmann::json& json) {
  auto fail = [](const std::string& path, const std::string& what) {
    throw TaxonomyError(fmt::format("taxonomy: {}: {}", path, what));
  };
  if (!json.is_object()) fail("(top)", "expected an object");
  if (json.value("format", std::string()) != kFormat) {
    fail("format", std::string("expected \"") + kFormat + "\"");
  }
  if (!json.contains("version") || json.at("version") != 1) fail("version", "expected 1");
  if (!json.contains("nodes") || !json.at("nodes").is_array() || json.at("nodes").empty()) {
    fail("nodes", "expected a non-empty array");
  }
  FailureTaxonomy t;
  t.nodes_.clear();
  const auto& nodes = json.at("nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = fmt::format("nodes[{}]", i);
    const auto& j = nodes[i];
    if (!j.is_object()) fail(at, "expected an object");
    auto integer = [&](const char* key) {
      if (!j.contains(key) || !j.at(key).is_number_integer())
        fail(at + "." + key, "expected an integer");
      return j.at(key).get<long>();
    };
    auto text = [&](const char* key) {
      if (!j.contains(key) || !j.at(key).is_string()) fail(at + "." + key, "expected a string");
      return j.at(key).get<std::string>();
    };
    TaxonomyNode n;
    n.id = static_cast<int>(integer("id"));
    if (n.id != static_cast<int>(i)) fail(at + ".id", fmt::format("expected {} (ids in order)", i));
    n.parent = static_cast<int>(integer("parent"));
    if ((i == 0 && n.parent != -1) || (i > 0 && (n.parent < 0 || n.parent >= n.id))) {
      fail(at + ".parent",
           i == 0 ? "expected -1 for the root" : "expected the id of an earlier node");
    }
    n.level = text("level");
    static const std::vector<std::string> levels{"root", "parent-task", "failed-task", "failure",
                                                 "details"};
    const auto depth = std::find(levels.begin(), levels.end(), n.level);
    if (depth == levels.end()) {
      fail(at + ".level", "expected root, parent-task, failed-task, failure or details");
    }
    if (i > 0) {
      const auto& parent_level = t.nodes_[static_cast<std::size_t>(n.parent)].level;
      const auto parent_depth = std::find(levels.begin(), levels.end(), parent_level);
      if (depth - parent_depth != 1) fail(at + ".level", "expected the level below its parent's");
    } else if (n.level != "root") {
      fail(at + ".level", "expected root");
    }
    n.value = text("value");
    if (j.contains("strategy") && !j.at("strategy").is_null()) {
      if (!j.at("strategy").is_string()) fail(at + ".strategy", "expected null or a string");
      n.strategy = j.at("strategy").get<std::string>();
    }
    n.occurrences = j.contains("occurrences") ? integer("occurrences") : 0;
    if (j.contains("strategies")) {
      const auto& s = j.at("strategies");
      if (!s.is_object()) fail(at + ".strategies", "expected an object");
      for (const auto& [name, stats] : s.items()) {
        const std::string sp = at + ".strategies." + name;
        if (!stats.is_object() || !stats.value("tried", nlohmann::json()).is_number_integer() ||
            !stats.value("recovered", nlohmann::json()).is_number_integer()) {
          fail(sp, "expected {\"tried\": integer, \"recovered\": integer}");
        }
        const auto repeated = stats.value("repeated", nlohmann::json(0));
        if (!repeated.is_number_integer()) fail(sp + ".repeated", "expected an integer");
        const auto escalated = stats.value("escalated", nlohmann::json(0));
        if (!escalated.is_number_integer()) fail(sp + ".escalated", "expected an integer");
        n.strategies[name] = {stats.at("tried").get<long>(), stats.at("recovered").get<long>(),
                              repeated.get<long>(), escalated.get<long>()};
      }
    }
    if (i > 0) {
      auto& siblings = t.nodes_[static_cast<std::size_t>(n.parent)].children;
      if (!siblings.emplace(key_of(n.level, n.value), n.id).second) {
        fail(at, "duplicate of an earlier node with the same parent, level and value");
      }
    }
    t.nodes_.push_back(n);
  }
  return t;
}

FailureTaxonomy FailureTaxonomy::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw TaxonomyError(file.string() + ": cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw TaxonomyError(file.string() + ": not JSON: " + e.what());
  }
  try {
    return from_json(j);
  } catch (const TaxonomyError& e) {
    throw TaxonomyError(file.string() + ": " + e.what());
  }
}

void FailureTaxonomy::save(const std::filesystem::path& file) const {
  std::ofstream out(file);
  out << to_json().dump(2) << "\n";
  if (!out) throw TaxonomyError(file.string() + ": cannot write");
}

}  // namespace autoexp::scenario::plans
