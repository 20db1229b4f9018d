// Growing, collapsing, pruning, evaluating and printing C4.5 trees the way Weka 3.6 does.
#include "learners/internal/c45_tree.h"

#include <cfloat>
#include <cmath>
#include <memory>

#include "learners/internal/task_pool.h"
#include "learners/internal/weka_text.h"

namespace autoexp::learners::internal {

int C45Node::num_leaves() const {
  if (is_leaf) return 1;
  int n = 0;
  for (const auto& c : children) n += c.num_leaves();
  return n;
}

int C45Node::num_nodes() const {
  int n = 1;
  if (!is_leaf) {
    for (const auto& c : children) n += c.num_nodes();
  }
  return n;
}

namespace {

SplitModel make_leaf_model(const Distribution& d) {
  SplitModel leaf;
  leaf.kind = SplitModel::Kind::kLeaf;
  leaf.num_subsets = 1;
  leaf.distribution = Distribution::merged(d);
  return leaf;
}

void make_leaf(C45Node& node) {
  node.children.clear();
  node.is_leaf = true;
  node.model = make_leaf_model(node.model.distribution);
}

}  // namespace

namespace {

// Nodes with at least this many instances grow their children as separate tasks.
constexpr std::size_t kParallelTaskSize = 4000;

void grow_node(const C45Context& ctx, C45Node& node, SortedSet set, TaskPool& pool) {
  node.is_leaf = false;
  node.is_empty = false;
  node.children.clear();
  node.model = select_split(ctx, set);
  if (node.model.num_subsets > 1) {
    std::vector<SortedSet> parts = split_sorted(ctx, node.model, set);
    set = SortedSet{};
    node.children.resize(parts.size());  // never resized again: tasks hold references
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (pool.parallel() && parts[i].instances.size() >= kParallelTaskSize) {
        auto part = std::make_shared<SortedSet>(std::move(parts[i]));
        C45Node* child = &node.children[i];
        pool.submit(
            [&ctx, child, part](TaskPool& p) { grow_node(ctx, *child, std::move(*part), p); });
      } else {
        grow_node(ctx, node.children[i], std::move(parts[i]), pool);
      }
      parts[i] = SortedSet{};
    }
  } else {
    node.is_leaf = true;
    node.is_empty = eq(set.instances.sum_of_weights(), 0);
  }
}

}  // namespace

void grow_tree(const C45Context& ctx, C45Node& node, SortedSet set, int threads) {
  TaskPool pool(threads);
  auto root = std::make_shared<SortedSet>(std::move(set));
  pool.submit([&ctx, &node, root](TaskPool& p) { grow_node(ctx, node, std::move(*root), p); });
  pool.run();
}

void grow_tree_with_test(const C45Context& ctx, C45Node& node, SortedSet train,
                         const InstanceSet& test) {
  node.is_leaf = false;
  node.is_empty = false;
  node.children.clear();
  node.model = select_split(ctx, train);
  node.test = distribution_for(ctx, node.model, test);
  if (node.model.num_subsets > 1) {
    std::vector<SortedSet> parts = split_sorted(ctx, node.model, train);
    std::vector<InstanceSet> test_parts = split_instances(ctx, node.model, test);
    train = SortedSet{};
    node.children.resize(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      grow_tree_with_test(ctx, node.children[i], std::move(parts[i]), test_parts[i]);
      parts[i] = SortedSet{};
    }
  } else {
    node.is_leaf = true;
    node.is_empty = eq(train.instances.sum_of_weights(), 0);
  }
}

namespace {

double training_errors(const C45Node& node) {
  if (node.is_leaf) return node.model.distribution.num_incorrect();
  double errors = 0;
  for (const auto& c : node.children) errors = errors + training_errors(c);
  return errors;
}

}  // namespace

void collapse_tree(C45Node& node) {
  if (node.is_leaf) return;
  const double subtree = training_errors(node);
  const double tree = node.model.distribution.num_incorrect();
  if (subtree >= tree - 1e-3) {
    make_leaf(node);
  } else {
    for (auto& c : node.children) collapse_tree(c);
  }
}

