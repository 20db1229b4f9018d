// C4.5's split models and their selection (Weka's C45Split, BinC45Split, NoSplit and
// C45ModelSelection / BinC45ModelSelection): gain ratio among the splits with at least
// average information gain, numeric thresholds with release 8's MDL correction, minimum
// instances per branch, and fractional instances for unknown values.
#pragma once

#include <cstdint>
#include <vector>

#include "learners/dataset.h"
#include "learners/internal/c45_distribution.h"
#include "learners/internal/radix_sort.h"

namespace autoexp::learners::internal {

/// Instances reaching a node: row indices into the training Dataset with their (possibly
/// fractional) weights.
struct InstanceSet {
  std::vector<std::uint32_t> rows;
  std::vector<double> weights;

  std::size_t size() const { return rows.size(); }
  double sum_of_weights() const;
  void add(std::uint32_t row, double weight) {
    rows.push_back(row);
    weights.push_back(weight);
  }
};

/// How a node tests an instance.
struct SplitModel {
  enum class Kind { kLeaf, kNominal, kNumeric, kBinaryNominal };
  Kind kind = Kind::kLeaf;
  int attribute = -1;
  /// Numeric threshold (value <= split_point goes to subset 0), or the label index of a
  /// binary nominal split (label == split_point goes to subset 0).
  double split_point = 0;
  int num_subsets = 1;
  /// Training class counts per subset (including fractional unknowns).
  Distribution distribution;

  /// The subset of a known value; -1 for a missing value.
  int which_subset(double value) const;
  /// Proportions in which an instance with a missing value is spread over the subsets.
  std::vector<double> missing_weights() const;
};

/// The training data as the tree builder sees it.
struct C45Context {
  const Dataset* data = nullptr;
  /// Class label index of each row (-1 if missing).
  std::vector<int> klass;
  int num_classes = 0;
  int min_objects = 2;
  bool binary_splits = false;
  /// Number of rows of the full input (Weka's m_allData, rows with missing class included).
  std::size_t all_rows = 0;
  /// Per numeric attribute: its distinct known values over the full input, ascending.
  std::vector<std::vector<double>> distinct_values;

  /// Builds the context for `data` (all rows, also those with a missing class);
  /// distinct_values is filled by make_sorted_set.
  C45Context(const Dataset& data, int min_objects, bool binary_splits);
};

/// One instance with a known value in a per-attribute ascending list; it carries what the
/// threshold scan needs so the scan reads memory sequentially.
struct SortedEntry {
  double value;
  double weight;
  std::uint32_t position;  ///< index into the node's InstanceSet
  std::int32_t klass;
};

/// A node's instances as the tree builder keeps them: rows and weights, the class and the
/// nominal labels of each instance by position, and per numeric attribute the instances with
/// a known value in ascending value order (ties in row order). Everything the split search
/// reads is laid out sequentially.
struct SortedSet {
  InstanceSet instances;
  std::vector<std::int32_t> klass;
  /// Per nominal attribute: label index per position, -1 = missing (empty otherwise).
  std::vector<std::vector<std::int32_t>> codes;
  /// Per numeric attribute (empty otherwise).
  std::vector<std::vector<SortedEntry, DefaultInitAllocator<SortedEntry>>> sorted;
};

/// Builds the root SortedSet of the given rows (weights = row weights), and fills
/// `context.distinct_values` from it.
SortedSet make_sorted_set(C45Context& context, const std::vector<std::uint32_t>& rows);

/// Chooses the split for a node (a leaf model if no split helps), Weka's selectModel.
SplitModel select_split(const C45Context& context, const SortedSet& set);

/// The class distribution of a set in one bag (Weka's Distribution(Instances)).
Distribution leaf_distribution(const C45Context& context, const InstanceSet& set);

/// Weka's resetDistribution: the model's distribution recomputed from `set`.
Distribution reset_distribution(const C45Context& context, const SplitModel& model,
                                const InstanceSet& set);

/// Weka's split(): the instances of `set` per subset, unknowns spread fractionally by the
/// model's distribution.
std::vector<InstanceSet> split_instances(const C45Context& context, const SplitModel& model,
                                         const InstanceSet& set);

/// The same split for a SortedSet, keeping each child's per-attribute orders.
std::vector<SortedSet> split_sorted(const C45Context& context, const SplitModel& model,
                                    const SortedSet& set);

/// Weka's Distribution(Instances, model): counts of `set` per subset of the model.
Distribution distribution_for(const C45Context& context, const SplitModel& model,
                              const InstanceSet& set);

}  // namespace autoexp::learners::internal
