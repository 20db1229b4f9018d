// Class counts per subset ("bag") of a split, as C4.5 keeps them (Weka's j48.Distribution),
// plus the tolerant comparisons and the entropy / gain / gain-ratio criteria computed in the
// same order of floating-point operations as Weka, so that ties break the same way.
#pragma once

#include <cmath>
#include <vector>

namespace autoexp::learners::internal {

/// Weka's Utils.SMALL: the tolerance of its comparisons.
inline constexpr double kSmall = 1e-6;
inline bool eq(double a, double b) { return a == b || (a - b < kSmall && b - a < kSmall); }
inline bool gr(double a, double b) { return a - b > kSmall; }
inline bool gr_or_eq(double a, double b) { return b - a < kSmall || a >= b; }
inline bool sm(double a, double b) { return b - a > kSmall; }
inline bool sm_or_eq(double a, double b) { return a - b < kSmall || a <= b; }

/// ln 2 as Java's Math.log(2) returns it (the correctly rounded double).
inline constexpr double kLn2 = 0.69314718055994530942;

/// x·log2(x), 0 below 1e-6 (Weka's EntropyBasedSplitCrit.logFunc).
inline double log_func(double x) { return x < 1e-6 ? 0.0 : x * std::log(x) / kLn2; }

/// Weighted class counts per bag.
class Distribution {
 public:
  Distribution() = default;
  Distribution(int num_bags, int num_classes)
      : bags_(num_bags),
        classes_(num_classes),
        per_class_per_bag_(static_cast<std::size_t>(num_bags) * num_classes, 0.0),
        per_bag_(num_bags, 0.0),
        per_class_(num_classes, 0.0) {}

  /// One bag holding all counts of `other` (Weka's Distribution(Distribution)).
  static Distribution merged(const Distribution& other);
  /// Two bags: bag `index` of `other`, and everything else (Weka's Distribution(d, index)).
  static Distribution one_against_rest(const Distribution& other, int index);

  int num_bags() const { return bags_; }
  int num_classes() const { return classes_; }
  double total() const { return total_; }
  double per_bag(int bag) const { return per_bag_[bag]; }
  double per_class(int c) const { return per_class_[c]; }
  double per_class_per_bag(int bag, int c) const { return per_class_per_bag_[bag * classes_ + c]; }

  void add(int bag, int c, double weight) {
    per_class_per_bag_[bag * classes_ + c] += weight;
    per_bag_[bag] += weight;
    per_class_[c] += weight;
    total_ += weight;
  }
  void shift(int from, int to, int c, double weight) {
    per_class_per_bag_[from * classes_ + c] -= weight;
    per_class_per_bag_[to * classes_ + c] += weight;
    per_bag_[from] -= weight;
    per_bag_[to] += weight;
  }
  /// Adds an instance with unknown split value to every bag in proportion `probs`.
  void add_unknown(int c, double weight, const std::vector<double>& probs) {
    per_class_[c] += weight;
    total_ += weight;
    for (int b = 0; b < bags_; ++b) {
      const double w = probs[b] * weight;
      per_class_per_bag_[b * classes_ + c] += w;
      per_bag_[b] += w;
    }
  }
  /// Weka's addRange in two steps: class counts per instance, then the bag's sum at once
  /// (the order of additions matters for ties).
  void add_class_only(int bag, int c, double weight) {
    per_class_per_bag_[bag * classes_ + c] += weight;
    per_class_[c] += weight;
  }
  void add_bag_sum(int bag, double sum) {
    per_bag_[bag] += sum;
    total_ += sum;
  }
  /// The proportions used to spread instances with unknown values (1/bags if empty).
  std::vector<double> unknown_proportions() const;
  /// Adds instance `c, weight` to every bag b with the weight weights[b]·weight.
  void add_weights(int c, double weight, const std::vector<double>& weights) {
    for (int b = 0; b < bags_; ++b) {
      const double w = weight * weights[b];
      per_class_per_bag_[b * classes_ + c] += w;
      per_bag_[b] += w;
      per_class_[c] += w;
      total_ += w;
    }
  }

  /// True if at least two bags hold >= min_objects.
  bool check(double min_objects) const;
  /// The bag with the most weight (last of equals, as Weka's maxBag).
  int max_bag() const;
  /// The majority class (first of equals within tolerance).
  int max_class() const;
  /// The majority class of a bag; of the whole distribution if the bag is empty.
  int max_class(int bag) const;
  double num_correct() const { return per_class_[max_class()]; }
  double num_incorrect() const { return total_ - num_correct(); }
  double num_correct(int bag) const { return per_class_per_bag(bag, max_class(bag)); }
  double num_incorrect(int bag) const { return per_bag_[bag] - num_correct(bag); }
  /// Class probability overall (0 if empty).
  double prob(int c) const { return !eq(total_, 0) ? per_class_[c] / total_ : 0.0; }
  /// Class probability in a bag (overall if the bag is empty).
  double prob(int c, int bag) const {
    return gr(per_bag_[bag], 0) ? per_class_per_bag(bag, c) / per_bag_[bag] : prob(c);
  }
  double laplace_prob(int c) const {
    return (per_class_[c] + 1) / (total_ + static_cast<double>(classes_));
  }
  double laplace_prob(int c, int bag) const {
    return gr(per_bag_[bag], 0)
               ? (per_class_per_bag(bag, c) + 1.0) / (per_bag_[bag] + static_cast<double>(classes_))
               : laplace_prob(c);
  }

  // Entropy criteria (Weka's EntropyBasedSplitCrit and sub-classes).
  /// Entropy of the class counts before the split, times total.
  double old_entropy() const;
  /// Entropy after the split, times total.
  double new_entropy() const;
  /// Entropy of the bag sizes, times total.
  double split_entropy() const;
  /// Information gain per known instance, scaled by the known fraction of `total_weight`.
  double info_gain(double total_weight) const;
  double info_gain(double total_weight, double old_entropy) const;
  /// Gain ratio for the given gain, with an extra bag for the unknown part of total_weight.
  double gain_ratio(double total_weight, double gain) const;

  const std::vector<double>& raw() const { return per_class_per_bag_; }
  const std::vector<double>& raw_per_bag() const { return per_bag_; }
  const std::vector<double>& raw_per_class() const { return per_class_; }
  /// Rebuilds a distribution from its table (model files).
  static Distribution from_table(int num_bags, int num_classes, const std::vector<double>& table);
  /// Restores a distribution exactly, sums included (throws std::invalid_argument on size
  /// mismatch).
  static Distribution from_parts(int num_bags, int num_classes, std::vector<double> table,
                                 std::vector<double> per_bag, std::vector<double> per_class,
                                 double total);

 private:
  int bags_ = 0;
  int classes_ = 0;
  std::vector<double> per_class_per_bag_;
  std::vector<double> per_bag_;
  std::vector<double> per_class_;
  double total_ = 0;
};

}  // namespace autoexp::learners::internal
