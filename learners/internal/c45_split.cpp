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
}

SortedSet make_sorted_set(C45Context& context, const std::vector<std::uint32_t>& rows) {
  const Dataset& data = *context.data;
  const std::size_t n = rows.size();
  SortedSet set;
  set.instances.rows = rows;
  set.instances.weights.resize(n);
  set.klass.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    set.instances.weights[i] = data.weight(rows[i]);
    set.klass[i] = context.klass[rows[i]];
  }
  set.codes.resize(data.num_attributes());
  set.sorted.resize(data.num_attributes());
  for (int a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index()) continue;
    const auto& column = data.column(a);
    if (data.attribute(a).is_nominal()) {
      auto& codes = set.codes[a];
      codes.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double v = column[rows[i]];
        codes[i] = is_missing(v) ? -1 : static_cast<std::int32_t>(v);
      }
      continue;
    }
    // Sort (value, position) pairs, then lay the entries out.
    std::vector<std::pair<double, std::uint32_t>> pairs;
    pairs.reserve(n);
    for (std::uint32_t p = 0; p < n; ++p) {
      const double v = column[rows[p]];
      if (!is_missing(v)) pairs.emplace_back(v, p);
    }
    radix_sort_by_key(pairs);
    auto& order = set.sorted[a];
    order.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::uint32_t p = pairs[i].second;
      order[i] = {pairs[i].first, set.instances.weights[p], p, set.klass[p]};
    }
    // Distinct values of the full input (rows with a missing class included).
    std::vector<double> values;
    values.reserve(pairs.size());
    for (const auto& pv : pairs) {
      if (values.empty() || values.back() != pv.first) values.push_back(pv.first);
    }
    if (n != data.num_rows()) {
      for (std::size_t r = 0; r < data.num_rows(); ++r) {
        if (context.klass[r] < 0 && !is_missing(column[r])) values.push_back(column[r]);
      }
      std::sort(values.begin(), values.end());
      values.erase(std::unique(values.begin(), values.end()), values.end());
    }
    context.distinct_values[a] = std::move(values);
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

// The class counts per label of a nominal attribute over the known values.
Distribution label_distribution(const C45Context& ctx, const SortedSet& set, int attribute) {
  const auto& codes = set.codes[attribute];
  const auto& weights = set.instances.weights;
  Distribution d(ctx.data->attribute(attribute).num_values(), ctx.num_classes);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] >= 0) d.add(codes[i], set.klass[i], weights[i]);
  }
  return d;
}

// Multi-way split on a nominal attribute (C45Split.handleEnumeratedAttribute).
Candidate evaluate_nominal(const C45Context& ctx, const SortedSet& set, int attribute,
                           double sum_of_weights) {
  Candidate c;
  c.distribution = label_distribution(ctx, set, attribute);
  if (c.distribution.check(ctx.min_objects)) {
    c.num_subsets = ctx.data->attribute(attribute).num_values();
    c.info_gain = c.distribution.info_gain(sum_of_weights);
    c.gain_ratio = c.distribution.gain_ratio(sum_of_weights, c.info_gain);
  }
  return c;
}

