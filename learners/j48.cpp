// J48: options, training (grow, collapse, prune), prediction, printing and JSON.
#include "learners/j48.h"

#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

#include "learners/internal/c45_tree.h"
#include "learners/internal/json_fields.h"
#include "learners/internal/weka_folds.h"
#include "learners/internal/weka_options.h"
#include "learners/internal/weka_text.h"

namespace autoexp::learners {

using internal::C45Node;

J48Options J48Options::from_weka_args(const std::vector<std::string>& args) {
  internal::WekaOptions o(args);
  J48Options r;
  const std::string min_num = o.take_option('M');
  if (!min_num.empty()) r.min_objects = internal::WekaOptions::to_int(min_num, 'M');
  r.binary_splits = o.take_flag('B');
  r.laplace = o.take_flag('A');
  r.unpruned = o.take_flag('U');
  r.subtree_raising = !o.take_flag('S');
  r.no_cleanup = o.take_flag('L');
  if (r.unpruned && !r.subtree_raising) {
    throw std::invalid_argument("Subtree raising doesn't need to be unset for unpruned tree!");
  }
  r.reduced_error_pruning = o.take_flag('R');
  if (r.unpruned && r.reduced_error_pruning) {
    throw std::invalid_argument(
        "Unpruned tree and reduced error pruning can't be selected simultaneously!");
  }
  const std::string confidence = o.take_option('C');
  if (!confidence.empty()) {
    if (r.reduced_error_pruning) {
      throw std::invalid_argument(
          "Setting the confidence doesn't make sense for reduced error pruning.");
    }
    if (r.unpruned) {
      throw std::invalid_argument("Doesn't make sense to change confidence for unpruned tree!");
    }
    r.confidence = static_cast<float>(internal::WekaOptions::to_double(confidence, 'C'));
    if (r.confidence <= 0 || r.confidence >= 1) {
      throw std::invalid_argument("Confidence has to be greater than zero and smaller than one!");
    }
  }
  const std::string folds = o.take_option('N');
  if (!folds.empty()) {
    if (!r.reduced_error_pruning) {
      throw std::invalid_argument(
          "Setting the number of folds doesn't make sense if reduced error pruning is not "
          "selected.");
    }
    r.num_folds = internal::WekaOptions::to_int(folds, 'N');
  }
  const std::string seed = o.take_option('Q');
  if (!seed.empty()) r.seed = internal::WekaOptions::to_int(seed, 'Q');
  o.check_empty();
  if (r.min_objects < 1) throw std::invalid_argument("-M must be at least 1");
  if (r.reduced_error_pruning && r.num_folds < 2) {
    throw std::invalid_argument("-N must be at least 2");
  }
  return r;
}

std::vector<std::string> J48Options::to_weka_args() const {
  std::vector<std::string> out;
  if (no_cleanup) out.push_back("-L");
  if (unpruned) {
    out.push_back("-U");
  } else {
    if (!subtree_raising) out.push_back("-S");
    if (reduced_error_pruning) {
      out.insert(out.end(), {"-R", "-N", std::to_string(num_folds), "-Q", std::to_string(seed)});
    } else {
      char buffer[32];
      auto end = std::to_chars(buffer, buffer + sizeof buffer, confidence).ptr;
      out.insert(out.end(), {"-C", std::string(buffer, end)});
    }
  }
  if (binary_splits) out.push_back("-B");
  out.insert(out.end(), {"-M", std::to_string(min_objects)});
  if (laplace) out.push_back("-A");
  return out;
}

J48 J48::train(const Dataset& data, const J48Options& options) {
  if (!data.class_attribute().is_nominal()) {
    throw std::invalid_argument(
        fmt::format("J48 needs a nominal class; '{}' is numeric", data.class_attribute().name));
  }
  internal::C45Context context(data, options.min_objects, options.binary_splits);
  std::vector<std::uint32_t> rows;
  rows.reserve(data.num_rows());
  for (std::size_t r = 0; r < data.num_rows(); ++r) {
    if (context.klass[r] >= 0) rows.push_back(static_cast<std::uint32_t>(r));
  }
  auto root = std::make_shared<C45Node>();
  if (!options.reduced_error_pruning) {
    grow_tree(context, *root, make_sorted_set(context, rows), options.threads);
    collapse_tree(*root);
    if (!options.unpruned) {
      internal::InstanceSet all;
      all.rows = rows;
      all.weights.resize(rows.size());
      for (std::size_t i = 0; i < rows.size(); ++i) all.weights[i] = data.weight(rows[i]);
      prune_tree(context, *root, all, options.confidence, options.subtree_raising);
    }
  } else {
    // Weka's PruneableClassifierTree: stratify, grow on all folds but the last, prune on it.
    internal::JavaRandom random(options.seed);
    internal::weka_stratify(rows, context.klass, options.num_folds);
    std::vector<std::uint32_t> grow =
        internal::weka_train_fold(rows, options.num_folds, options.num_folds - 1);
    internal::weka_randomize(grow, random);
    const std::vector<std::uint32_t> held_out =
        internal::weka_test_fold(rows, options.num_folds, options.num_folds - 1);
    internal::InstanceSet test;
    for (std::uint32_t r : held_out) test.add(r, data.weight(r));
    grow_tree_with_test(context, *root, make_sorted_set(context, grow), test);
    reduced_error_prune(*root);
  }
  J48 model;
  model.header_ = data.header();
  model.options_ = options;
  model.root_ = std::move(root);
  return model;
}

std::vector<double> J48::distribution(std::span<const double> values) const {
  if (static_cast<int>(values.size()) != header_.num_attributes()) {
    throw std::invalid_argument("J48: instance has the wrong number of values");
  }
  std::vector<double> probs(header_.num_classes());
  for (int c = 0; c < header_.num_classes(); ++c) {
    probs[c] = internal::class_probability(*root_, c, values.data(), options_.laplace);
  }
  return probs;
}

int J48::classify(std::span<const double> values) const {
  if (static_cast<int>(values.size()) != header_.num_attributes()) {
    throw std::invalid_argument("J48: instance has the wrong number of values");
  }
  double max_prob = -1;
  int best = 0;
  for (int c = 0; c < header_.num_classes(); ++c) {
    const double p = internal::class_probability(*root_, c, values.data(), false);
    if (internal::gr(p, max_prob)) {
      best = c;
      max_prob = p;
    }
  }
  return best;
}

std::string J48::to_string() const {
  const std::string title = options_.unpruned ? "J48 unpruned tree\n------------------\n"
                                              : "J48 pruned tree\n------------------\n";
  return title + internal::render_tree(*root_, header_, options_.binary_splits);
}

int J48::num_leaves() const { return root_->num_leaves(); }
int J48::num_nodes() const { return root_->num_nodes(); }

namespace {

const char* kind_name(internal::SplitModel::Kind kind) {
  switch (kind) {
    case internal::SplitModel::Kind::kLeaf:
      return "leaf";
    case internal::SplitModel::Kind::kNominal:
      return "nominal";
    case internal::SplitModel::Kind::kNumeric:
      return "numeric";
    case internal::SplitModel::Kind::kBinaryNominal:
      return "binary-nominal";
  }
  return "leaf";
}

nlohmann::json doubles_json(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(internal::number_json(x));
  return out;
}

std::vector<double> doubles_from(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) throw std::invalid_argument("field '" + path + "': expected an array");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    out.push_back(internal::number_value(j[i], fmt::format("{}[{}]", path, i)));
  }
  return out;
}

