// The nodes of a REPTree and the steps that build, prune and print them (Weka's
// REPTree.Tree), shared by learners/reptree.cpp and learners/internal/rep_build.cpp.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "learners/dataset.h"

namespace autoexp::learners::internal {

/// One REPTree node. Empty vectors stand for Weka's null arrays.
struct RepNode {
  int attribute = -1;  ///< -1 = leaf
  double split_point = std::nan("");
  std::vector<RepNode> successors;
  /// Proportions of training weight per successor (for missing values).
  std::vector<double> prop;
  /// Nominal: normalised class counts; numeric: {mean}. Empty = no training data here.
  std::vector<double> class_probs;
  /// Nominal: class counts; numeric: {sum of squared errors, weight}.
  std::vector<double> distribution;
  /// Pruning data: nominal class counts; numeric {weight, weighted sum of targets}.
  std::vector<double> hold_out_dist;
  double hold_out_error = 0;

  int num_nodes() const;
};

/// Everything the recursive build needs besides the node.
struct RepBuildContext {
  const Dataset* data = nullptr;  ///< the growing set, in Weka's order
  double min_num = 2;
  double min_variance = 0;
  int max_depth = -1;
};

/// Per-attribute instance lists of a node: positions into the growing set (sorted by value
/// for numeric attributes, missing values last) with their weights.
struct RepLists {
  std::vector<std::vector<int>> indices;
  std::vector<std::vector<double>> weights;
};

/// Builds the root lists for the growing set (Weka's REPTree.buildClassifier).
RepLists make_rep_lists(const Dataset& train);

/// Weka's Tree.buildTree.
void build_rep_node(const RepBuildContext& context, RepNode& node, RepLists lists,
                    double total_weight, const std::vector<double>& class_probs, int depth);

/// Weka's insertHoldOutInstance for one pruning instance (`values` in header order).
void insert_hold_out(RepNode& node, const Header& header, const std::vector<double>& values,
                     double weight, const RepNode* parent);
/// Weka's reducedErrorPrune; returns the subtree's hold-out error.
double reduced_error_prune(RepNode& node);
/// Weka's backfitHoldOutSet.
void backfit_hold_out(RepNode& node, const Header& header);

/// Weka's distributionForInstance (empty = no prediction from this subtree).
std::vector<double> rep_distribution(const RepNode& node, const Header& header,
                                     const double* values);

/// Weka's Tree.toString(level, parent).
std::string rep_to_string(const RepNode& node, const Header& header, int level,
                          const RepNode* parent);

}  // namespace autoexp::learners::internal