double normal_inverse(double p) {
  // Acklam's rational approximation, refined by one Halley step on erfc.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double low = 0.02425;
  double x;
  if (p < low) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - low) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  for (int i = 0; i < 2; ++i) {
    const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
    x = x - u / (1 + x * u / 2);
  }
  return x;
}

double add_errors(double n, double e, float cf) {
  if (cf > 0.5f) return 0;
  if (e < 1) {
    const double base = n * (1 - std::pow(static_cast<double>(cf), 1 / n));
    if (e == 0) return base;
    return base + e * (add_errors(n, 1, cf) - base);
  }
  if (e + 0.5 >= n) return std::max(n - e, 0.0);
  const double z = normal_inverse(static_cast<double>(1 - cf));
  const double f = (e + 0.5) / n;
  const double r =
      (f + (z * z) / (2 * n) + z * std::sqrt((f / n) - (f * f / n) + (z * z / (4 * n * n)))) /
      (1 + (z * z) / n);
  return (r * n) - e;
}

namespace {

double errors_for_distribution(const Distribution& d, float cf) {
  if (eq(d.total(), 0)) return 0;
  return d.num_incorrect() + add_errors(d.total(), d.num_incorrect(), cf);
}

double estimated_errors(const C45Node& node, float cf) {
  if (node.is_leaf) return errors_for_distribution(node.model.distribution, cf);
  double errors = 0;
  for (const auto& c : node.children) errors = errors + estimated_errors(c, cf);
  return errors;
}

double estimated_errors_for_branch(const C45Context& ctx, const C45Node& node,
                                   const InstanceSet& data, float cf) {
  if (node.is_leaf) return errors_for_distribution(leaf_distribution(ctx, data), cf);
  SplitModel temporary = node.model;
  temporary.distribution = reset_distribution(ctx, node.model, data);
  const std::vector<InstanceSet> parts = split_instances(ctx, temporary, data);
  double errors = 0;
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    errors = errors + estimated_errors_for_branch(ctx, node.children[i], parts[i], cf);
  }
  return errors;
}

void new_distribution(const C45Context& ctx, C45Node& node, const InstanceSet& data) {
  node.model.distribution = reset_distribution(ctx, node.model, data);
  if (!node.is_leaf) {
    const std::vector<InstanceSet> parts = split_instances(ctx, node.model, data);
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      new_distribution(ctx, node.children[i], parts[i]);
    }
  } else if (!eq(data.sum_of_weights(), 0)) {
    node.is_empty = false;
  }
}

}  // namespace

void prune_tree(const C45Context& ctx, C45Node& node, const InstanceSet& data, float cf,
                bool raise) {
  if (node.is_leaf) return;
  {
    const std::vector<InstanceSet> parts = split_instances(ctx, node.model, data);
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      prune_tree(ctx, node.children[i], parts[i], cf, raise);
    }
  }
  const int largest = node.model.distribution.max_bag();
  const double errors_largest =
      raise ? estimated_errors_for_branch(ctx, node.children[largest], data, cf) : DBL_MAX;
  const double errors_leaf = errors_for_distribution(node.model.distribution, cf);
  const double errors_tree = estimated_errors(node, cf);
  if (sm_or_eq(errors_leaf, errors_tree + 0.1) && sm_or_eq(errors_leaf, errors_largest + 0.1)) {
    make_leaf(node);
    return;
  }
  if (sm_or_eq(errors_largest, errors_tree + 0.1)) {
    // Subtree raising: the largest branch replaces this node.
    C45Node branch = std::move(node.children[largest]);
    node.children = std::move(branch.children);
    node.model = std::move(branch.model);
    node.is_leaf = branch.is_leaf;
    new_distribution(ctx, node, data);
    prune_tree(ctx, node, data, cf, raise);
  }
}