// One label against the rest (BinC45Split.handleEnumeratedAttribute).
Candidate evaluate_binary_nominal(const C45Context& ctx, const SortedSet& set, int attribute,
                                  double sum_of_weights) {
  Candidate c;
  const int values = ctx.data->attribute(attribute).num_values();
  const Distribution all = label_distribution(ctx, set, attribute);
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
  const auto& order = set.sorted[attribute];
  const int classes = ctx.num_classes;
  Candidate c;

  // All known instances start in bag 1.
  Distribution dist(2, classes);
  for (const SortedEntry& e : order) dist.add(1, e.klass, e.weight);
  const std::size_t first_miss = order.size();

  // Minimum instances per subset.
  double min_split = 0.1 * dist.total() / static_cast<double>(classes);
  if (sm_or_eq(min_split, ctx.min_objects)) {
    min_split = ctx.min_objects;
  } else if (gr(min_split, 25)) {
    min_split = 25;
  }
  if (sm(static_cast<double>(first_miss), 2 * min_split)) return c;

  // Scan the candidate thresholds in batches: (1) move instances and note the class counts
  // that changed and the bag sizes at each threshold, (2) take all their x·log2(x) terms in
  // one independent loop (the expensive part, now free of branches and dependencies), (3)
  // assemble each threshold's entropy in Weka's order of additions and keep the best, as
  // Weka does (a later threshold wins only if more than 1e-6 better).
  const double default_entropy = dist.old_entropy();
  std::vector<double> lf0(classes, 0.0), lf1(classes);
  for (int k = 0; k < classes; ++k) lf1[k] = log_func(dist.per_class_per_bag(1, k));
  const double known_total = dist.total();
  const double unknown_rate = (sum_of_weights - known_total) / sum_of_weights;
  double best_gain = 0;
  long split_index = -1;
  int index = 0;

  struct Change {  // new counts of one class after a move
    std::int32_t klass;
    double in0, in1;
  };
  struct Group {  // one threshold: the changes up to it, the bag sizes there
    std::uint32_t changes_end;
    bool valid;  // both bags hold at least min_split
    double bag0, bag1;
    long split_index;
  };
  constexpr std::size_t kBatch = 256;
  std::vector<Change> changes;
  std::vector<Group> groups;
  std::vector<double> change_lf0, change_lf1, bag_lf0, bag_lf1;
  changes.reserve(kBatch * 2);
  groups.reserve(kBatch);
  std::vector<char> dirty(classes, 0);
  std::size_t last = 0;
  std::size_t next = 1;
  while (next < first_miss) {
    // (1) Collect up to kBatch thresholds.
    changes.clear();
    groups.clear();
    for (; next < first_miss && groups.size() < kBatch; ++next) {
      if (!(order[next - 1].value + 1e-5 < order[next].value)) continue;
      if (next - last == 1) {
        const SortedEntry& e = order[last];
        dist.shift(1, 0, e.klass, e.weight);
        changes.push_back(
            {e.klass, dist.per_class_per_bag(0, e.klass), dist.per_class_per_bag(1, e.klass)});
      } else {
        for (std::size_t i = last; i < next; ++i) {
          dist.shift(1, 0, order[i].klass, order[i].weight);
          dirty[order[i].klass] = 1;
        }
        for (int k = 0; k < classes; ++k) {
          if (!dirty[k]) continue;
          dirty[k] = 0;
          changes.push_back({k, dist.per_class_per_bag(0, k), dist.per_class_per_bag(1, k)});
        }
      }
      last = next;
      const double bag0 = dist.per_bag(0), bag1 = dist.per_bag(1);
      groups.push_back({static_cast<std::uint32_t>(changes.size()),
                        gr_or_eq(bag0, min_split) && gr_or_eq(bag1, min_split), bag0, bag1,
                        static_cast<long>(next) - 1});
    }
    // (2) The logarithms.
    change_lf0.resize(changes.size());
    change_lf1.resize(changes.size());
    for (std::size_t i = 0; i < changes.size(); ++i) {
      change_lf0[i] = log_func(changes[i].in0);
      change_lf1[i] = log_func(changes[i].in1);
    }
    bag_lf0.resize(groups.size());
    bag_lf1.resize(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      bag_lf0[g] = groups[g].valid ? log_func(groups[g].bag0) : 0.0;
      bag_lf1[g] = groups[g].valid ? log_func(groups[g].bag1) : 0.0;
    }
    // (3) Entropy and gain per threshold, in order.
    std::size_t c_index = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (; c_index < groups[g].changes_end; ++c_index) {
        lf0[changes[c_index].klass] = change_lf0[c_index];
        lf1[changes[c_index].klass] = change_lf1[c_index];
      }
      if (!groups[g].valid) continue;
      double value = 0;
      for (int k = 0; k < classes; ++k) value = value + lf0[k];
      value = value - bag_lf0[g];
      for (int k = 0; k < classes; ++k) value = value + lf1[k];
      value = value - bag_lf1[g];
      double numerator = default_entropy - (-value);
      numerator = (1 - unknown_rate) * numerator;
      const double gain = eq(numerator, 0) ? 0.0 : numerator / known_total;
      if (gr(gain, best_gain)) {
        best_gain = gain;
        split_index = groups[g].split_index;
      }
      ++index;
    }
  }
  if (index == 0) return c;

  // MDL correction for the choice among `index` thresholds.
  const double corrected =
      best_gain - (std::log(static_cast<double>(index)) / kLn2) / sum_of_weights;
  if (sm_or_eq(corrected, 0)) return c;
  c.num_subsets = 2;
  c.info_gain = corrected;
  const double below = order[split_index].value;
  const double above = order[split_index + 1].value;
  c.split_point = (above + below) / 2;
  if (c.split_point == above) c.split_point = below;

  // The distribution of the chosen threshold, summed as Weka's addRange does.
  c.distribution = Distribution(2, classes);
  double sum = 0;
  for (long i = 0; i <= split_index; ++i) {
    sum = sum + order[i].weight;
    c.distribution.add_class_only(0, order[i].klass, order[i].weight);
  }
  c.distribution.add_bag_sum(0, sum);
  sum = 0;
  for (std::size_t i = static_cast<std::size_t>(split_index) + 1; i < first_miss; ++i) {
    sum = sum + order[i].weight;
    c.distribution.add_class_only(1, order[i].klass, order[i].weight);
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

// Which positions of the set have a known value of `attribute`.
std::vector<char> known_mask(const SortedSet& set, int attribute) {
  std::vector<char> known(set.instances.size(), 0);
  if (!set.codes[attribute].empty()) {
    const auto& codes = set.codes[attribute];
    for (std::size_t i = 0; i < codes.size(); ++i) known[i] = codes[i] >= 0;
  } else {
    for (const SortedEntry& e : set.sorted[attribute]) known[e.position] = 1;
  }
  return known;
}

}  // namespace

