// REPTree, as Weka 3.6.14 builds it: a fast decision tree (information gain, nominal class)
// or regression tree (variance reduction, numeric class) grown on all folds but one of a
// seeded, stratified split, then reduced-error pruned on the held-out fold with backfitting.
// The shuffle and fold split reproduce Weka's (java.util.Random), so trees match Weka's.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/classifier.h"
#include "learners/dataset.h"

namespace autoexp::learners {

namespace internal {
struct RepNode;
}

/// REPTree's options with Weka's defaults (-M 2 -V 0.001 -N 3 -S 1 -L -1).
struct RepTreeOptions {
  double min_num = 2;               ///< -M: minimum total weight of instances in a leaf
  double min_variance_prop = 1e-3;  ///< -V: minimum variance proportion for a split (numeric)
  int num_folds = 3;                ///< -N: folds; one is the pruning set
  int seed = 1;                     ///< -S: seed of the shuffle
  bool no_pruning = false;          ///< -P
  int max_depth = -1;               ///< -L: maximum depth, -1 = none

  /// Parses Weka's REPTree option list (throws std::invalid_argument).
  static RepTreeOptions from_weka_args(const std::vector<std::string>& args);
  std::vector<std::string> to_weka_args() const;
};

/// A trained REPTree. Copies share the immutable tree.
class RepTree : public Classifier {
 public:
  /// Builds the tree on `data` (nominal or numeric class; rows with a missing class are
  /// dropped). Throws std::invalid_argument if pruning needs more folds than rows.
  static RepTree train(const Dataset& data, const RepTreeOptions& options = {});

  const Header& header() const override { return header_; }
  const RepTreeOptions& options() const { return options_; }
  std::vector<double> distribution(std::span<const double> values) const override;
  double predict(std::span<const double> values) const override;
  /// Weka's printed model: "\nREPTree\n============\n...\nSize of the tree : N".
  std::string to_string() const override;
  int num_nodes() const;

  nlohmann::json to_json() const;
  static RepTree from_json(const nlohmann::json& json);

 private:
  Header header_;
  RepTreeOptions options_;
  std::shared_ptr<const internal::RepNode> root_;
  /// ZeroR fallback when the class is the only attribute.
  std::vector<double> zero_r_;
};

}  // namespace autoexp::learners