namespace {

double errors_for_leaf(const C45Node& node) {
  return node.test.total() - node.test.per_class(node.model.distribution.max_class());
}

double errors_for_tree(const C45Node& node) {
  if (node.is_leaf) return errors_for_leaf(node);
  double errors = 0;
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    if (eq(node.model.distribution.per_bag(static_cast<int>(i)), 0)) {
      errors +=
          node.test.per_bag(static_cast<int>(i)) -
          node.test.per_class_per_bag(static_cast<int>(i), node.model.distribution.max_class());
    } else {
      errors += errors_for_tree(node.children[i]);
    }
  }
  return errors;
}

}  // namespace

void reduced_error_prune(C45Node& node) {
  if (node.is_leaf) return;
  for (auto& c : node.children) reduced_error_prune(c);
  if (sm_or_eq(errors_for_leaf(node), errors_for_tree(node))) make_leaf(node);
}

double class_probability(const C45Node& node, int klass, const double* values, bool laplace,
                         double weight) {
  const Distribution& d = node.model.distribution;
  if (node.is_leaf) return weight * (laplace ? d.laplace_prob(klass) : d.prob(klass));
  const int subset = node.model.which_subset(values[node.model.attribute]);
  if (subset == -1) {
    const std::vector<double> weights = node.model.missing_weights();
    double prob = 0;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      if (!node.children[i].is_empty) {
        prob += class_probability(node.children[i], klass, values, laplace, weights[i] * weight);
      }
    }
    return prob;
  }
  if (node.children[subset].is_empty) {
    return weight * (laplace ? d.laplace_prob(klass, subset) : d.prob(klass, subset));
  }
  return class_probability(node.children[subset], klass, values, laplace, weight);
}

namespace {

std::string dump_label(const SplitModel& model, int index, const Header& header) {
  const Distribution& d = model.distribution;
  std::string text = header.class_attribute().values[d.max_class(index)];
  text += " (";
  text += java_double_to_string(weka_round(d.per_bag(index), 2));
  if (gr(d.num_incorrect(index), 0)) {
    text += '/';
    text += java_double_to_string(weka_round(d.num_incorrect(index), 2));
  }
  text += ")";
  return text;
}

std::string right_side(const SplitModel& model, int index, const Header& header) {
  const Attribute& attr = header.attributes[model.attribute];
  switch (model.kind) {
    case SplitModel::Kind::kNominal:
      return " = " + attr.values[index];
    case SplitModel::Kind::kBinaryNominal:
      return (index == 0 ? " = " : " != ") + attr.values[static_cast<int>(model.split_point)];
    case SplitModel::Kind::kNumeric:
      return (index == 0 ? " <= " : " > ") + weka_double_to_string(model.split_point, 6);
    case SplitModel::Kind::kLeaf:
      break;
  }
  return "";
}

void dump_tree(const C45Node& node, int depth, const Header& header, bool binary,
               std::string& text) {
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    text += "\n";
    for (int j = 0; j < depth; ++j) text += "|   ";
    text += header.attributes[node.model.attribute].name;
    if (binary && node.model.kind == SplitModel::Kind::kNumeric) {
      // BinC45Split prints the threshold with Java's Double.toString.
      text += (i == 0 ? " <= " : " > ") + java_double_to_string(node.model.split_point);
    } else {
      text += right_side(node.model, static_cast<int>(i), header);
    }
    if (node.children[i].is_leaf) {
      text += ": " + dump_label(node.model, static_cast<int>(i), header);
    } else {
      dump_tree(node.children[i], depth + 1, header, binary, text);
    }
  }
}

}  // namespace

std::string render_tree(const C45Node& root, const Header& header, bool binary) {
  std::string text;
  if (root.is_leaf) {
    text += ": " + dump_label(root.model, 0, header);
  } else {
    dump_tree(root, 0, header, binary, text);
  }
  text += "\n\nNumber of Leaves  : \t" + std::to_string(root.num_leaves()) + "\n";
  text += "\nSize of the tree : \t" + std::to_string(root.num_nodes()) + "\n";
  return text;
}

}  // namespace autoexp::learners::internal
