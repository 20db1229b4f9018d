// Inverted decision trees (thesis Algorithm 5.7): a J48 outcome tree turned around, from each
// outcome class to the parameter ranges (one conjunction per leaf) that led to it, so that a
// plan can draw parameters directly from ranges that proved successful instead of drawing at
// random and validating afterwards.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "learners/expectation_model.h"
#include "learners/j48.h"
#include "learners/parameter_values.h"
#include "learners/random.h"

namespace autoexp::learners {

/// A condition on one attribute along a root-to-leaf path.
struct RangeCondition {
  std::string attribute;
  bool numeric = true;
  /// Numeric: lower < value <= upper (infinite bounds when not constrained that way).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  /// Nominal: the allowed labels, in the attribute's order.
  std::vector<std::string> labels;

  /// True when `feature` satisfies the condition (a missing feature satisfies nothing).
  bool admits(const Feature& feature) const;
  /// "x > 7", "3 < x <= 7", "arm = left", "grasp in {top, side}".
  std::string text() const;
};

/// One leaf of the tree: the conjunction that reaches it and what happened there.
struct InvertedRule {
  std::vector<RangeCondition> conditions;  ///< at most one per attribute, by attribute name
  double weight = 0;                       ///< training weight that reached the leaf
  std::map<std::string, double> outcomes;  ///< the leaf's class probabilities
  std::string majority;                    ///< the leaf's predicted class

  /// The condition on `attribute`, or nullptr.
  const RangeCondition* condition(const std::string& attribute) const;
};

/// The inverted tree of one task type.
class InvertedTree {
 public:
  /// Inverts `tree`; `ranges` (observed numeric ranges of its training data) bound the
  /// intervals draw() samples from.
  static InvertedTree invert(const J48& tree, std::map<std::string, AttributeRange> ranges = {});
  /// The inverted tree of a task type of an expectation model (nullopt without a tree).
  static std::optional<InvertedTree> of(const ExpectationModel& model,
                                        const std::string& task_type);

  const std::vector<InvertedRule>& rules() const { return rules_; }
  /// The rules whose leaf predicts `outcome` (Algorithm 5.7's "if Result = outcome").
  std::vector<const InvertedRule*> rules_for(const std::string& outcome) const;
  /// Algorithm 5.7 as text: per outcome class the disjunction of its leaves' ranges.
  std::string to_text() const;

  /// Draws values for the `choosable` attributes from the ranges of a leaf that predicts
  /// `outcome`, among the leaves whose conditions on the other attributes admit `fixed`
  /// (the parameters the plan cannot alter; conditions on attributes absent from `fixed` are
  /// ignored). A leaf is chosen with probability ∝ weight × P(outcome | leaf); each numeric
  /// value uniformly within its interval clipped to the observed range, each nominal value
  /// uniformly among the allowed labels. nullopt when no leaf fits.
  std::optional<ParameterValues> draw(Rng& rng, const std::string& outcome,
                                      const ParameterValues& fixed,
                                      const std::vector<std::string>& choosable) const;

 private:
  Header header_;
  std::map<std::string, AttributeRange> ranges_;
  std::vector<InvertedRule> rules_;
};

}  // namespace autoexp::learners
