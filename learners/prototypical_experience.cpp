// Algorithm 5.8 (building Prototypical Experiences), path reconstruction and Table 5.3's
// ranking.
#include "learners/prototypical_experience.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "recorder/episode_data.h"

namespace autoexp::learners {

namespace {

using Key = std::pair<std::int64_t, std::int64_t>;  // (em episode, context id)

// One memory prepared for injection.
struct Memory {
  std::int64_t episode = 0;
  const recorder::EpisodeData* data = nullptr;
  std::vector<std::vector<std::int64_t>> children;  // by context id (0 = top level)
  std::map<std::int64_t, std::map<std::string, std::string>> parameters;
  std::set<int>* ran = nullptr;  // node ids this memory ran (filled after numbering)
  std::vector<PeNode*> nodes;    // nodes it touched
};

Memory prepare(std::int64_t episode, const recorder::EpisodeData& data,
               const std::set<recorder::ParameterKind>& kinds) {
  Memory m;
  m.episode = episode;
  m.data = &data;
  m.children.assign(data.contexts.size() + 1, {});
  for (const auto& c : data.contexts) {
    if (c.parent_id >= 0 && c.parent_id <= static_cast<std::int64_t>(data.contexts.size())) {
      m.children[static_cast<std::size_t>(c.parent_id)].push_back(c.id);
    }
  }
  for (auto& list : m.children) {
    std::stable_sort(list.begin(), list.end(), [&](std::int64_t a, std::int64_t b) {
      return data.contexts[a - 1].sibling_index < data.contexts[b - 1].sibling_index;
    });
  }
  for (const auto& p : data.parameters) {
    if (kinds.count(p.kind)) m.parameters[p.context_id][p.name] = recorder::value_to_text(p.value);
  }
  return m;
}

// INJECTEXPERIENCENODE for the sequence of contexts below `parent_key` into level `parent`.
void inject(PeNode& parent, const Key& parent_key, const std::vector<std::int64_t>& sequence,
            Memory& m) {
  std::set<std::string> seen;
  std::vector<std::int64_t> firsts;  // first occurrence of each type, in order
  for (std::int64_t id : sequence) {
    if (seen.insert(m.data->contexts[id - 1].task_type).second) firsts.push_back(id);
  }
  std::ptrdiff_t last = -1;
  for (std::size_t i = 0; i < firsts.size(); ++i) {
    const recorder::ContextRecord& c = m.data->contexts[firsts[i] - 1];
    auto it = std::find_if(parent.children.begin(), parent.children.end(),
                           [&](const auto& n) { return n->task_type == c.task_type; });
    if (it == parent.children.end()) {
      auto node = std::make_unique<PeNode>();
      node->task_type = c.task_type;
      it = parent.children.insert(parent.children.begin() + (last + 1), std::move(node));
    }
    last = it - parent.children.begin();
    PeNode& node = **it;
    const Key key{m.episode, c.id};
    ++node.instances;
    const std::string outcome =
        c.success.value_or(false)
            ? std::string(recorder::kSuccessOutcome)
            : (c.failure_class.empty() ? std::string("Failure") : c.failure_class);
    ++node.outcomes[outcome];
    if (c.end_sim) node.durations.push_back(*c.end_sim - c.start_sim);
    auto p = m.parameters.find(c.id);
    node.invocations.push_back(p == m.parameters.end() ? std::map<std::string, std::string>{}
                                                       : p->second);
    node.contexts.insert(key);
    node.parents.insert(parent_key);
    if (i == 0) node.start = true;
    const auto& below = m.children[static_cast<std::size_t>(c.id)];
    if (i + 1 == firsts.size() && below.empty()) node.terminal = true;
    m.nodes.push_back(&node);
    inject(node, key, below, m);
  }
}

// Optional flags: a node is optional when its predecessor on the level (or, for the first
// node, the parent) ran in a parent context that did not run it.
void mark_optional(PeNode& parent) {
  for (std::size_t i = 0; i < parent.children.size(); ++i) {
    PeNode& n = *parent.children[i];
    const auto& before = i == 0 ? parent.contexts : parent.children[i - 1]->parents;
    n.optional = std::any_of(before.begin(), before.end(),
                             [&](const Key& k) { return !n.parents.count(k); });
    mark_optional(n);
  }
}

void number(PeNode& n, std::vector<const PeNode*>& by_id) {
  for (auto& c : n.children) {
    c->id = static_cast<int>(by_id.size());
    by_id.push_back(c.get());
    number(*c, by_id);
  }
}

nlohmann::json node_json(const PeNode& n) {
  nlohmann::json invocations = nlohmann::json::array();
  for (const auto& i : n.invocations) invocations.push_back(i);
  nlohmann::json children = nlohmann::json::array();
  for (const auto& c : n.children) children.push_back(node_json(*c));
  return {{"node", n.id},
          {"task", n.task_type},
          {"instances", n.instances},
          {"outcomes", n.outcomes},
          {"durations", n.durations},
          {"duration-confidence", {n.duration_ci.first, n.duration_ci.second}},
          {"invocations", std::move(invocations)},
          {"optional", n.optional},
          {"terminal", n.terminal},
          {"start", n.start},
          {"children", std::move(children)}};
}

}  // namespace

std::pair<double, double> confidence_interval(const std::vector<double>& samples, double z,
                                              std::optional<double> population) {
  if (samples.empty()) return {0, 0};
  const double n = static_cast<double>(samples.size());
  double sum = 0;
  for (double v : samples) sum += v;
  const double mean = sum / n;
  if (samples.size() < 2) return {mean, mean};
  double squares = 0;
  for (double v : samples) squares += (v - mean) * (v - mean);
  const double s2 = squares / (n - 1.0);
  double correction = 1.0;
  if (population && *population > 0) correction = std::max(0.0, 1.0 - n / *population);
  const double sigma = std::sqrt(s2 / n * correction);
  return {mean - z * sigma, mean + z * sigma};
}

double PeNode::failure_rate() const {
  if (instances == 0) return 0;
  auto s = outcomes.find(recorder::kSuccessOutcome);
  const std::int64_t ok = s == outcomes.end() ? 0 : s->second;
  return static_cast<double>(instances - ok) / static_cast<double>(instances);
}

const PeNode* PeNode::child(const std::string& task_type) const {
  for (const auto& c : children) {
    if (c->task_type == task_type) return c.get();
  }
  return nullptr;
}

PrototypicalExperience PrototypicalExperience::build(const ExperienceSet& set,
                                                     const PeOptions& options) {
  PrototypicalExperience pe;
  pe.root_ = std::make_unique<PeNode>();
  pe.root_->id = -1;
  const std::set<recorder::ParameterKind> kinds(set.kinds.begin(), set.kinds.end());

  // Algorithm 5.8 over every memory; contexts per task type for Equation 5.10's N.
  std::map<std::string, double> population;
  std::vector<std::vector<PeNode*>> touched;
  for (std::size_t i = 0; i < set.memories.size(); ++i) {
    Memory m = prepare(set.episodes[i].em_episode_id, set.memories[i], kinds);
    for (const auto& c : set.memories[i].contexts) ++population[c.task_type];
    // Each top-level context is one raw experience (an OWL memory may hold several).
    for (std::int64_t id : m.children[0]) {
      const Key top{m.episode, -id};
      pe.root_->contexts.insert(top);
      ++pe.root_->instances;
      m.nodes.clear();
      inject(*pe.root_, top, {id}, m);
      touched.push_back(m.nodes);
    }
  }
  mark_optional(*pe.root_);
  number(*pe.root_, pe.by_id_);
  for (const PeNode* c : pe.by_id_) {
    auto* n = const_cast<PeNode*>(c);
    n->duration_ci = confidence_interval(
        n->durations, options.z,
        options.finite_population ? std::optional(population[n->task_type]) : std::nullopt);
  }

  // What each source memory ran, for telling seen paths from new ones.
  std::set<std::vector<int>> sources;
  for (const auto& nodes : touched) {
    std::set<int> ids;
    for (const PeNode* n : nodes) ids.insert(n->id);
    sources.insert(std::vector<int>(ids.begin(), ids.end()));
  }

  // The 2^optional paths, each with its metrics; duplicates (nested skips) once.
  std::vector<const PeNode*> optional;
  for (const PeNode* n : pe.by_id_) {
    if (n->optional && optional.size() < options.max_optional) optional.push_back(n);
  }
  std::set<std::vector<int>> unique;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << optional.size()); ++mask) {
    std::set<int> skip;
    for (std::size_t b = 0; b < optional.size(); ++b) {
      if (mask & (std::uint64_t{1} << b)) skip.insert(optional[b]->id);
    }
    PePath path;
    std::function<void(const PeNode&)> walk = [&](const PeNode& n) {
      for (const auto& c : n.children) {
        if (skip.count(c->id)) {
          path.skipped.push_back(c->id);
          continue;
        }
        path.steps.push_back(c->id);
        path.lpfo = std::max(path.lpfo, c->failure_rate());
        if (c->children.empty()) {
          path.ospt += c->duration_ci.first;
          path.pspt += c->duration_ci.second;
        }
        walk(*c);
      }
    };
    walk(*pe.root_);
    if (!unique.insert(path.steps).second) continue;
    std::vector<int> sorted = path.steps;
    std::sort(sorted.begin(), sorted.end());
    path.seen = sources.count(sorted) > 0;
    pe.paths_.push_back(std::move(path));
  }
  std::stable_sort(pe.paths_.begin(), pe.paths_.end(), [](const PePath& a, const PePath& b) {
    if (a.ospt != b.ospt) return a.ospt < b.ospt;
    if (a.lpfo != b.lpfo) return a.lpfo < b.lpfo;
    return a.pspt < b.pspt;
  });
  return pe;
}

