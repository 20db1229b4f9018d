// Algorithm 5.5: choose with failure tolerances and attempts.
#include "learners/choose.h"

#include <stdexcept>

namespace autoexp::learners {

ParameterGenerator any_of(std::string name, std::vector<recorder::Value> options) {
  if (options.empty()) throw std::invalid_argument("any_of(" + name + "): no options");
  return [name = std::move(name), options = std::move(options)](Rng& rng, const ParameterValues&) {
    const auto i = rng.uniform_int(0, static_cast<std::int64_t>(options.size()) - 1);
    return ParameterValues{{name, options[static_cast<std::size_t>(i)]}};
  };
}

ParameterGenerator uniform_in(std::string name, double lo, double hi) {
  if (!(lo <= hi)) throw std::invalid_argument("uniform_in(" + name + "): lo > hi");
  return [name = std::move(name), lo, hi](Rng& rng, const ParameterValues&) {
    return ParameterValues{{name, rng.uniform(lo, hi)}};
  };
}

ParameterGenerator from_inverted_tree(InvertedTree tree, std::vector<std::string> names,
                                      std::string outcome, ParameterGenerator fallback) {
  return [tree = std::move(tree), names = std::move(names), outcome = std::move(outcome),
          fallback = std::move(fallback)](Rng& rng, const ParameterValues& so_far) {
    auto drawn = tree.draw(rng, outcome, so_far, names);
    if (drawn) {
      // Names the tree does not constrain and could not bound come from the fallback.
      if (fallback && drawn->size() < names.size()) {
        for (auto& [n, v] : fallback(rng, so_far)) drawn->emplace(n, v);
      }
      return *drawn;
    }
    return fallback ? fallback(rng, so_far) : ParameterValues{};
  };
}

bool within_tolerances(const OutcomeDistribution& prediction, const ChooseRequest& request,
                       std::string* violated) {
  if (!prediction.known) return true;
  for (const auto& [outcome, p] : prediction.probabilities) {
    if (outcome == recorder::kSuccessOutcome) continue;
    auto t = request.tolerances.find(outcome);
    const double tolerance = t == request.tolerances.end() ? request.other_failures : t->second;
    if (p > tolerance + 1e-12) {
      if (violated) *violated = outcome;
      return false;
    }
  }
  return true;
}

ChooseResult choose(const OutcomePredictor& predict, const ChooseRequest& request, Rng& rng) {
  ChooseResult result;
  for (int attempt = 0; attempt < request.attempts; ++attempt) {
    // Generate every p_i, each generator seeing the context and the values so far.
    ParameterValues all = request.context;
    ChooseAttempt a;
    for (const auto& generate : request.generators) {
      for (auto& [name, value] : generate(rng, all)) {
        all[name] = value;
        a.values[name] = value;
      }
    }
    a.prediction = predict(all);
    a.accepted = within_tolerances(a.prediction, request, &a.violated);
    result.attempts.push_back(a);
    if (a.accepted) {
      result.satisfied = true;
      result.chosen = a.values;
      return result;
    }
  }
  return result;
}

OutcomePredictor node_predictor(const ExpectationModel& model, const GttNode& node,
                                PredictOptions options) {
  return [&model, &node, options](const ParameterValues& values) {
    return model.predict(node, values, options);
  };
}

}  // namespace autoexp::learners
