// C4.5 split evaluation and selection, following Weka 3.6's J48 decision by decision.
#include "learners/internal/c45_split.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace autoexp::learners::internal {

double InstanceSet::sum_of_weights() const {
  double sum = 0;
  for (double w : weights) sum += w;
  return sum;
}

int SplitModel::which_subset(double value) const {
  if (is_missing(value)) return -1;
  switch (kind) {
    case Kind::kLeaf:
      return 0;
    case Kind::kNominal:
      return static_cast<int>(value);
    case Kind::kNumeric:
      return sm_or_eq(value, split_point) ? 0 : 1;
    case Kind::kBinaryNominal:
      return static_cast<int>(split_point) == static_cast<int>(value) ? 0 : 1;
  }
  return 0;
}

std::vector<double> SplitModel::missing_weights() const {
  std::vector<double> w(num_subsets);
  for (int i = 0; i < num_subsets; ++i) w[i] = distribution.per_bag(i) / distribution.total();
  return w;
}

C45Context::C45Context(const Dataset& d, int min_obj, bool binary)
    : data(&d),
      num_classes(d.num_classes()),
      min_objects(min_obj),
      binary_splits(binary),
      all_rows(d.num_rows()) {
  klass.resize(d.num_rows());
  for (std::size_t r = 0; r < d.num_rows(); ++r) {
    const double c = d.class_value(r);
    klass[r] = is_missing(c) ? -1 : static_cast<int>(c);
  }
  distinct_values.resize(d.num_attributes());
  for (int a = 0; a < d.num_attributes(); ++a) {
    if (a == d.class_index() || !d.attribute(a).is_numeric()) continue;
    std::vector<double> values;
    values.reserve(d.num_rows());
    for (double v : d.column(a)) {
      if (!is_missing(v)) values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    distinct_values[a] = std::move(values);
  }
}

SortedSet make_sorted_set(const C45Context& context, const std::vector<std::uint32_t>& rows) {
  const Dataset& data = *context.data;
  SortedSet set;
  set.instances.rows = rows;
  set.instances.weights.resize(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) set.instances.weights[i] = data.weight(rows[i]);
  set.sorted.resize(data.num_attributes());
  for (int a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index() || !data.attribute(a).is_numeric()) continue;
    const auto& column = data.column(a);
    auto& order = set.sorted[a];
    for (std::uint32_t p = 0; p < rows.size(); ++p) {
      if (!is_missing(column[rows[p]])) order.push_back(p);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
      return column[rows[x]] < column[rows[y]];
    });
  }
  return set;
}

Distribution leaf_distribution(const C45Context& context, const InstanceSet& set) {
  Distribution d(1, context.num_classes);
  for (std::size_t i = 0; i < set.size(); ++i) d.add(0, context.klass[set.rows[i]], set.weights[i]);
  return d;
}

namespace {

// The outcome of evaluating one attribute at a node.
struct Candidate {
  int num_subsets = 0;  // 0 = no useful split
  double info_gain = 0;
  double gain_ratio = 0;
  double split_point = DBL_MAX;
  Distribution distribution;
};

// Multi-way split on a nominal attribute (C45Split.handleEnumeratedAttribute).
Candidate evaluate_nominal(const C45Context& ctx, const InstanceSet& set, int attribute,
                           double sum_of_weights) {
  const auto& column = ctx.data->column(attribute);
  Candidate c;
  const int values = ctx.data->attribute(attribute).num_values();
  c.distribution = Distribution(values, ctx.num_classes);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double v = column[set.rows[i]];
    if (!is_missing(v))
      c.distribution.add(static_cast<int>(v), ctx.klass[set.rows[i]], set.weights[i]);
  }
  if (c.distribution.check(ctx.min_objects)) {
    c.num_subsets = values;
    c.info_gain = c.distribution.info_gain(sum_of_weights);
    c.gain_ratio = c.distribution.gain_ratio(sum_of_weights, c.info_gain);
  }
  return c;
}

// One label against the rest (BinC45Split.handleEnumeratedAttribute).
Candidate evaluate_binary_nominal(const C45Context& ctx, const InstanceSet& set, int attribute,
                                  double sum_of_weights) {
  const auto& column = ctx.data->column(attribute);
  Candidate c;
  const int values = ctx.data->attribute(attribute).num_values();
  Distribution all(values, ctx.num_classes);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double v = column[set.rows[i]];
    if (!is_missing(v)) all.add(static_cast<int>(v), ctx.klass[set.rows[i]], set.weights[i]);
  }
  c.distribution = all;
  for (int i = 0; i < values; ++i) {
    if (!gr_or_eq(all.per_bag(i), ctx.min_objects)) continue;
    Distribution second = Distribution::one_against_rest(all, i);
    if (!second.check(ctx.min_objects)) continue;
    c.num_subsets = 2;
    const double ig = second.info_gain(sum_of_weights);
    const double ratio = second.gain_ratio(sum_of_weights, ig);
    if (i == 0 || gr(ratio, c.gain_ratio)) {
      c.gain_ratio = ratio;
      c.info_gain = ig;
      c.split_point = i;
      c.distribution = std::move(second);
    }
  }
  return c;
}

