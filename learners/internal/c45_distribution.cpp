// C4.5 class distributions and split criteria.
#include "learners/internal/c45_distribution.h"

#include <stdexcept>

namespace autoexp::learners::internal {

Distribution Distribution::merged(const Distribution& other) {
  Distribution d(1, other.classes_);
  d.total_ = other.total_;
  d.per_class_ = other.per_class_;
  for (int c = 0; c < other.classes_; ++c) d.per_class_per_bag_[c] = other.per_class_[c];
  d.per_bag_[0] = other.total_;
  return d;
}

Distribution Distribution::one_against_rest(const Distribution& other, int index) {
  Distribution d(2, other.classes_);
  d.total_ = other.total_;
  d.per_class_ = other.per_class_;
  for (int c = 0; c < other.classes_; ++c) {
    d.per_class_per_bag_[c] = other.per_class_per_bag(index, c);
    d.per_class_per_bag_[other.classes_ + c] = other.per_class_[c] - d.per_class_per_bag_[c];
  }
  d.per_bag_[0] = other.per_bag_[index];
  d.per_bag_[1] = d.total_ - d.per_bag_[0];
  return d;
}

Distribution Distribution::from_table(int num_bags, int num_classes,
                                      const std::vector<double>& table) {
  Distribution d(num_bags, num_classes);
  for (int b = 0; b < num_bags; ++b) {
    for (int c = 0; c < num_classes; ++c) {
      const double v = table.at(static_cast<std::size_t>(b) * num_classes + c);
      d.per_class_per_bag_[b * num_classes + c] = v;
      d.per_bag_[b] += v;
      d.per_class_[c] += v;
      d.total_ += v;
    }
  }
  return d;
}

Distribution Distribution::from_parts(int num_bags, int num_classes, std::vector<double> table,
                                      std::vector<double> per_bag, std::vector<double> per_class,
                                      double total) {
  if (num_bags < 1 || num_classes < 1 ||
      table.size() != static_cast<std::size_t>(num_bags) * num_classes ||
      per_bag.size() != static_cast<std::size_t>(num_bags) ||
      per_class.size() != static_cast<std::size_t>(num_classes)) {
    throw std::invalid_argument("distribution: table sizes do not match bags and classes");
  }
  Distribution d;
  d.bags_ = num_bags;
  d.classes_ = num_classes;
  d.per_class_per_bag_ = std::move(table);
  d.per_bag_ = std::move(per_bag);
  d.per_class_ = std::move(per_class);
  d.total_ = total;
  return d;
}

std::vector<double> Distribution::unknown_proportions() const {
  std::vector<double> probs(bags_);
  for (int b = 0; b < bags_; ++b) {
    probs[b] = eq(total_, 0) ? 1.0 / bags_ : per_bag_[b] / total_;
  }
  return probs;
}

bool Distribution::check(double min_objects) const {
  int counter = 0;
  for (int b = 0; b < bags_; ++b) {
    if (gr_or_eq(per_bag_[b], min_objects)) ++counter;
  }
  return counter > 1;
}

int Distribution::max_bag() const {
  double max = 0;
  int index = -1;
  for (int b = 0; b < bags_; ++b) {
    if (gr_or_eq(per_bag_[b], max)) {
      max = per_bag_[b];
      index = b;
    }
  }
  return index;
}

int Distribution::max_class() const {
  double max = 0;
  int index = 0;
  for (int c = 0; c < classes_; ++c) {
    if (gr(per_class_[c], max)) {
      max = per_class_[c];
      index = c;
    }
  }
  return index;
}

int Distribution::max_class(int bag) const {
  if (!gr(per_bag_[bag], 0)) return max_class();
  double max = 0;
  int index = 0;
  for (int c = 0; c < classes_; ++c) {
    if (gr(per_class_per_bag(bag, c), max)) {
      max = per_class_per_bag(bag, c);
      index = c;
    }
  }
  return index;
}

double Distribution::old_entropy() const {
  double value = 0;
  for (int c = 0; c < classes_; ++c) value = value + log_func(per_class_[c]);
  return log_func(total_) - value;
}

double Distribution::new_entropy() const {
  double value = 0;
  for (int b = 0; b < bags_; ++b) {
    for (int c = 0; c < classes_; ++c) value = value + log_func(per_class_per_bag(b, c));
    value = value - log_func(per_bag_[b]);
  }
  return -value;
}

double Distribution::split_entropy() const {
  double value = 0;
  for (int b = 0; b < bags_; ++b) value = value + log_func(per_bag_[b]);
  return log_func(total_) - value;
}

double Distribution::info_gain(double total_weight) const {
  return info_gain(total_weight, old_entropy());
}

double Distribution::info_gain(double total_weight, double old_ent) const {
  const double unknown = total_weight - total_;
  const double unknown_rate = unknown / total_weight;
  double numerator = old_ent - new_entropy();
  numerator = (1 - unknown_rate) * numerator;
  if (eq(numerator, 0)) return 0;
  return numerator / total_;
}

double Distribution::gain_ratio(double total_weight, double gain) const {
  // Split information with the unknown part as an extra bag.
  double denominator = 0;
  const double unknown = total_weight - total_;
  if (gr(total_, 0)) {
    for (int b = 0; b < bags_; ++b) denominator = denominator - log_func(per_bag_[b]);
    denominator = denominator - log_func(unknown);
    denominator = denominator + log_func(total_weight);
  }
  if (eq(denominator, 0)) return 0;
  denominator = denominator / total_weight;
  return gain / denominator;
}

}  // namespace autoexp::learners::internal
