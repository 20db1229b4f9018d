// Learning expectation models (thesis 5.5.1) from a generalized task tree: per task type one
// J48 tree from the active RTPs (the context's own and those handed down from its
// ancestors) to the outcome class and one REPTree for the duration, each cross-validated;
// and storing them in a model version (DIR/expectation/).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "learners/expectation_model.h"
#include "learners/generalized_task_tree.h"
#include "learners/j48.h"
#include "learners/model_version.h"
#include "learners/reptree.h"

namespace autoexp::learners {

/// How the trees are learned.
struct ExpectationTrainingOptions {
  J48Options j48;          ///< Weka's defaults (-C 0.25 -M 2)
  RepTreeOptions reptree;  ///< Weka's defaults (-M 2 -V 0.001 -N 3 -S 1)
  int cv_folds = 10;       ///< stratified cross-validation folds (fewer when rows are fewer)
  std::int64_t cv_seed = 1;
  /// Task types with more rows are cross-validated on an evenly spaced subset of this many
  /// (the trees themselves are trained on every row); 0 = no limit.
  std::size_t cv_max_rows = 20000;
};

/// The data set of one task type: every individual of every node of that type; `outcome`
/// true gives the outcome class, false the duration (rows without one left out).
Dataset task_type_dataset(const GeneralizedTaskTree& tree, const std::string& task_type,
                          bool outcome);

/// Trains and cross-validates the models of every task type of the tree.
std::map<std::string, TaskTypeModel> train_expectation_models(
    const GeneralizedTaskTree& tree, const ExpectationTrainingOptions& options = {});

/// Writes DIR/expectation/task_tree.json (at most `max_individuals` per node),
/// DIR/expectation/models.json (index, accuracies, attribute ranges) and per task type
/// TYPE.outcome.json/.txt (J48 model file and Weka's text) and TYPE.duration.json/.txt (REPTree).
void write_expectation_models(ModelDirectoryWriter& out, const GeneralizedTaskTree& tree,
                              const std::map<std::string, TaskTypeModel>& models,
                              std::size_t max_individuals = PredictOptions{}.max_individuals);

/// Per task type: instances, cross-validated accuracy and baseline, duration correlation
/// and error (for the manifest).
nlohmann::json expectation_summary(const std::map<std::string, TaskTypeModel>& models);

}  // namespace autoexp::learners
