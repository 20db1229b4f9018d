// Algorithm 5.3 (task tree generalization) and the tree's JSON form.
#include "learners/generalized_task_tree.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "learners/internal/json_fields.h"

namespace autoexp::learners {

namespace {

constexpr const char* kFormat = "autoexp-task-tree";
constexpr int kVersion = 1;

// What the generalization needs to know about one memory beyond its task instances.
struct MemoryIndex {
  const recorder::EpisodeData* data = nullptr;
  std::set<std::pair<std::int64_t, std::string>> thrown;  // (context, class) of failures
  std::vector<bool> child_failed;                         // by context id
};

MemoryIndex index_memory(const recorder::EpisodeData& data) {
  MemoryIndex m;
  m.data = &data;
  for (const auto& f : data.failures) m.thrown.emplace(f.context_id, f.failure_class);
  m.child_failed.assign(data.contexts.size() + 1, false);
  for (const auto& c : data.contexts) {
    if (c.parent_id > 0 && c.success && !*c.success) m.child_failed[c.parent_id] = true;
  }
  return m;
}

// Per-node tallies while building.
struct Tally {
  std::vector<FeatureRow> rows;
  std::set<std::pair<std::int64_t, std::int64_t>> parents;  // (episode, parent context)
  std::map<std::string, std::int64_t> failed, escalated, originated;
  std::vector<double> durations;
  double sibling_index_sum = 0;
};

void finish_stats(GttNode& node, Tally& t) {
  // Columns and value vectors of the individuals.
  std::set<std::string> names;
  for (const auto& row : t.rows) {
    for (const auto& [name, f] : row) {
      if (!std::holds_alternative<std::monostate>(f)) names.insert(name);
    }
  }
  node.columns.assign(names.begin(), names.end());
  for (std::size_t i = 0; i < node.individuals.size(); ++i) {
    auto& values = node.individuals[i].values;
    values.reserve(node.columns.size());
    for (const auto& c : node.columns) {
      auto it = t.rows[i].find(c);
      values.push_back(it == t.rows[i].end() ? Feature{} : it->second);
    }
  }
  // Durations.
  DurationStats& d = node.duration;
  d.n = static_cast<std::int64_t>(t.durations.size());
  if (d.n > 0) {
    double sum = 0;
    d.min = d.max = t.durations.front();
    for (double v : t.durations) {
      sum += v;
      d.min = std::min(d.min, v);
      d.max = std::max(d.max, v);
    }
    d.mean = sum / static_cast<double>(d.n);
    double squares = 0;
    for (double v : t.durations) squares += (v - d.mean) * (v - d.mean);
    d.sd = d.n > 1 ? std::sqrt(squares / static_cast<double>(d.n - 1)) : 0.0;
  }
  // Failure origin and escalation shares.
  for (const auto& [klass, n] : t.failed) {
    node.origin[klass] = static_cast<double>(t.originated[klass]) / static_cast<double>(n);
    node.escalation[klass] = static_cast<double>(t.escalated[klass]) / static_cast<double>(n);
  }
}

void finish_tree(GttNode& node, std::map<const GttNode*, Tally>& tallies) {
  for (auto& [type, child] : node.children) {
    Tally& t = tallies[child.get()];
    finish_stats(*child, t);
    const double ran = static_cast<double>(t.parents.size());
    if (node.path.empty()) {  // top level: share of the memories
      child->presence =
          node.instances > 0 ? std::min(1.0, ran / static_cast<double>(node.instances)) : 1.0;
    } else {  // ran it, or succeeded without it
      double without = 0;
      for (const auto& ind : node.individuals) {
        if (ind.outcome == recorder::kSuccessOutcome &&
            !t.parents.count({ind.episode, ind.context}))
          ++without;
      }
      child->presence = ran + without > 0 ? ran / (ran + without) : 1.0;
    }
    child->order =
        child->instances > 0 ? t.sibling_index_sum / static_cast<double>(child->instances) : 0.0;
    finish_tree(*child, tallies);
  }
}

nlohmann::json node_json(const GttNode& n, std::size_t limit) {
  nlohmann::json j;
  j["task"] = n.path.empty() ? kGeneralizedRoot : n.task_type;
  j["instances"] = n.instances;
  j["outcomes"] = n.outcomes;
  j["duration"] = {{"n", n.duration.n},
                   {"mean", n.duration.mean},
                   {"sd", n.duration.sd},
                   {"min", n.duration.min},
                   {"max", n.duration.max}};
  j["presence"] = n.presence;
  j["order"] = n.order;
  j["origin"] = n.origin;
  j["escalation"] = n.escalation;
  j["columns"] = n.columns;
  nlohmann::json rows = nlohmann::json::array();
  const std::size_t total = n.individuals.size();
  const std::size_t kept = limit == 0 || total <= limit ? total : limit;
  for (std::size_t k = 0; k < kept; ++k) {
    const Individual& ind = n.individuals[kept == total ? k : k * total / kept];
    nlohmann::json r = nlohmann::json::array(
        {ind.episode, ind.context, ind.outcome,
         ind.duration ? nlohmann::json(*ind.duration) : nlohmann::json(nullptr)});
    for (const auto& v : ind.values) r.push_back(feature_json(v));
    rows.push_back(std::move(r));
  }
  j["individuals"] = std::move(rows);
  nlohmann::json children = nlohmann::json::array();
  for (const auto& [type, c] : n.children) children.push_back(node_json(*c, limit));
  j["children"] = std::move(children);
  return j;
}

std::map<std::string, double> share_map(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw std::invalid_argument(path + ": expected an object");
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.items()) {
    if (!v.is_number()) throw std::invalid_argument(path + "." + k + ": expected a number");
    out[k] = v.get<double>();
  }
  return out;
}

std::unique_ptr<GttNode> node_from_json(const nlohmann::json& j, std::vector<std::string> path,
                                        const std::string& where) {
  using namespace internal;
  auto n = std::make_unique<GttNode>();
  const std::string task = string_field(j, "task", where);
  if (!path.empty() || where != "root") {
    n->task_type = task;
    path.push_back(task);
  }
  n->path = path;
  n->instances = integer_field(j, "instances", where);
  const auto& outcomes = field(j, "outcomes", where);
  if (!outcomes.is_object()) throw std::invalid_argument(where + ".outcomes: expected an object");
  for (const auto& [k, v] : outcomes.items()) {
    if (!v.is_number_integer()) {
      throw std::invalid_argument(where + ".outcomes." + k + ": expected an integer");
    }
    n->outcomes[k] = v.get<std::int64_t>();
  }
  const auto& d = field(j, "duration", where);
  n->duration.n = integer_field(d, "n", where + ".duration");
  n->duration.mean = number_field(d, "mean", where + ".duration");
  n->duration.sd = number_field(d, "sd", where + ".duration");
  n->duration.min = number_field(d, "min", where + ".duration");
  n->duration.max = number_field(d, "max", where + ".duration");
  n->presence = number_field(j, "presence", where);
  n->order = number_field(j, "order", where);
  n->origin = share_map(field(j, "origin", where), where + ".origin");
  n->escalation = share_map(field(j, "escalation", where), where + ".escalation");
  for (const auto& c : array_field(j, "columns", where)) {
    if (!c.is_string()) throw std::invalid_argument(where + ".columns: expected strings");
    n->columns.push_back(c.get<std::string>());
  }
  const auto& rows = array_field(j, "individuals", where);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string rp = fmt::format("{}.individuals[{}]", where, r);
    const auto& row = rows[r];
    if (!row.is_array() || row.size() != 4 + n->columns.size() || !row[0].is_number_integer() ||
        !row[1].is_number_integer() || !row[2].is_string() ||
        !(row[3].is_null() || row[3].is_number())) {
      throw std::invalid_argument(
          rp + fmt::format(": expected [episode, context, outcome, duration, {} values]",
                           n->columns.size()));
    }
    Individual ind;
    ind.episode = row[0].get<std::int64_t>();
    ind.context = row[1].get<std::int64_t>();
    ind.outcome = row[2].get<std::string>();
    if (row[3].is_number()) ind.duration = row[3].get<double>();
    for (std::size_t c = 0; c < n->columns.size(); ++c) {
      ind.values.push_back(feature_from_json(row[4 + c], fmt::format("{}[{}]", rp, 4 + c)));
    }
    n->individuals.push_back(std::move(ind));
  }
  const auto& children = array_field(j, "children", where);
  for (std::size_t c = 0; c < children.size(); ++c) {
    auto child = node_from_json(children[c], n->path, fmt::format("{}.children[{}]", where, c));
    const std::string type = child->task_type;
    if (!n->children.emplace(type, std::move(child)).second) {
      throw std::invalid_argument(
          fmt::format("{}.children[{}]: task type '{}' appears twice", where, c, type));
    }
  }
  return n;
}

}  // namespace