nlohmann::json distribution_json(const internal::Distribution& d) {
  return {{"bags", d.num_bags()},
          {"counts", doubles_json(d.raw())},
          {"bag_totals", doubles_json(d.raw_per_bag())},
          {"class_totals", doubles_json(d.raw_per_class())},
          {"total", internal::number_json(d.total())}};
}

internal::Distribution distribution_from(const nlohmann::json& j, int classes,
                                         const std::string& path) {
  const int bags = static_cast<int>(internal::integer_field(j, "bags", path));
  try {
    return internal::Distribution::from_parts(
        bags, classes, doubles_from(internal::field(j, "counts", path), path + ".counts"),
        doubles_from(internal::field(j, "bag_totals", path), path + ".bag_totals"),
        doubles_from(internal::field(j, "class_totals", path), path + ".class_totals"),
        internal::number_field(j, "total", path));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("field '{}': {}", path, e.what()));
  }
}

nlohmann::json node_json(const C45Node& node, const Header& header) {
  nlohmann::json j;
  j["split"] = kind_name(node.model.kind);
  if (node.model.kind != internal::SplitModel::Kind::kLeaf) {
    j["attribute"] = header.attributes[node.model.attribute].name;
    j["split_point"] = internal::number_json(node.model.split_point);
  }
  j["leaf"] = node.is_leaf;
  j["empty"] = node.is_empty;
  j["distribution"] = distribution_json(node.model.distribution);
  if (!node.is_leaf) {
    nlohmann::json children = nlohmann::json::array();
    for (const auto& c : node.children) children.push_back(node_json(c, header));
    j["children"] = children;
  }
  return j;
}