const PeNode* PrototypicalExperience::node(int id) const {
  if (id < 0 || id >= static_cast<int>(by_id_.size())) return nullptr;
  return by_id_[static_cast<std::size_t>(id)];
}

std::size_t PrototypicalExperience::optional_count() const {
  return static_cast<std::size_t>(
      std::count_if(by_id_.begin(), by_id_.end(), [](const PeNode* n) { return n->optional; }));
}

nlohmann::json PrototypicalExperience::to_json(std::size_t max_paths) const {
  nlohmann::json paths = nlohmann::json::array();
  for (std::size_t i = 0; i < paths_.size() && i < max_paths; ++i) {
    const PePath& p = paths_[i];
    paths.push_back({{"rank", i + 1},
                     {"steps", p.steps},
                     {"skipped", p.skipped},
                     {"ospt", p.ospt},
                     {"pspt", p.pspt},
                     {"lpfo", p.lpfo},
                     {"seen", p.seen}});
  }
  return {{"format", "autoexp-prototypical-experience"},
          {"version", 1},
          {"optional_nodes", optional_count()},
          {"path_count", paths_.size()},
          {"root", node_json(*root_)},
          {"paths", std::move(paths)}};
}

namespace {

/// OSPT, LPFO and PSPT of the steps below `node` (JSON form), leaving out the node `skipped`.
struct Rank {
  double ospt = 0, lpfo = 0, pspt = 0;
  auto key() const { return std::tie(ospt, lpfo, pspt); }
};

/// A node's children by reference (the plans compare nodes by address).
const nlohmann::json& children_of(const nlohmann::json& n) {
  static const nlohmann::json none = nlohmann::json::array();
  auto it = n.find("children");
  return it != n.end() && it->is_array() ? *it : none;
}

double json_failure_rate(const nlohmann::json& n) {
  const double instances = n.value("instances", 0.0);
  if (instances <= 0) return 0;
  auto outcomes = n.find("outcomes");
  if (outcomes == n.end() || !outcomes->is_object()) return 1;
  const double ok = outcomes->value(std::string(recorder::kSuccessOutcome), 0.0);
  return (instances - ok) / instances;
}

void rank_below(const nlohmann::json& node, const nlohmann::json* skipped, Rank& r) {
  for (const auto& c : children_of(node)) {
    if (&c == skipped) continue;
    r.lpfo = std::max(r.lpfo, json_failure_rate(c));
    if (children_of(c).empty()) {
      auto ci = c.find("duration-confidence");
      if (ci != c.end() && ci->is_array() && ci->size() == 2) {
        r.ospt += ci->at(0).get<double>();
        r.pspt += ci->at(1).get<double>();
      }
    }
    rank_below(c, skipped, r);
  }
}

}  // namespace

std::optional<bool> skipping_ranks_better(const nlohmann::json& pe,
                                          const std::vector<std::string>& chain) {
  if (chain.empty() || !pe.contains("root")) return std::nullopt;
  const nlohmann::json* parent = nullptr;
  const nlohmann::json* node = &pe.at("root");
  for (const auto& type : chain) {
    const nlohmann::json* next = nullptr;
    for (const auto& c : children_of(*node)) {
      if (c.value("task", std::string()) == type) {
        next = &c;
        break;
      }
    }
    if (!next) return std::nullopt;
    parent = node;
    node = next;
  }
  if (!node->value("optional", false)) return std::nullopt;
  Rank keep, skip;
  rank_below(*parent, nullptr, keep);
  rank_below(*parent, node, skip);
  return skip.key() < keep.key();
}

}  // namespace autoexp::learners