const GttNode* GttNode::child(const std::string& type) const {
  auto it = children.find(type);
  return it == children.end() ? nullptr : it->second.get();
}

FeatureRow GttNode::features(std::size_t i) const {
  FeatureRow row;
  const auto& values = individuals.at(i).values;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (!std::holds_alternative<std::monostate>(values[c])) row[columns[c]] = values[c];
  }
  return row;
}

std::size_t GttNode::size() const {
  std::size_t n = 1;
  for (const auto& [t, c] : children) n += c->size();
  return n;
}

GeneralizedTaskTree::GeneralizedTaskTree() : root_(std::make_unique<GttNode>()) {}

GeneralizedTaskTree GeneralizedTaskTree::build(const ExperienceSet& set) {
  GeneralizedTaskTree tree;
  GttNode& root = *tree.root_;
  root.instances = static_cast<std::int64_t>(set.episodes.size());

  std::map<std::int64_t, MemoryIndex> memories;
  for (std::size_t i = 0; i < set.memories.size(); ++i) {
    memories.emplace(set.episodes[i].em_episode_id, index_memory(set.memories[i]));
  }

  std::map<const GttNode*, Tally> tallies;
  for (const auto& t : set.instances) {
    // The node of this context's path (CombineTree: reuse existing paths, add new nodes).
    GttNode* node = &root;
    for (const auto& type : t.path) {
      auto& slot = node->children[type];
      if (!slot) {
        slot = std::make_unique<GttNode>();
        slot->task_type = type;
        slot->path = node->path;
        slot->path.push_back(type);
      }
      node = slot.get();
    }
    Tally& tally = tallies[node];
    ++node->instances;
    ++node->outcomes[t.outcome];
    if (t.duration_s) tally.durations.push_back(*t.duration_s);
    Individual ind;
    ind.episode = t.episode_id;
    ind.context = t.context_id;
    ind.outcome = t.outcome;
    ind.duration = t.duration_s;
    node->individuals.push_back(std::move(ind));
    tally.rows.push_back(features_of(t));

    // Where it sits in its memory: parent, failure origin and escalation.
    auto mem = memories.find(t.episode_id);
    if (mem == memories.end()) continue;
    const auto& contexts = mem->second.data->contexts;
    if (t.context_id < 1 || t.context_id > static_cast<std::int64_t>(contexts.size())) continue;
    const recorder::ContextRecord& ctx = contexts[t.context_id - 1];
    tally.parents.emplace(t.episode_id, ctx.parent_id);
    tally.sibling_index_sum += static_cast<double>(ctx.sibling_index);
    if (t.outcome == recorder::kSuccessOutcome) continue;
    ++tally.failed[t.outcome];
    if (mem->second.thrown.count({t.context_id, t.outcome}) ||
        !mem->second.child_failed[t.context_id]) {
      ++tally.originated[t.outcome];
    }
    if (ctx.parent_id > 0) {
      const recorder::ContextRecord& parent = contexts[ctx.parent_id - 1];
      if (parent.success && !*parent.success && parent.failure_class == t.outcome) {
        ++tally.escalated[t.outcome];
      }
    } else {
      ++tally.escalated[t.outcome];  // a top-level failure ends the episode
    }
  }
  finish_tree(root, tallies);
  return tree;
}

