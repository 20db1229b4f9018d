// Growing a REPTree: per-attribute split evaluation (information gain for a nominal class,
// variance reduction for a numeric one) and the recursive split of the instance lists, in
// Weka 3.6's order of operations.
#include <cfloat>
#include <cmath>

#include "learners/internal/c45_distribution.h"
#include "learners/internal/rep_node.h"
#include "learners/internal/weka_sort.h"

namespace autoexp::learners::internal {

int RepNode::num_nodes() const {
  if (attribute == -1) return 1;
  int size = 1;
  for (const auto& s : successors) size += s.num_nodes();
  return size;
}

namespace {

double ln_func(double x) { return x <= 0 ? 0 : x * std::log(x); }

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

void normalize(std::vector<double>& v) {
  const double s = sum(v);
  if (std::isnan(s) || s == 0) return;
  for (double& x : v) x /= s;
}

int max_index(const std::vector<double>& v) {
  double maximum = 0;
  int index = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i == 0 || v[i] > maximum) {
      index = static_cast<int>(i);
      maximum = v[i];
    }
  }
  return index;
}

using Matrix = std::vector<std::vector<double>>;

// ContingencyTables.entropyOverColumns.
double entropy_over_columns(const Matrix& m) {
  double value = 0, total = 0;
  for (std::size_t j = 0; j < m[0].size(); ++j) {
    double column = 0;
    for (std::size_t i = 0; i < m.size(); ++i) column += m[i][j];
    value = value - ln_func(column);
    total += column;
  }
  if (eq(total, 0)) return 0;
  return (value + ln_func(total)) / (total * kLn2);
}

// ContingencyTables.entropyConditionedOnRows.
double entropy_conditioned_on_rows(const Matrix& m) {
  double value = 0, total = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    double row = 0;
    for (std::size_t j = 0; j < m[0].size(); ++j) {
      value = value + ln_func(m[i][j]);
      row += m[i][j];
    }
    value = value - ln_func(row);
    total += row;
  }
  if (eq(total, 0)) return 0;
  return -value / (total * kLn2);
}

double gain(const Matrix& dist, double prior) { return prior - entropy_conditioned_on_rows(dist); }

double single_variance(double s, double ss, double weight) { return ss - ((s * s) / weight); }

double variance(const std::vector<double>& s, const std::vector<double>& ss,
                const std::vector<double>& weights) {
  double var = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (weights[i] > 0) var += single_variance(s[i], ss[i], weights[i]);
  }
  return var;
}

// What one attribute offers at a node.
struct AttributeSplit {
  double split_point = std::nan("");
  double value = 0;  // gain
  Matrix dist;
  std::vector<double> props;
  std::vector<double> subset_weights;
};

void make_props(AttributeSplit& s) {
  if (!(sum(s.props) > 0)) {
    for (double& p : s.props) p = 1.0 / static_cast<double>(s.props.size());
  } else {
    normalize(s.props);
  }
}

// Weka's distribution() for a nominal class.
AttributeSplit nominal_class_split(const Dataset& data, int att, const std::vector<int>& idx,
                                   const std::vector<double>& w) {
  const Attribute& attribute = data.attribute(att);
  const int classes = data.num_classes();
  AttributeSplit s;
  std::size_t i = 0;
  auto klass = [&](std::size_t k) { return static_cast<int>(data.class_value(idx[k])); };
  if (attribute.is_nominal()) {
    s.dist.assign(attribute.num_values(), std::vector<double>(classes, 0.0));
    for (i = 0; i < idx.size(); ++i) {
      const double v = data.value(idx[i], att);
      if (is_missing(v)) break;
      s.dist[static_cast<int>(v)][klass(i)] += w[i];
    }
  } else {
    Matrix current(2, std::vector<double>(classes, 0.0));
    s.dist.assign(2, std::vector<double>(classes, 0.0));
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (is_missing(data.value(idx[j], att))) break;
      current[1][klass(j)] += w[j];
    }
    const double prior = entropy_over_columns(current);
    s.dist[1] = current[1];
    double current_split = data.value(idx[0], att);
    double best = -DBL_MAX;
    for (i = 0; i < idx.size(); ++i) {
      const double v = data.value(idx[i], att);
      if (is_missing(v)) break;
      if (v > current_split) {
        const double value = gain(current, prior);
        if (value > best) {
          best = value;
          s.split_point = (v + current_split) / 2.0;
          if (s.split_point <= current_split) s.split_point = v;
          s.dist = current;
        }
      }
      current_split = v;
      current[0][klass(i)] += w[i];
      current[1][klass(i)] -= w[i];
    }
  }
  // Proportions, then spread the missing values.
  s.props.resize(s.dist.size());
  for (std::size_t k = 0; k < s.props.size(); ++k) s.props[k] = sum(s.dist[k]);
  make_props(s);
  for (; i < idx.size(); ++i) {
    for (std::size_t j = 0; j < s.dist.size(); ++j) s.dist[j][klass(i)] += s.props[j] * w[i];
  }
  s.subset_weights.assign(s.dist.size(), 0.0);
  for (std::size_t j = 0; j < s.dist.size(); ++j) s.subset_weights[j] += sum(s.dist[j]);
  s.value = gain(s.dist, entropy_over_columns(s.dist));
  return s;
}

