// The C4.5 decision tree itself: growing (Weka's ClassifierTree.buildTree), collapsing,
// pessimistic pruning with subtree raising (C45PruneableClassifierTree), reduced-error
// pruning (PruneableClassifierTree), class probabilities and Weka's text rendering.
#pragma once

#include <string>
#include <vector>

#include "learners/dataset.h"
#include "learners/internal/c45_split.h"

namespace autoexp::learners::internal {

/// One node of a C4.5 tree; a leaf has kind kLeaf and no children.
struct C45Node {
  SplitModel model;
  bool is_leaf = true;
  /// The node received no training weight (Weka's m_isEmpty).
  bool is_empty = false;
  std::vector<C45Node> children;
  /// Pruning-set counts per subset (reduced-error pruning only).
  Distribution test;

  int num_leaves() const;
  int num_nodes() const;
};

/// Grows a tree on `set`; subtrees of large nodes are grown on up to `threads` threads (the
/// tree does not depend on the number of threads).
void grow_tree(const C45Context& context, C45Node& node, SortedSet set, int threads = 1);

/// Grows a tree on `train`, routing `test` along (for reduced-error pruning).
void grow_tree_with_test(const C45Context& context, C45Node& node, SortedSet train,
                         const InstanceSet& test);

/// Weka's collapse(): replaces subtrees that do not reduce training error by leaves.
void collapse_tree(C45Node& node);

/// Weka's C4.5 pruning with confidence `cf` (and subtree raising if `raise`), given the
/// node's training instances.
void prune_tree(const C45Context& context, C45Node& node, const InstanceSet& data, float cf,
                bool raise);

/// Weka's reduced-error pruning on the pruning-set counts stored in the nodes.
void reduced_error_prune(C45Node& node);

/// Class probability of `klass` for an instance (Weka's getProbs / getProbsLaplace).
double class_probability(const C45Node& node, int klass, const double* values, bool laplace,
                         double weight = 1.0);

/// Weka's rendering of the tree body (after the "J48 pruned tree" title): the lines
/// with "|   " indents and the leaf and size counts. `binary` = the tree was grown with
/// binary splits (its numeric thresholds print as Java doubles).
std::string render_tree(const C45Node& root, const Header& header, bool binary);

/// Weka's Stats.addErrs: the extra errors of the pessimistic estimate for N instances with
/// e errors at confidence `cf`.
double add_errors(double n, double e, float cf);

/// The standard normal quantile (inverse CDF) of p in (0, 1).
double normal_inverse(double p);

}  // namespace autoexp::learners::internal