std::vector<const GttNode*> GttNode::ordered_children() const {
  std::vector<const GttNode*> out;
  for (const auto& [type, c] : children) out.push_back(c.get());
  std::stable_sort(out.begin(), out.end(),
                   [](const GttNode* a, const GttNode* b) { return a->order < b->order; });
  return out;
}

const GttNode* GeneralizedTaskTree::find(std::span<const std::string> path) const {
  const GttNode* node = root_.get();
  for (const auto& type : path) {
    node = node->child(type);
    if (!node) return nullptr;
  }
  return node;
}

std::vector<const GttNode*> GeneralizedTaskTree::nodes_of(const std::string& task_type) const {
  std::vector<const GttNode*> out;
  std::vector<const GttNode*> stack{root_.get()};
  while (!stack.empty()) {
    const GttNode* n = stack.back();
    stack.pop_back();
    if (!n->path.empty() && n->task_type == task_type) out.push_back(n);
    for (auto it = n->children.rbegin(); it != n->children.rend(); ++it) {
      stack.push_back(it->second.get());
    }
  }
  return out;
}

std::vector<std::string> GeneralizedTaskTree::task_types() const {
  std::set<std::string> types;
  std::vector<const GttNode*> stack{root_.get()};
  while (!stack.empty()) {
    const GttNode* n = stack.back();
    stack.pop_back();
    if (!n->path.empty()) types.insert(n->task_type);
    for (const auto& [t, c] : n->children) stack.push_back(c.get());
  }
  return {types.begin(), types.end()};
}

nlohmann::json GeneralizedTaskTree::to_json(std::size_t max_individuals) const {
  return {{"format", kFormat}, {"version", kVersion}, {"root", node_json(*root_, max_individuals)}};
}

GeneralizedTaskTree GeneralizedTaskTree::from_json(const nlohmann::json& json) {
  if (!json.is_object() || json.value("format", "") != kFormat) {
    throw std::invalid_argument(
        fmt::format("not a task tree (expected \"format\": \"{}\")", kFormat));
  }
  const long long version = internal::integer_field(json, "version", "task tree");
  if (version < 1 || version > kVersion) {
    throw std::invalid_argument(fmt::format(
        "task tree version {} is not supported (this autoexp reads 1..{})", version, kVersion));
  }
  GeneralizedTaskTree tree;
  tree.root_ = node_from_json(internal::field(json, "root", "task tree"), {}, "root");
  return tree;
}

}  // namespace autoexp::learners