// Weka's numericDistribution() for a numeric class.
AttributeSplit numeric_class_split(const Dataset& data, int att, const std::vector<int>& idx,
                                   const std::vector<double>& w) {
  const Attribute& attribute = data.attribute(att);
  AttributeSplit s;
  std::vector<double> sums, sum_squared, sum_of_weights;
  double total_sum = 0, total_sum_squared = 0, total_sum_of_weights = 0;
  std::size_t i = 0;
  auto target = [&](std::size_t k) { return data.class_value(idx[k]); };
  if (attribute.is_nominal()) {
    const std::size_t n = static_cast<std::size_t>(attribute.num_values());
    sums.assign(n, 0.0);
    sum_squared.assign(n, 0.0);
    sum_of_weights.assign(n, 0.0);
    for (i = 0; i < idx.size(); ++i) {
      const double v = data.value(idx[i], att);
      if (is_missing(v)) break;
      const int a = static_cast<int>(v);
      sums[a] += target(i) * w[i];
      sum_squared[a] += target(i) * target(i) * w[i];
      sum_of_weights[a] += w[i];
    }
    total_sum = sum(sums);
    total_sum_squared = sum(sum_squared);
    total_sum_of_weights = sum(sum_of_weights);
  } else {
    sums.assign(2, 0.0);
    sum_squared.assign(2, 0.0);
    sum_of_weights.assign(2, 0.0);
    std::vector<double> cur_sums(2, 0.0), cur_squared(2, 0.0), cur_weights(2, 0.0);
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (is_missing(data.value(idx[j], att))) break;
      cur_sums[1] += target(j) * w[j];
      cur_squared[1] += target(j) * target(j) * w[j];
      cur_weights[1] += w[j];
    }
    total_sum = cur_sums[1];
    total_sum_squared = cur_squared[1];
    total_sum_of_weights = cur_weights[1];
    sums[1] = cur_sums[1];
    sum_squared[1] = cur_squared[1];
    sum_of_weights[1] = cur_weights[1];
    double current_split = data.value(idx[0], att);
    double best = DBL_MAX;
    for (i = 0; i < idx.size(); ++i) {
      const double v = data.value(idx[i], att);
      if (is_missing(v)) break;
      if (v > current_split) {
        const double value = variance(cur_sums, cur_squared, cur_weights);
        if (value < best) {
          best = value;
          s.split_point = (v + current_split) / 2.0;
          if (s.split_point <= current_split) s.split_point = v;
          sums = cur_sums;
          sum_squared = cur_squared;
          sum_of_weights = cur_weights;
        }
      }
      current_split = v;
      const double class_value = target(i) * w[i];
      const double class_value_squared = target(i) * class_value;
      cur_sums[0] += class_value;
      cur_squared[0] += class_value_squared;
      cur_weights[0] += w[i];
      cur_sums[1] -= class_value;
      cur_squared[1] -= class_value_squared;
      cur_weights[1] -= w[i];
    }
  }
  s.props = sum_of_weights;
  make_props(s);
  for (; i < idx.size(); ++i) {
    for (std::size_t j = 0; j < sums.size(); ++j) {
      sums[j] += s.props[j] * target(i) * w[i];
      sum_squared[j] += s.props[j] * target(i) * target(i) * w[i];
      sum_of_weights[j] += s.props[j] * w[i];
    }
    total_sum += target(i) * w[i];
    total_sum_squared += target(i) * target(i) * w[i];
    total_sum_of_weights += w[i];
  }
  s.dist.assign(sums.size(), std::vector<double>(1, 0.0));
  for (std::size_t j = 0; j < sums.size(); ++j) {
    s.dist[j][0] =
        sum_of_weights[j] > 0 ? sums[j] / sum_of_weights[j] : total_sum / total_sum_of_weights;
  }
  const double prior = single_variance(total_sum, total_sum_squared, total_sum_of_weights);
  s.value = prior - variance(sums, sum_squared, sum_of_weights);
  s.subset_weights = sum_of_weights;
  return s;
}

