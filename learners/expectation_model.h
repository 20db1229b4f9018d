// Expectation models (thesis 5.5.1) as the plans use them: the generalized task tree, one
// J48 tree per task type from the active RTPs to the outcome class and one REPTree per task
// type for the duration, and the thesis's prediction over a subtree (Algorithm 5.6) with
// tracking of where execution is in the tree and virtual branches for tasks the model does
// not know (Figure 5.6).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learners/generalized_task_tree.h"
#include "learners/j48.h"
#include "learners/parameter_values.h"
#include "learners/reptree.h"

namespace autoexp::learners {

class ModelDirectory;

/// Observed range of a numeric attribute in a tree's training data.
struct AttributeRange {
  double min = 0, max = 0;
};

/// The learned models of one task type, with how well they did in cross-validation.
struct TaskTypeModel {
  std::string task_type;
  std::int64_t instances = 0;       ///< training rows (contexts of this type)
  std::optional<J48> outcome;       ///< active RTPs → outcome class
  std::optional<RepTree> duration;  ///< active RTPs → duration (simulated seconds)
  /// Per numeric attribute of the outcome tree: the training data's range (for drawing
  /// parameters from the inverted tree, Algorithm 5.7).
  std::map<std::string, AttributeRange> ranges;
  int cv_folds = 0;                            ///< 0 = not cross-validated (too few rows)
  std::optional<double> outcome_accuracy;      ///< J48 cross-validated percent correct
  double outcome_baseline = 0;                 ///< percent of the most frequent outcome
  std::optional<double> duration_correlation;  ///< REPTree cross-validated correlation
  std::optional<double> duration_mae;          ///< ... mean absolute error (seconds)
};

/// Outcome probabilities of a prediction.
struct OutcomeDistribution {
  /// Outcome class ("Success" or a failure class) → probability; sums to 1 when known.
  std::map<std::string, double> probabilities;
  /// False when the model knows nothing about the task (a virtual branch, or a node
  /// without individuals): then `probabilities` is empty.
  bool known = false;

  /// Probability of "Success" (1 when unknown: nothing speaks against it).
  double success() const;
  /// Probability of `outcome` (0 when absent).
  double probability(const std::string& outcome) const;
  /// The most probable outcome ("" when unknown; ties to the first by name).
  std::string most_likely() const;
};

/// How predict works.
struct PredictOptions {
  /// Algorithm 5.6 over the subtree (true) or the node's own tree only (false).
  bool subtree = true;
  /// Individuals of a node used to fill in parameters the caller did not give (a
  /// deterministic, evenly spaced subset when there are more).
  std::size_t max_individuals = 200;
  /// Count each individual's predicted class once (the thesis's literal 1/numIndivs vote)
  /// instead of adding the tree's class probabilities.
  bool hard_votes = false;
};

/// A loaded expectation model.
class ExpectationModel {
 public:
  ExpectationModel(GeneralizedTaskTree tree, std::map<std::string, TaskTypeModel> models);
  /// Reads DIR/expectation/ of a model version (throws ModelFileError naming the file).
  static ExpectationModel load(const ModelDirectory& dir);

  const GeneralizedTaskTree& tree() const { return *tree_; }
  /// The models of a task type, or nullptr.
  const TaskTypeModel* model(const std::string& task_type) const;
  const std::map<std::string, TaskTypeModel>& models() const { return models_; }

  /// DTreePROBABILITIES of Algorithm 5.6: the node's decision tree evaluated for each of
  /// the node's individuals, the individual's recorded values standing in for parameters
  /// not given in `params`, averaged. Unknown for a node without individuals.
  OutcomeDistribution node_probabilities(const GttNode& node, const ParameterValues& params,
                                         const PredictOptions& options = {}) const;

  /// RECURSESUBTREE of Algorithm 5.6: the node's own failures combined with its children's
  /// predicted failures as a sequence — a child's failure counts with the probability that
  /// execution got there (the success so far), that the child runs at all (its presence)
  /// and that its failure escalates to this node (instead of being handled). The node's own
  /// tree contributes the share of its failures that were thrown in the node itself, so a
  /// failure propagated from a child is not counted twice.
  OutcomeDistribution predict(const GttNode& node, const ParameterValues& params,
                              const PredictOptions& options = {}) const;

  /// Expected duration of the node's task (simulated seconds): its REPTree averaged over
  /// the node's individuals as in node_probabilities, else the node's mean; nullopt when
  /// the node has no individuals.
  std::optional<double> expected_duration(const GttNode& node, const ParameterValues& params,
                                          const PredictOptions& options = {}) const;

 private:
  std::unique_ptr<GeneralizedTaskTree> tree_;
  std::map<std::string, TaskTypeModel> models_;
};

/// Where execution is in the generalized task tree (thesis Figure 5.6): enter() descends
/// into the child of the entered task's type; a task the model does not know opens a
/// virtual branch, and until the branch is left again predictions are unknown.
class ExpectationTracker {
 public:
  /// `model` must outlive the tracker.
  explicit ExpectationTracker(const ExpectationModel& model);

  /// A task of this type begins (a child of the current one).
  void enter(const std::string& task_type);
  /// The current task ends (throws std::logic_error when no task was entered).
  void leave();

  /// True while execution is inside the known model.
  bool known() const { return virtual_.empty(); }
  /// The current node (the root before any task), or nullptr in a virtual branch.
  const GttNode* node() const { return known() ? known_.back() : nullptr; }
  /// The task types entered and not yet left, from the top.
  std::vector<std::string> path() const;
  /// The task types of the virtual branch, from where the known model was left.
  const std::vector<std::string>& virtual_branch() const { return virtual_; }

  /// predict() for the current task (unknown in a virtual branch).
  OutcomeDistribution predict(const ParameterValues& params,
                              const PredictOptions& options = {}) const;
  /// predict() for a subtask of the current task ("predict-behavior grasp"): unknown when
  /// the current task has no such child in the model.
  OutcomeDistribution predict_subtask(const std::string& task_type, const ParameterValues& params,
                                      const PredictOptions& options = {}) const;

 private:
  const ExpectationModel* model_;
  std::vector<const GttNode*> known_;  // root first
  std::vector<std::string> virtual_;
};

}  // namespace autoexp::learners
