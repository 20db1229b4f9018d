// The `choose` operator of thesis Algorithm 5.5: generate a parametrization, predict the
// task's outcome with the expectation model, and accept it when every failure stays within
// its tolerance — otherwise generate again, at most `attempts` times. Generators may draw at
// random among options, uniformly from a range, or from the promising ranges of an inverted
// tree (Algorithm 5.7). The accepted values are what the plan then annotates as RTPs.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "learners/expectation_model.h"
#include "learners/inverted_tree.h"
#include "learners/parameter_values.h"
#include "learners/random.h"

namespace autoexp::learners {

/// Draws values for some parameters given those already chosen in this attempt (and the
/// context). Returns the values it chose, by name.
using ParameterGenerator = std::function<ParameterValues(Rng&, const ParameterValues& so_far)>;

/// `name` uniformly among `options` (the thesis's any-of-random).
ParameterGenerator any_of(std::string name, std::vector<recorder::Value> options);
/// `name` uniformly in [lo, hi).
ParameterGenerator uniform_in(std::string name, double lo, double hi);
/// The `names` together from the inverted tree's ranges for `outcome` (Algorithm 5.7), the
/// values so far as the fixed parameters; falls back to `fallback` (if given) when no
/// leaf fits.
ParameterGenerator from_inverted_tree(InvertedTree tree, std::vector<std::string> names,
                                      std::string outcome = "Success",
                                      ParameterGenerator fallback = {});

/// Predicts the outcome for a complete parametrization.
using OutcomePredictor = std::function<OutcomeDistribution(const ParameterValues&)>;

/// One `choose` call.
struct ChooseRequest {
  /// The parameters already annotated (object type, distance, …); generators see them and
  /// the predictor gets them with the generated values.
  ParameterValues context;
  /// The p_i and func_i, run in this order.
  std::vector<ParameterGenerator> generators;
  /// :satisfying — failure class → largest acceptable probability (0..1).
  std::map<std::string, double> tolerances;
  /// Tolerance of every failure class not listed (1 = the thesis: only listed ones count).
  double other_failures = 1.0;
  /// :attempts.
  int attempts = 5;
};

/// One generated parametrization and what the model said.
struct ChooseAttempt {
  ParameterValues values;  ///< the generated ones only
  OutcomeDistribution prediction;
  bool accepted = false;
  std::string violated;  ///< the first failure class beyond its tolerance, if rejected
};

/// The result of `choose`.
struct ChooseResult {
  /// True when a parametrization satisfied the tolerances (or the model knew nothing about
  /// the task, which the thesis treats as nothing to object to).
  bool satisfied = false;
  ParameterValues chosen;  ///< the generated values of the accepted attempt
  std::vector<ChooseAttempt> attempts;
};

/// True when `prediction` keeps every failure within its tolerance.
bool within_tolerances(const OutcomeDistribution& prediction, const ChooseRequest& request,
                       std::string* violated = nullptr);

/// Runs Algorithm 5.5. When all attempts are rejected, `satisfied` is false (the plan
/// signals its failure) and `chosen` is empty.
ChooseResult choose(const OutcomePredictor& predict, const ChooseRequest& request, Rng& rng);

/// A predictor from an expectation model node (predict over its subtree).
OutcomePredictor node_predictor(const ExpectationModel& model, const GttNode& node,
                                PredictOptions options = {});

}  // namespace autoexp::learners