// Weka's splitData: the per-attribute lists of each successor, order kept.
std::vector<RepLists> split_lists(const Dataset& data, const RepNode& node, const RepLists& in) {
  const int att = node.attribute;
  const bool nominal = data.attribute(att).is_nominal();
  const std::size_t subsets = nominal ? data.attribute(att).num_values() : 2;
  std::vector<RepLists> out(subsets);
  for (auto& o : out) {
    o.indices.resize(in.indices.size());
    o.weights.resize(in.weights.size());
  }
  for (int i = 0; i < data.num_attributes(); ++i) {
    if (i == data.class_index()) continue;
    const auto& idx = in.indices[i];
    const auto& w = in.weights[i];
    for (std::size_t j = 0; j < idx.size(); ++j) {
      const double v = data.value(idx[j], att);
      if (is_missing(v)) {
        for (std::size_t k = 0; k < subsets; ++k) {
          if (node.prop[k] > 0) {
            out[k].indices[i].push_back(idx[j]);
            out[k].weights[i].push_back(node.prop[k] * w[j]);
          }
        }
      } else {
        const std::size_t subset =
            nominal ? static_cast<std::size_t>(v) : (v < node.split_point ? 0 : 1);
        out[subset].indices[i].push_back(idx[j]);
        out[subset].weights[i].push_back(w[j]);
      }
    }
  }
  return out;
}

}  // namespace

RepLists make_rep_lists(const Dataset& train) {
  RepLists lists;
  const int n = static_cast<int>(train.num_rows());
  lists.indices.resize(train.num_attributes());
  lists.weights.resize(train.num_attributes());
  for (int j = 0; j < train.num_attributes(); ++j) {
    if (j == train.class_index()) continue;
    auto& idx = lists.indices[j];
    if (train.attribute(j).is_nominal()) {
      for (int i = 0; i < n; ++i) {
        if (!train.missing(i, j)) idx.push_back(i);
      }
      for (int i = 0; i < n; ++i) {
        if (train.missing(i, j)) idx.push_back(i);
      }
    } else {
      idx = weka_sort_indices(train.column(j));
    }
    lists.weights[j].resize(idx.size());
    for (std::size_t i = 0; i < idx.size(); ++i) lists.weights[j][i] = train.weight(idx[i]);
  }
  return lists;
}

void build_rep_node(const RepBuildContext& ctx, RepNode& node, RepLists lists, double total_weight,
                    const std::vector<double>& class_probs, int depth) {
  const Dataset& data = *ctx.data;
  const bool numeric = data.class_attribute().is_numeric();
  node.hold_out_dist.assign(numeric ? 2 : data.num_classes(), 0.0);
  const int help = data.class_index() == 0 ? 1 : 0;

  // No training instances: an empty leaf.
  if (lists.indices[help].empty()) {
    node.distribution.assign(numeric ? 2 : data.num_classes(), 0.0);
    node.class_probs.clear();
    return;
  }
  double prior_var = 0;
  if (numeric) {
    double s = 0, ss = 0, sw = 0;
    const auto& idx = lists.indices[help];
    const auto& w = lists.weights[help];
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const double cv = data.class_value(idx[i]);
      s += cv * w[i];
      ss += cv * cv * w[i];
      sw += w[i];
    }
    prior_var = single_variance(s, ss, sw);
  }

  // Leaf if too small, pure, low in variance or deep enough.
  node.class_probs = class_probs;
  auto finish = [&]() {
    if (!numeric) {
      node.distribution = node.class_probs;
      normalize(node.class_probs);
    } else {
      node.distribution = {prior_var, total_weight};
    }
  };
  if (total_weight < 2 * ctx.min_num ||
      (!numeric && eq(node.class_probs[max_index(node.class_probs)], sum(node.class_probs))) ||
      (numeric && (prior_var / total_weight) < ctx.min_variance) ||
      (ctx.max_depth >= 0 && depth >= ctx.max_depth)) {
    node.attribute = -1;
    finish();
    return;
  }

  // Evaluate every attribute (the class keeps value 0, as in Weka).
  std::vector<AttributeSplit> splits(data.num_attributes());
  std::vector<double> vals(data.num_attributes(), 0.0);
  for (int i = 0; i < data.num_attributes(); ++i) {
    if (i == data.class_index()) continue;
    splits[i] = numeric ? numeric_class_split(data, i, lists.indices[i], lists.weights[i])
                        : nominal_class_split(data, i, lists.indices[i], lists.weights[i]);
    vals[i] = splits[i].value;
  }
  node.attribute = max_index(vals);
  const AttributeSplit& best = splits[node.attribute];
  int count = 0;
  for (std::size_t i = 0; i < best.dist.size(); ++i) {
    if (best.subset_weights[i] >= ctx.min_num) ++count;
    if (count > 1) break;
  }
  if (gr(vals[node.attribute], 0) && count > 1) {
    node.split_point = best.split_point;
    node.prop = best.props;
    std::vector<RepLists> parts = split_lists(data, node, lists);
    lists = RepLists{};
    node.successors.resize(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      build_rep_node(ctx, node.successors[i], std::move(parts[i]), best.subset_weights[i],
                     best.dist[i], depth + 1);
    }
  } else {
    node.attribute = -1;
  }
  finish();
}

}  // namespace autoexp::learners::internal