SplitModel select_split(const C45Context& ctx, const SortedSet& set) {
  const Dataset& data = *ctx.data;
  const InstanceSet& instances = set.instances;
  SplitModel no_split;
  no_split.kind = SplitModel::Kind::kLeaf;
  no_split.num_subsets = 1;
  no_split.distribution = Distribution(1, ctx.num_classes);
  for (std::size_t i = 0; i < instances.size(); ++i) {
    no_split.distribution.add(0, set.klass[i], instances.weights[i]);
  }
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
      candidates[a] = evaluate_binary_nominal(ctx, set, a, sum_of_weights);
    } else {
      candidates[a] = evaluate_nominal(ctx, set, a, sum_of_weights);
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
  const std::vector<char> known = known_mask(set, best);
  const std::vector<double> probs = model.distribution.unknown_proportions();
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (!known[i]) model.distribution.add_unknown(set.klass[i], instances.weights[i], probs);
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

std::vector<SortedSet> split_sorted(const C45Context& /*context*/, const SplitModel& model,
                                    const SortedSet& set) {
  const int subsets = model.num_subsets;
  const InstanceSet& in = set.instances;
  const std::size_t n = in.size();
  const std::vector<double> weights = model.missing_weights();
  std::vector<char> receives(subsets);
  for (int j = 0; j < subsets; ++j) receives[j] = gr(weights[j], 0);

  // Where each position goes: its subset (-1 = missing value) and its index there. A child
  // holds the instances with a known value first, then those with a missing one, each group
  // in the parent's order.
  struct Route {
    std::int32_t subset;
    std::uint32_t index;  // known: position in the child; missing: rank among the missing
  };
  std::vector<Route> route(n, Route{-1, 0});
  if (model.kind == SplitModel::Kind::kNumeric) {
    for (const SortedEntry& e : set.sorted[model.attribute]) {
      route[e.position].subset = sm_or_eq(e.value, model.split_point) ? 0 : 1;
    }
  } else {
    const auto& codes = set.codes[model.attribute];
    for (std::size_t i = 0; i < n; ++i) {
      if (codes[i] >= 0) route[i].subset = model.which_subset(codes[i]);
    }
  }
  std::vector<std::uint32_t> known(subsets, 0);
  std::uint32_t missing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Route& r = route[i];
    r.index = r.subset >= 0 ? known[r.subset]++ : missing++;
  }

  // The children's instances, classes and nominal labels.
  std::vector<SortedSet> out(subsets);
  std::vector<std::size_t> size(subsets);
  for (int j = 0; j < subsets; ++j) {
    size[j] = known[j] + (receives[j] ? missing : 0);
    out[j].instances.rows.resize(size[j]);
    out[j].instances.weights.resize(size[j]);
    out[j].klass.resize(size[j]);
    out[j].codes.resize(set.codes.size());
    out[j].sorted.resize(set.sorted.size());
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Route r = route[i];
    if (r.subset >= 0) {
      SortedSet& child = out[r.subset];
      child.instances.rows[r.index] = in.rows[i];
      child.instances.weights[r.index] = in.weights[i];
      child.klass[r.index] = set.klass[i];
    } else {
      for (int j = 0; j < subsets; ++j) {
        if (!receives[j]) continue;
        const std::size_t at = known[j] + r.index;
        out[j].instances.rows[at] = in.rows[i];
        out[j].instances.weights[at] = weights[j] * in.weights[i];
        out[j].klass[at] = set.klass[i];
      }
    }
  }
  for (std::size_t a = 0; a < set.codes.size(); ++a) {
    const auto& codes = set.codes[a];
    if (codes.empty()) continue;
    for (int j = 0; j < subsets; ++j) out[j].codes[a].resize(size[j]);
    for (std::size_t i = 0; i < n; ++i) {
      const Route r = route[i];
      if (r.subset >= 0) {
        out[r.subset].codes[a][r.index] = codes[i];
      } else {
        for (int j = 0; j < subsets; ++j) {
          if (receives[j]) out[j].codes[a][known[j] + r.index] = codes[i];
        }
      }
    }
  }

  // The per-attribute orders, carried over in one pass (a child's list is never longer
  // than its instance count, so that much is allocated and the rest trimmed).
  std::vector<std::size_t> fill(subsets);
  for (std::size_t a = 0; a < set.sorted.size(); ++a) {
    const auto& order = set.sorted[a];
    if (order.empty()) continue;
    for (int j = 0; j < subsets; ++j) {
      out[j].sorted[a].resize(size[j]);
      fill[j] = 0;
    }
    for (const SortedEntry& e : order) {
      const Route r = route[e.position];
      if (r.subset >= 0) {
        out[r.subset].sorted[a][fill[r.subset]++] = {e.value, e.weight, r.index, e.klass};
      } else {
        for (int j = 0; j < subsets; ++j) {
          if (receives[j]) {
            out[j].sorted[a][fill[j]++] = {e.value, weights[j] * e.weight, known[j] + r.index,
                                           e.klass};
          }
        }
      }
    }
    for (int j = 0; j < subsets; ++j) out[j].sorted[a].resize(fill[j]);
  }
  return out;
}

}  // namespace autoexp::learners::internal