// Binary threshold on a numeric attribute (C45Split.handleNumericAttribute).
Candidate evaluate_numeric(const C45Context& ctx, const SortedSet& set, int attribute,
                           double sum_of_weights) {
  const auto& column = ctx.data->column(attribute);
  const auto& order = set.sorted[attribute];
  const auto& rows = set.instances.rows;
  const auto& weights = set.instances.weights;
  const int classes = ctx.num_classes;
  Candidate c;

  // All known instances start in bag 1.
  Distribution dist(2, classes);
  for (std::uint32_t p : order) dist.add(1, ctx.klass[rows[p]], weights[p]);
  const std::size_t first_miss = order.size();

  // Minimum instances per subset.
  double min_split = 0.1 * dist.total() / static_cast<double>(classes);
  if (sm_or_eq(min_split, ctx.min_objects)) {
    min_split = ctx.min_objects;
  } else if (gr(min_split, 25)) {
    min_split = 25;
  }
  if (sm(static_cast<double>(first_miss), 2 * min_split)) return c;

  // Scan the candidate thresholds; class entropies are cached and refreshed only for the
  // classes that moved, then summed in Weka's order so the values are the same.
  const double default_entropy = dist.old_entropy();
  std::vector<double> lf0(classes, 0.0), lf1(classes);
  for (int k = 0; k < classes; ++k) lf1[k] = log_func(dist.per_class_per_bag(1, k));
  std::vector<char> dirty(classes, 0);
  const double known_total = dist.total();
  const double unknown_rate = (sum_of_weights - known_total) / sum_of_weights;
  double best_gain = 0;
  long split_index = -1;
  int index = 0;
  std::size_t last = 0;
  for (std::size_t next = 1; next < first_miss; ++next) {
    if (!(column[rows[order[next - 1]]] + 1e-5 < column[rows[order[next]]])) continue;
    for (std::size_t i = last; i < next; ++i) {
      const int k = ctx.klass[rows[order[i]]];
      dist.shift(1, 0, k, weights[order[i]]);
      dirty[k] = 1;
    }
    last = next;
    if (!(gr_or_eq(dist.per_bag(0), min_split) && gr_or_eq(dist.per_bag(1), min_split))) continue;
    double value = 0;
    for (int k = 0; k < classes; ++k) {
      if (dirty[k]) {
        lf0[k] = log_func(dist.per_class_per_bag(0, k));
        lf1[k] = log_func(dist.per_class_per_bag(1, k));
        dirty[k] = 0;
      }
      value = value + lf0[k];
    }
    value = value - log_func(dist.per_bag(0));
    for (int k = 0; k < classes; ++k) value = value + lf1[k];
    value = value - log_func(dist.per_bag(1));
    double numerator = default_entropy - (-value);
    numerator = (1 - unknown_rate) * numerator;
    const double gain = eq(numerator, 0) ? 0.0 : numerator / known_total;
    if (gr(gain, best_gain)) {
      best_gain = gain;
      split_index = static_cast<long>(next) - 1;
    }
    ++index;
  }
  if (index == 0) return c;

  // MDL correction for the choice among `index` thresholds.
  static const double kLog2 = std::log(2.0);
  const double corrected =
      best_gain - (std::log(static_cast<double>(index)) / kLog2) / sum_of_weights;
  if (sm_or_eq(corrected, 0)) return c;
  c.num_subsets = 2;
  c.info_gain = corrected;
  const double below = column[rows[order[split_index]]];
  const double above = column[rows[order[split_index + 1]]];
  c.split_point = (above + below) / 2;
  if (c.split_point == above) c.split_point = below;

  // The distribution of the chosen threshold, summed as Weka's addRange does.
  c.distribution = Distribution(2, classes);
  double sum = 0;
  for (long i = 0; i <= split_index; ++i) {
    const std::uint32_t p = order[i];
    sum = sum + weights[p];
    c.distribution.add_class_only(0, ctx.klass[rows[p]], weights[p]);
  }
  c.distribution.add_bag_sum(0, sum);
  sum = 0;
  for (std::size_t i = static_cast<std::size_t>(split_index) + 1; i < first_miss; ++i) {
    const std::uint32_t p = order[i];
    sum = sum + weights[p];
    c.distribution.add_class_only(1, ctx.klass[rows[p]], weights[p]);
  }
  c.distribution.add_bag_sum(1, sum);
  c.gain_ratio = c.distribution.gain_ratio(sum_of_weights, c.info_gain);
  return c;
}

