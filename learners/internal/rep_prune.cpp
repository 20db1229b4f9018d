// REPTree after growing: hold-out insertion, reduced-error pruning, backfitting, prediction
// and Weka's text rendering.
#include <cmath>

#include "learners/internal/rep_node.h"
#include "learners/internal/weka_text.h"

namespace autoexp::learners::internal {

namespace {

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

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

const std::vector<double>& probs_or_parent(const RepNode& node, const RepNode* parent) {
  return node.class_probs.empty() && parent != nullptr ? parent->class_probs : node.class_probs;
}

}  // namespace

void insert_hold_out(RepNode& node, const Header& header, const std::vector<double>& values,
                     double weight, const RepNode* parent) {
  const double actual = values[header.class_index];
  if (header.class_attribute().is_nominal()) {
    node.hold_out_dist[static_cast<int>(actual)] += weight;
    const int predicted = max_index(probs_or_parent(node, parent));
    if (predicted != static_cast<int>(actual)) node.hold_out_error += weight;
  } else {
    node.hold_out_dist[0] += weight;
    node.hold_out_dist[1] += weight * actual;
    const double diff = probs_or_parent(node, parent)[0] - actual;
    node.hold_out_error += diff * diff * weight;
  }
  if (node.attribute == -1) return;
  const double v = values[node.attribute];
  if (is_missing(v)) {
    for (std::size_t i = 0; i < node.successors.size(); ++i) {
      if (node.prop[i] > 0)
        insert_hold_out(node.successors[i], header, values, weight * node.prop[i], &node);
    }
  } else if (header.attributes[node.attribute].is_nominal()) {
    insert_hold_out(node.successors[static_cast<int>(v)], header, values, weight, &node);
  } else {
    insert_hold_out(node.successors[v < node.split_point ? 0 : 1], header, values, weight, &node);
  }
}

double reduced_error_prune(RepNode& node) {
  if (node.attribute == -1) return node.hold_out_error;
  double error_tree = 0;
  for (auto& s : node.successors) error_tree += reduced_error_prune(s);
  if (error_tree >= node.hold_out_error) {
    node.attribute = -1;
    node.successors.clear();
    return node.hold_out_error;
  }
  return error_tree;
}

void backfit_hold_out(RepNode& node, const Header& header) {
  if (header.class_attribute().is_nominal()) {
    node.class_probs.assign(node.distribution.begin(),
                            node.distribution.begin() + header.num_classes());
    for (std::size_t i = 0; i < node.hold_out_dist.size(); ++i) {
      node.class_probs[i] += node.hold_out_dist[i];
    }
    const double total = sum(node.class_probs);
    if (total > 0) {
      for (double& p : node.class_probs) p /= total;
    } else {
      node.class_probs.clear();
    }
  } else {
    const double weights = node.distribution[1] + node.hold_out_dist[0];
    if (weights <= 0) return;
    if (node.class_probs.empty()) {
      node.class_probs.assign(1, 0.0);
    } else {
      node.class_probs[0] *= node.distribution[1];
    }
    node.class_probs[0] += node.hold_out_dist[1];
    node.class_probs[0] /= weights;
  }
  if (node.attribute != -1) {
    for (auto& s : node.successors) backfit_hold_out(s, header);
  }
}

std::vector<double> rep_distribution(const RepNode& node, const Header& header,
                                     const double* values) {
  std::vector<double> returned;
  bool have = false;
  if (node.attribute > -1) {
    const double v = values[node.attribute];
    if (is_missing(v)) {
      returned.assign(header.class_attribute().is_numeric() ? 1 : header.num_classes(), 0.0);
      have = true;
      for (std::size_t i = 0; i < node.successors.size(); ++i) {
        const std::vector<double> help = rep_distribution(node.successors[i], header, values);
        for (std::size_t j = 0; j < help.size(); ++j) returned[j] += node.prop[i] * help[j];
      }
    } else if (header.attributes[node.attribute].is_nominal()) {
      returned = rep_distribution(node.successors[static_cast<int>(v)], header, values);
      have = !returned.empty();
    } else {
      returned = rep_distribution(node.successors[v < node.split_point ? 0 : 1], header, values);
      have = !returned.empty();
    }
  }
  if (node.attribute == -1 || !have) return node.class_probs;
  return returned;
}

namespace {

std::string leaf_string(const RepNode& node, const Header& header, const RepNode* parent) {
  std::string text;
  if (header.class_attribute().is_numeric()) {
    const double mean = probs_or_parent(node, parent)[0];
    text += " : ";
    text += weka_double_to_string(mean, 2);
    double average = 0;
    if (node.distribution[1] > 0) average = node.distribution[0] / node.distribution[1];
    text += " (";
    text += weka_double_to_string(node.distribution[1], 2);
    text += '/';
    text += weka_double_to_string(average, 2);
    text += ")";
    average = 0;
    if (node.hold_out_dist[0] > 0) average = node.hold_out_error / node.hold_out_dist[0];
    text += " [";
    text += weka_double_to_string(node.hold_out_dist[0], 2);
    text += '/';
    text += weka_double_to_string(average, 2);
    text += "]";
    return text;
  }
  const int best = max_index(probs_or_parent(node, parent));
  const double total = sum(node.distribution);
  const double hold_out = sum(node.hold_out_dist);
  text += " : ";
  text += header.class_attribute().values[best];
  text += " (";
  text += weka_double_to_string(total, 2);
  text += '/';
  text += weka_double_to_string(total - node.distribution[best], 2);
  text += ") [";
  text += weka_double_to_string(hold_out, 2);
  text += '/';
  text += weka_double_to_string(hold_out - node.hold_out_dist[best], 2);
  text += "]";
  return text;
}

void indent(std::string& text, int level) {
  text += '\n';
  for (int j = 0; j < level; ++j) text += "|   ";
}

}  // namespace

std::string rep_to_string(const RepNode& node, const Header& header, int level,
                          const RepNode* parent) {
  if (node.attribute == -1) return leaf_string(node, header, parent);
  std::string text;
  const Attribute& attr = header.attributes[node.attribute];
  if (attr.is_nominal()) {
    for (std::size_t i = 0; i < node.successors.size(); ++i) {
      indent(text, level);
      text += attr.name;
      text += " = ";
      text += attr.values[i];
      text += rep_to_string(node.successors[i], header, level + 1, &node);
    }
  } else {
    indent(text, level);
    text += attr.name;
    text += " < ";
    text += weka_double_to_string(node.split_point, 2);
    text += rep_to_string(node.successors[0], header, level + 1, &node);
    indent(text, level);
    text += attr.name;
    text += " >= ";
    text += weka_double_to_string(node.split_point, 2);
    text += rep_to_string(node.successors[1], header, level + 1, &node);
  }
  return text;
}

}  // namespace autoexp::learners::internal
