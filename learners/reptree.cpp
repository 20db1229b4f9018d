// REPTree: options, training with Weka's shuffle and fold split, reduced-error pruning with
// backfitting, prediction, printing and JSON.
#include "learners/reptree.h"

#include <stdexcept>

#include <fmt/format.h>

#include "learners/internal/c45_distribution.h"
#include "learners/internal/json_fields.h"
#include "learners/internal/rep_node.h"
#include "learners/internal/weka_folds.h"
#include "learners/internal/weka_options.h"
#include "learners/internal/weka_text.h"

namespace autoexp::learners {

using internal::RepNode;

RepTreeOptions RepTreeOptions::from_weka_args(const std::vector<std::string>& args) {
  internal::WekaOptions o(args);
  RepTreeOptions r;
  const std::string m = o.take_option('M');
  if (!m.empty()) r.min_num = internal::WekaOptions::to_int(m, 'M');
  const std::string v = o.take_option('V');
  if (!v.empty()) r.min_variance_prop = internal::WekaOptions::to_double(v, 'V');
  const std::string n = o.take_option('N');
  if (!n.empty()) r.num_folds = internal::WekaOptions::to_int(n, 'N');
  const std::string s = o.take_option('S');
  if (!s.empty()) r.seed = internal::WekaOptions::to_int(s, 'S');
  r.no_pruning = o.take_flag('P');
  const std::string l = o.take_option('L');
  if (!l.empty()) r.max_depth = internal::WekaOptions::to_int(l, 'L');
  o.check_empty();
  if (r.num_folds < 2) throw std::invalid_argument("-N must be at least 2");
  return r;
}

std::vector<std::string> RepTreeOptions::to_weka_args() const {
  std::vector<std::string> out = {"-M", std::to_string(static_cast<int>(min_num)),
                                  "-V", internal::java_double_to_string(min_variance_prop),
                                  "-N", std::to_string(num_folds),
                                  "-S", std::to_string(seed),
                                  "-L", std::to_string(max_depth)};
  if (no_pruning) out.push_back("-P");
  return out;
}

RepTree RepTree::train(const Dataset& input, const RepTreeOptions& options) {
  const Dataset data = input.without_missing_class();
  // Weka refuses an empty training set too ("Not enough training instances").
  if (data.num_rows() == 0) {
    throw std::invalid_argument(
        fmt::format("REPTree needs at least one training row with a known class; '{}' has none",
                    input.header().relation));
  }
  RepTree model;
  model.header_ = data.header();
  model.options_ = options;
  const bool numeric = data.class_attribute().is_numeric();

  // Only the class: ZeroR (Laplace counts for a nominal class, the mean for a numeric one).
  if (data.num_attributes() == 1) {
    if (numeric) {
      double sum = 0, weights = 0;
      for (std::size_t r = 0; r < data.num_rows(); ++r) {
        sum += data.class_value(r) * data.weight(r);
        weights += data.weight(r);
      }
      model.zero_r_ = {weights > 0 ? sum / weights : 0.0};
    } else {
      model.zero_r_.assign(data.num_classes(), 1.0);
      for (std::size_t r = 0; r < data.num_rows(); ++r) {
        model.zero_r_[static_cast<int>(data.class_value(r))] += data.weight(r);
      }
      double total = 0;
      for (double c : model.zero_r_) total += c;
      for (double& c : model.zero_r_) c /= total;
    }
    return model;
  }

  // Weka's shuffle, stratification and growing/pruning split.
  internal::JavaRandom random(options.seed);
  std::vector<std::uint32_t> rows(data.num_rows());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<std::uint32_t>(r);
  internal::weka_randomize(rows, random);
  if (!numeric) {
    std::vector<int> klass(data.num_rows());
    for (std::size_t r = 0; r < data.num_rows(); ++r)
      klass[r] = static_cast<int>(data.class_value(r));
    internal::weka_stratify(rows, klass, options.num_folds);
  }
  std::vector<std::uint32_t> grow_rows = rows;
  std::vector<std::uint32_t> prune_rows;
  if (!options.no_pruning) {
    grow_rows = internal::weka_train_fold(rows, options.num_folds, 0);
    internal::weka_randomize(grow_rows, random);
    prune_rows = internal::weka_test_fold(rows, options.num_folds, 0);
  }
  const Dataset train = data.subset(std::vector<std::size_t>(grow_rows.begin(), grow_rows.end()));

  // Initial class counts (or sum of targets).
  std::vector<double> class_probs(train.num_classes(), 0.0);
  double total_weight = 0, total_sum_squared = 0;
  for (std::size_t r = 0; r < train.num_rows(); ++r) {
    const double w = train.weight(r);
    if (!numeric) {
      class_probs[static_cast<int>(train.class_value(r))] += w;
    } else {
      class_probs[0] += train.class_value(r) * w;
      total_sum_squared += train.class_value(r) * train.class_value(r) * w;
    }
    total_weight += w;
  }
  double train_variance = 0;
  if (numeric) {
    train_variance =
        (total_sum_squared - (class_probs[0] * class_probs[0]) / total_weight) / total_weight;
    class_probs[0] /= total_weight;
  }
  internal::RepBuildContext context;
  context.data = &train;
  context.min_num = options.min_num;
  context.min_variance = options.min_variance_prop * train_variance;
  context.max_depth = options.max_depth;
  auto root = std::make_shared<RepNode>();
  internal::build_rep_node(context, *root, internal::make_rep_lists(train), total_weight,
                           class_probs, 0);

  // Reduced-error pruning on the held-out fold, then backfitting.
  if (!options.no_pruning) {
    for (std::uint32_t r : prune_rows) {
      internal::insert_hold_out(*root, data.header(), data.row(r), data.weight(r), root.get());
    }
    internal::reduced_error_prune(*root);
    internal::backfit_hold_out(*root, data.header());
  }
  model.root_ = std::move(root);
  return model;
}

std::vector<double> RepTree::distribution(std::span<const double> values) const {
  if (static_cast<int>(values.size()) != header_.num_attributes()) {
    throw std::invalid_argument("REPTree: instance has the wrong number of values");
  }
  if (!root_) return zero_r_;
  return internal::rep_distribution(*root_, header_, values.data());
}

double RepTree::predict(std::span<const double> values) const {
  const std::vector<double> dist = distribution(values);
  if (dist.empty()) return kMissing;
  if (header_.class_attribute().is_numeric()) return dist[0];
  double max = 0;
  int index = 0;
  for (std::size_t i = 0; i < dist.size(); ++i) {
    if (dist[i] > max) {
      index = static_cast<int>(i);
      max = dist[i];
    }
  }
  return max > 0 ? index : kMissing;
}

std::string RepTree::to_string() const {
  if (!root_) {
    const Attribute& c = header_.class_attribute();
    std::string value;
    if (c.is_numeric()) {
      value = internal::java_double_to_string(zero_r_.at(0));
    } else {
      std::size_t best = 0;
      for (std::size_t i = 1; i < zero_r_.size(); ++i) {
        if (zero_r_[i] > zero_r_[best]) best = i;
      }
      value = c.values[best];
    }
    return "No attributes other than class. Using ZeroR.\n\nZeroR predicts class value: " + value;
  }
  return "\nREPTree\n============\n" + internal::rep_to_string(*root_, header_, 0, nullptr) +
         "\n\nSize of the tree : " + std::to_string(num_nodes());
}

int RepTree::num_nodes() const { return root_ ? root_->num_nodes() : 1; }

namespace {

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

nlohmann::json node_json(const RepNode& node, const Header& header) {
  nlohmann::json j;
  if (node.attribute >= 0) {
    j["attribute"] = header.attributes[node.attribute].name;
    j["split_point"] = internal::number_json(node.split_point);
    j["prop"] = doubles_json(node.prop);
    nlohmann::json children = nlohmann::json::array();
    for (const auto& s : node.successors) children.push_back(node_json(s, header));
    j["children"] = children;
  }
  j["class_probs"] = doubles_json(node.class_probs);
  j["distribution"] = doubles_json(node.distribution);
  j["hold_out_dist"] = doubles_json(node.hold_out_dist);
  j["hold_out_error"] = internal::number_json(node.hold_out_error);
  return j;
}

void node_from(const nlohmann::json& j, const Header& header, const std::string& path,
               RepNode& node) {
  if (!j.is_object()) throw std::invalid_argument("field '" + path + "': expected an object");
  node.class_probs = doubles_from(internal::field(j, "class_probs", path), path + ".class_probs");
  node.distribution =
      doubles_from(internal::field(j, "distribution", path), path + ".distribution");
  node.hold_out_dist =
      doubles_from(internal::field(j, "hold_out_dist", path), path + ".hold_out_dist");
  node.hold_out_error = internal::number_field(j, "hold_out_error", path);
  const std::size_t classes = header.class_attribute().is_numeric() ? 1 : header.num_classes();
  if (!node.class_probs.empty() && node.class_probs.size() != classes) {
    throw std::invalid_argument("field '" + path + ".class_probs': wrong length");
  }
  if (j.contains("attribute")) {
    const std::string name = internal::string_field(j, "attribute", path);
    node.attribute = header.index_of(name);
    if (node.attribute < 0 || node.attribute == header.class_index) {
      throw std::invalid_argument(
          fmt::format("field '{}.attribute': '{}' is not an attribute of the header", path, name));
    }
    node.split_point = internal::number_field(j, "split_point", path);
    node.prop = doubles_from(internal::field(j, "prop", path), path + ".prop");
    const auto& children = internal::array_field(j, "children", path);
    const Attribute& attr = header.attributes[node.attribute];
    const std::size_t expected = attr.is_nominal() ? attr.num_values() : 2;
    if (children.size() != expected || node.prop.size() != expected) {
      throw std::invalid_argument(
          fmt::format("field '{}.children': expected {} children and proportions", path, expected));
    }
    node.successors.resize(children.size());
    for (std::size_t i = 0; i < children.size(); ++i) {
      node_from(children[i], header, fmt::format("{}.children[{}]", path, i), node.successors[i]);
    }
  }
}

}  // namespace

nlohmann::json RepTree::to_json() const {
  nlohmann::json j = {{"header", internal::header_to_json(header_)},
                      {"options", options_.to_weka_args()}};
  if (root_) {
    j["tree"] = node_json(*root_, header_);
  } else {
    j["zero_r"] = doubles_json(zero_r_);
  }
  return j;
}

RepTree RepTree::from_json(const nlohmann::json& j) {
  RepTree model;
  model.header_ = internal::header_from_json(internal::field(j, "header", "model"), "model.header");
  const auto& options = internal::array_field(j, "options", "model");
  std::vector<std::string> args;
  for (const auto& o : options) {
    if (!o.is_string()) throw std::invalid_argument("field 'model.options': expected strings");
    args.push_back(o.get<std::string>());
  }
  model.options_ = RepTreeOptions::from_weka_args(args);
  if (j.contains("zero_r")) {
    model.zero_r_ = doubles_from(j["zero_r"], "model.zero_r");
    return model;
  }
  auto root = std::make_shared<RepNode>();
  node_from(internal::field(j, "tree", "model"), model.header_, "model.tree", *root);
  model.root_ = std::move(root);
  return model;
}

}  // namespace autoexp::learners