// Weka's setSplitPoint: the largest value of the full input not above the threshold
// (within Weka's tolerance), scanning the input in its original order.
double actual_split_point(const C45Context& ctx, int attribute, double split_point) {
  const auto& values = ctx.distinct_values[attribute];
  // Values qualifying are those with sm_or_eq(v, split_point); find the largest.
  auto it = std::upper_bound(values.begin(), values.end(), split_point + 2 * kSmall);
  while (it != values.begin() && !sm_or_eq(*(it - 1), split_point)) --it;
  if (it == values.begin()) return -DBL_MAX;
  const double top = *(it - 1);
  // Fast path: nothing else within Weka's tolerance of the top value, so the scan order
  // cannot matter.
  if (it - 1 == values.begin() || gr(top, *(it - 2))) return top;
  double best = -DBL_MAX;
  for (double v : ctx.data->column(attribute)) {
    if (!is_missing(v) && gr(v, best) && sm_or_eq(v, split_point)) best = v;
  }
  return best;
}

}  // namespace

SplitModel select_split(const C45Context& ctx, const SortedSet& set) {
  const Dataset& data = *ctx.data;
  const InstanceSet& instances = set.instances;
  SplitModel no_split;
  no_split.kind = SplitModel::Kind::kLeaf;
  no_split.num_subsets = 1;
  no_split.distribution = leaf_distribution(ctx, instances);
  const Distribution& check = no_split.distribution;
  if (sm(check.total(), 2 * ctx.min_objects) ||
      eq(check.total(), check.per_class(check.max_class()))) {
    return no_split;
  }

  // Are all attributes nominal with many labels?
  const double many = 0.3 * static_cast<double>(ctx.all_rows);
  bool multi_valued = true;
  for (int a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index()) continue;
    if (data.attribute(a).is_numeric() || sm(data.attribute(a).num_values(), many)) {
      multi_valued = false;
      break;
    }
  }

  // Evaluate every attribute.
  const double sum_of_weights = instances.sum_of_weights();
  std::vector<Candidate> candidates(data.num_attributes());
  double average_gain = 0;
  int valid = 0;
  for (int a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index()) continue;
    const Attribute& attr = data.attribute(a);
    if (attr.is_numeric()) {
      candidates[a] = evaluate_numeric(ctx, set, a, sum_of_weights);
    } else if (ctx.binary_splits) {
      candidates[a] = evaluate_binary_nominal(ctx, instances, a, sum_of_weights);
    } else {
      candidates[a] = evaluate_nominal(ctx, instances, a, sum_of_weights);
    }
    if (candidates[a].num_subsets > 0 &&
        (attr.is_numeric() || multi_valued || sm(attr.num_values(), many))) {
      average_gain = average_gain + candidates[a].info_gain;
      ++valid;
    }
  }
  if (valid == 0) return no_split;
  average_gain = average_gain / static_cast<double>(valid);

  // Best gain ratio among the splits with at least (about) average gain.
  double min_result = 0;
  int best = -1;
  for (int a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index() || candidates[a].num_subsets == 0) continue;
    if (candidates[a].info_gain >= average_gain - 1e-3 &&
        gr(candidates[a].gain_ratio, min_result)) {
      best = a;
      min_result = candidates[a].gain_ratio;
    }
  }
  if (eq(min_result, 0)) return no_split;

  Candidate& chosen = candidates[best];
  SplitModel model;
  model.attribute = best;
  model.num_subsets = chosen.num_subsets;
  model.split_point = chosen.split_point;
  model.kind =
      data.attribute(best).is_numeric()
          ? SplitModel::Kind::kNumeric
          : (ctx.binary_splits ? SplitModel::Kind::kBinaryNominal : SplitModel::Kind::kNominal);
  model.distribution = std::move(chosen.distribution);

  // Add the instances with unknown values so the model holds the complete distribution.
  const auto& column = data.column(best);
  const std::vector<double> probs = model.distribution.unknown_proportions();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (is_missing(column[instances.rows[i]])) {
      model.distribution.add_unknown(ctx.klass[instances.rows[i]], instances.weights[i], probs);
    }
  }
  if (model.kind == SplitModel::Kind::kNumeric) {
    model.split_point = actual_split_point(ctx, best, model.split_point);
  }
  return model;
}