void node_from(const nlohmann::json& j, const Header& header, const std::string& path,
               C45Node& node) {
  using Kind = internal::SplitModel::Kind;
  const std::string kind = internal::string_field(j, "split", path);
  if (kind == "leaf") {
    node.model.kind = Kind::kLeaf;
  } else if (kind == "nominal") {
    node.model.kind = Kind::kNominal;
  } else if (kind == "numeric") {
    node.model.kind = Kind::kNumeric;
  } else if (kind == "binary-nominal") {
    node.model.kind = Kind::kBinaryNominal;
  } else {
    throw std::invalid_argument(
        fmt::format("field '{}.split': expected leaf, nominal, numeric or binary-nominal", path));
  }
  node.is_leaf = internal::bool_field(j, "leaf", path);
  node.is_empty = internal::bool_field(j, "empty", path);
  node.model.distribution = distribution_from(internal::field(j, "distribution", path),
                                              header.num_classes(), path + ".distribution");
  node.model.num_subsets = node.model.distribution.num_bags();
  if (node.model.kind != Kind::kLeaf) {
    const std::string name = internal::string_field(j, "attribute", path);
    node.model.attribute = header.index_of(name);
    if (node.model.attribute < 0 || node.model.attribute == header.class_index) {
      throw std::invalid_argument(
          fmt::format("field '{}.attribute': '{}' is not an attribute of the header", path, name));
    }
    const Attribute& attr = header.attributes[node.model.attribute];
    if (attr.is_numeric() != (node.model.kind == Kind::kNumeric)) {
      throw std::invalid_argument(
          fmt::format("field '{}.split': does not fit the type of attribute '{}'", path, name));
    }
    if (node.model.kind == Kind::kNominal && node.model.num_subsets != attr.num_values()) {
      throw std::invalid_argument(
          fmt::format("field '{}.distribution': expected one bag per label of '{}'", path, name));
    }
    node.model.split_point = internal::number_field(j, "split_point", path);
  }
  if (!node.is_leaf) {
    if (node.model.kind == Kind::kLeaf) {
      throw std::invalid_argument(fmt::format("field '{}': an inner node needs a split", path));
    }
    const auto& children = internal::array_field(j, "children", path);
    if (static_cast<int>(children.size()) != node.model.num_subsets) {
      throw std::invalid_argument(
          fmt::format("field '{}.children': expected {} children", path, node.model.num_subsets));
    }
    node.children.resize(children.size());
    for (std::size_t i = 0; i < children.size(); ++i) {
      node_from(children[i], header, fmt::format("{}.children[{}]", path, i), node.children[i]);
    }
  }
}

}  // namespace

nlohmann::json J48::to_json() const {
  return {{"header", internal::header_to_json(header_)},
          {"options", options_.to_weka_args()},
          {"tree", node_json(*root_, header_)}};
}

J48 J48::from_json(const nlohmann::json& j) {
  J48 model;
  model.header_ = internal::header_from_json(internal::field(j, "header", "model"), "model.header");
  if (!model.header_.class_attribute().is_nominal()) {
    throw std::invalid_argument("field 'model.header.class': a J48 model needs a nominal class");
  }
  const auto& options = internal::array_field(j, "options", "model");
  std::vector<std::string> args;
  for (const auto& o : options) {
    if (!o.is_string()) throw std::invalid_argument("field 'model.options': expected strings");
    args.push_back(o.get<std::string>());
  }
  model.options_ = J48Options::from_weka_args(args);
  auto root = std::make_shared<C45Node>();
  node_from(internal::field(j, "tree", "model"), model.header_, "model.tree", *root);
  model.root_ = std::move(root);
  return model;
}

}  // namespace autoexp::learners
