// C4.5 decision trees identical to Weka 3.6.14's J48 (C4.5 release 8): the same tree, the same
// printed text, the same predictions. Options are Weka's (-U -C -M -R -N -B -S -A -L -Q).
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
struct C45Node;
}

/// J48's options, with Weka's defaults.
struct J48Options {
  bool unpruned = false;               ///< -U: no pruning (collapsing still happens)
  float confidence = 0.25f;            ///< -C: pruning confidence, in (0, 1)
  int min_objects = 2;                 ///< -M: minimum instances per branch
  bool reduced_error_pruning = false;  ///< -R: reduced-error pruning instead of C4.5's
  int num_folds = 3;                   ///< -N: folds for -R (one is the pruning set)
  bool binary_splits = false;          ///< -B: binary splits on nominal attributes
  bool subtree_raising = true;         ///< cleared by -S
  bool laplace = false;                ///< -A: Laplace-smoothed leaf probabilities
  bool no_cleanup = false;             ///< -L: accepted for compatibility; no effect here
  int seed = 1;                        ///< -Q: seed for the -R fold split
  /// Threads for growing the tree (not a Weka option; the tree is the same for any value).
  int threads = 1;

  /// Parses Weka's J48 option list, with Weka's checks and messages (throws
  /// std::invalid_argument, e.g. "Unpruned tree and reduced error pruning can't be selected
  /// simultaneously!").
  static J48Options from_weka_args(const std::vector<std::string>& args);
  /// The option list Weka would print for these options.
  std::vector<std::string> to_weka_args() const;
};

/// A trained C4.5 tree. Copies share the (immutable) tree.
class J48 : public Classifier {
 public:
  /// Builds the tree on `data` (nominal class; rows with a missing class are ignored, as are
  /// zero weights). Throws std::invalid_argument for a numeric class.
  static J48 train(const Dataset& data, const J48Options& options = {});

  const Header& header() const override { return header_; }
  const J48Options& options() const { return options_; }

  /// Class probabilities for one instance given as values in the header's attribute order
  /// (class value ignored; NaN = missing), as Weka's distributionForInstance.
  std::vector<double> distribution(std::span<const double> values) const override;
  /// The predicted class label index (Weka's classifyInstance: ties to the first class).
  int classify(std::span<const double> values) const;
  double predict(std::span<const double> values) const override { return classify(values); }

  /// Weka's printed model: "J48 pruned tree\n------------------\n..." up to the tree size.
  std::string to_string() const override;
  int num_leaves() const;
  int num_nodes() const;

  /// The model as JSON (header, options and tree) and back; from_json throws
  /// std::invalid_argument naming the bad field.
  nlohmann::json to_json() const;
  static J48 from_json(const nlohmann::json& json);

  const internal::C45Node& root() const { return *root_; }

 private:
  Header header_;
  J48Options options_;
  std::shared_ptr<const internal::C45Node> root_;
};

}  // namespace autoexp::learners