Distribution reset_distribution(const C45Context& ctx, const SplitModel& model,
                                const InstanceSet& set) {
  if (model.kind == SplitModel::Kind::kLeaf) {
    return leaf_distribution(ctx, set);
  }
  const auto& column = ctx.data->column(model.attribute);
  Distribution d(model.num_subsets, ctx.num_classes);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const int subset = model.which_subset(column[set.rows[i]]);
    if (subset > -1) d.add(subset, ctx.klass[set.rows[i]], set.weights[i]);
  }
  const std::vector<double> probs = d.unknown_proportions();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (is_missing(column[set.rows[i]])) {
      d.add_unknown(ctx.klass[set.rows[i]], set.weights[i], probs);
    }
  }
  return d;
}

Distribution distribution_for(const C45Context& ctx, const SplitModel& model,
                              const InstanceSet& set) {
  Distribution d(model.num_subsets, ctx.num_classes);
  if (model.kind == SplitModel::Kind::kLeaf) {
    for (std::size_t i = 0; i < set.size(); ++i) d.add(0, ctx.klass[set.rows[i]], set.weights[i]);
    return d;
  }
  const auto& column = ctx.data->column(model.attribute);
  const std::vector<double> weights = model.missing_weights();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const int subset = model.which_subset(column[set.rows[i]]);
    if (subset > -1) {
      d.add(subset, ctx.klass[set.rows[i]], set.weights[i]);
    } else {
      d.add_weights(ctx.klass[set.rows[i]], set.weights[i], weights);
    }
  }
  return d;
}

std::vector<InstanceSet> split_instances(const C45Context& ctx, const SplitModel& model,
                                         const InstanceSet& set) {
  std::vector<InstanceSet> out(model.num_subsets);
  const auto& column = ctx.data->column(model.attribute);
  const std::vector<double> weights = model.missing_weights();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const int subset = model.which_subset(column[set.rows[i]]);
    if (subset > -1) {
      out[subset].add(set.rows[i], set.weights[i]);
    } else {
      for (int j = 0; j < model.num_subsets; ++j) {
        if (gr(weights[j], 0)) out[j].add(set.rows[i], weights[j] * set.weights[i]);
      }
    }
  }
  return out;
}

std::vector<SortedSet> split_sorted(const C45Context& ctx, const SplitModel& model,
                                    const SortedSet& set) {
  const int subsets = model.num_subsets;
  std::vector<SortedSet> out(subsets);
  const auto& column = ctx.data->column(model.attribute);
  const std::vector<double> weights = model.missing_weights();
  std::vector<char> receives(subsets);
  for (int j = 0; j < subsets; ++j) receives[j] = gr(weights[j], 0);

  // Route each instance; remember where it landed.
  const InstanceSet& in = set.instances;
  const std::size_t n = in.size();
  std::vector<int> subset_of(n);
  std::vector<std::uint32_t> position(n);  // known: position in its child; missing: rank
  std::vector<std::vector<std::uint32_t>> missing_position(subsets);
  std::uint32_t missing_rank = 0;
  for (int j = 0; j < subsets; ++j) {
    out[j].instances.rows.reserve(n / subsets + 1);
    out[j].instances.weights.reserve(n / subsets + 1);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int subset = model.which_subset(column[in.rows[i]]);
    subset_of[i] = subset;
    if (subset > -1) {
      position[i] = static_cast<std::uint32_t>(out[subset].instances.size());
      out[subset].instances.add(in.rows[i], in.weights[i]);
    } else {
      position[i] = missing_rank++;
      for (int j = 0; j < subsets; ++j) {
        if (!receives[j]) continue;
        missing_position[j].push_back(static_cast<std::uint32_t>(out[j].instances.size()));
        out[j].instances.add(in.rows[i], weights[j] * in.weights[i]);
      }
    }
  }

  // Carry the per-attribute orders over.
  for (int j = 0; j < subsets; ++j) out[j].sorted.resize(set.sorted.size());
  for (std::size_t a = 0; a < set.sorted.size(); ++a) {
    const auto& order = set.sorted[a];
    if (order.empty()) continue;
    for (int j = 0; j < subsets; ++j) out[j].sorted[a].reserve(out[j].instances.size());
    for (std::uint32_t p : order) {
      const int subset = subset_of[p];
      if (subset > -1) {
        out[subset].sorted[a].push_back(position[p]);
      } else {
        for (int j = 0; j < subsets; ++j) {
          if (receives[j]) out[j].sorted[a].push_back(missing_position[j][position[p]]);
        }
      }
    }
  }
  return out;
}

}  // namespace autoexp::learners::internal
