// Algorithm 5.6 (computing task result probabilities) and the tracker of Figure 5.6.
#include "learners/expectation_model.h"

#include <algorithm>
#include <stdexcept>

#include "recorder/episode_data.h"

namespace autoexp::learners {

namespace {

// Evenly spaced indices 0..n-1, at most `limit` of them.
std::vector<std::size_t> spread(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> out;
  if (limit == 0 || n <= limit) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = i;
    return out;
  }
  out.reserve(limit);
  for (std::size_t k = 0; k < limit; ++k) out.push_back(k * n / limit);
  return out;
}

// The individual's features with the caller's parameters put over them.
FeatureRow merged(const GttNode& node, std::size_t i, const FeatureRow& given) {
  FeatureRow row = node.features(i);
  for (const auto& [name, f] : given) row[name] = f;
  return row;
}

const std::string kSuccess = recorder::kSuccessOutcome;

}  // namespace

double OutcomeDistribution::success() const {
  if (!known) return 1.0;
  return probability(kSuccess);
}

double OutcomeDistribution::probability(const std::string& outcome) const {
  auto it = probabilities.find(outcome);
  return it == probabilities.end() ? 0.0 : it->second;
}

std::string OutcomeDistribution::most_likely() const {
  std::string best;
  double p = -1;
  for (const auto& [o, q] : probabilities) {
    if (q > p) {
      best = o;
      p = q;
    }
  }
  return best;
}

ExpectationModel::ExpectationModel(GeneralizedTaskTree tree,
                                   std::map<std::string, TaskTypeModel> models)
    : tree_(std::make_unique<GeneralizedTaskTree>(std::move(tree))), models_(std::move(models)) {}

const TaskTypeModel* ExpectationModel::model(const std::string& task_type) const {
  auto it = models_.find(task_type);
  return it == models_.end() ? nullptr : &it->second;
}

OutcomeDistribution ExpectationModel::node_probabilities(const GttNode& node,
                                                         const ParameterValues& params,
                                                         const PredictOptions& options) const {
  OutcomeDistribution out;
  if (node.individuals.empty()) return out;
  out.known = true;
  const TaskTypeModel* m = model(node.task_type);
  const J48* tree = m && m->outcome ? &*m->outcome : nullptr;
  const FeatureRow given = features_of(params);
  const std::vector<std::size_t> chosen = spread(node.individuals.size(), options.max_individuals);
  const double share = 1.0 / static_cast<double>(chosen.size());
  for (std::size_t i : chosen) {
    if (!tree) {  // no tree for this type: the recorded outcome
      out.probabilities[node.individuals[i].outcome] += share;
      continue;
    }
    const Header& h = tree->header();
    const std::vector<double> values = header_values(h, merged(node, i, given));
    const std::vector<double> dist = tree->distribution(values);
    const Attribute& klass = h.class_attribute();
    if (options.hard_votes) {
      out.probabilities[klass.values.at(tree->classify(values))] += share;
    } else {
      for (int c = 0; c < klass.num_values(); ++c) {
        if (dist[c] > 0) out.probabilities[klass.values[c]] += share * dist[c];
      }
    }
  }
  return out;
}

OutcomeDistribution ExpectationModel::predict(const GttNode& node, const ParameterValues& params,
                                              const PredictOptions& options) const {
  OutcomeDistribution probs = node_probabilities(node, params, options);
  if (!options.subtree) return probs;
  // The node's own failures: only the share thrown in the node itself (the rest came from
  // its children and is added through their predictions below).
  double success = 1.0;
  if (probs.known) {
    double failed = 0;
    for (auto& [outcome, p] : probs.probabilities) {
      if (outcome == kSuccess) continue;
      auto o = node.origin.find(outcome);
      if (o != node.origin.end()) p *= o->second;
      failed += p;
    }
    success = std::max(0.0, 1.0 - failed);
    probs.probabilities[kSuccess] = success;
  }
  // Children as a sequence: probs[f] += P(child fails with f, escalated) * P(success so far).
  for (const GttNode* child : node.ordered_children()) {
    const OutcomeDistribution sub = predict(*child, params, options);
    if (!sub.known) continue;
    probs.known = true;
    double escalated_total = 0;
    for (const auto& [outcome, p] : sub.probabilities) {
      if (outcome == kSuccess || p <= 0) continue;
      auto e = child->escalation.find(outcome);
      const double escalates = e == child->escalation.end() ? 1.0 : e->second;
      const double q = child->presence * escalates * p;
      if (q <= 0) continue;
      probs.probabilities[outcome] += q * success;
      escalated_total += q;
    }
    success *= std::max(0.0, 1.0 - escalated_total);
    probs.probabilities[kSuccess] = success;
  }
  // Drop exact zeros so that the table lists possible outcomes only.
  for (auto it = probs.probabilities.begin(); it != probs.probabilities.end();) {
    if (it->second <= 0 && it->first != kSuccess) {
      it = probs.probabilities.erase(it);
    } else {
      ++it;
    }
  }
  if (!probs.known) probs.probabilities.clear();
  return probs;
}

std::optional<double> ExpectationModel::expected_duration(const GttNode& node,
                                                          const ParameterValues& params,
                                                          const PredictOptions& options) const {
  if (node.individuals.empty()) return std::nullopt;
  const TaskTypeModel* m = model(node.task_type);
  if (!m || !m->duration)
    return node.duration.n > 0 ? std::optional(node.duration.mean) : std::nullopt;
  const FeatureRow given = features_of(params);
  const std::vector<std::size_t> chosen = spread(node.individuals.size(), options.max_individuals);
  double sum = 0;
  for (std::size_t i : chosen) {
    sum += m->duration->predict(header_values(m->duration->header(), merged(node, i, given)));
  }
  return sum / static_cast<double>(chosen.size());
}

// --- tracker ---------------------------------------------------------------------------

ExpectationTracker::ExpectationTracker(const ExpectationModel& model) : model_(&model) {
  known_.push_back(&model.tree().root());
}

void ExpectationTracker::enter(const std::string& task_type) {
  if (!virtual_.empty()) {  // inside a virtual branch: any task opens a new sub-branch
    virtual_.push_back(task_type);
    return;
  }
  const GttNode* child = known_.back()->child(task_type);
  if (child) {
    known_.push_back(child);
  } else {
    virtual_.push_back(task_type);
  }
}

void ExpectationTracker::leave() {
  if (!virtual_.empty()) {
    virtual_.pop_back();
    return;
  }
  if (known_.size() <= 1) throw std::logic_error("ExpectationTracker::leave: no task to leave");
  known_.pop_back();
}

std::vector<std::string> ExpectationTracker::path() const {
  std::vector<std::string> out = known_.back()->path;
  out.insert(out.end(), virtual_.begin(), virtual_.end());
  return out;
}

OutcomeDistribution ExpectationTracker::predict(const ParameterValues& params,
                                                const PredictOptions& options) const {
  if (!known()) return {};
  return model_->predict(*known_.back(), params, options);
}

OutcomeDistribution ExpectationTracker::predict_subtask(const std::string& task_type,
                                                        const ParameterValues& params,
                                                        const PredictOptions& options) const {
  if (!known()) return {};
  const GttNode* child = known_.back()->child(task_type);
  if (!child) return {};
  return model_->predict(*child, params, options);
}

}  // namespace autoexp::learners
