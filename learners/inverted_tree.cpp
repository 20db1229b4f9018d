// Algorithm 5.7: inverting a J48 tree into outcome → parameter ranges.
#include "learners/inverted_tree.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "learners/internal/c45_tree.h"
#include "recorder/value.h"

namespace autoexp::learners {

namespace {

using internal::C45Node;
using internal::SplitModel;

std::string number_text(double v) { return recorder::format_double(v); }

// Narrows the path's condition on `attribute` by one branch of a split.
void narrow(std::map<std::string, RangeCondition>& path, const Header& header,
            const SplitModel& split, int subset) {
  const Attribute& a = header.attributes.at(split.attribute);
  RangeCondition& c = path[a.name];
  c.attribute = a.name;
  c.numeric = a.is_numeric();
  if (c.numeric) {
    if (subset == 0) {
      c.upper = std::min(c.upper, split.split_point);
    } else {
      c.lower = std::max(c.lower, split.split_point);
    }
    return;
  }
  if (c.labels.empty()) c.labels = a.values;  // first condition on it: all labels so far
  std::vector<std::string> keep;
  for (const auto& label : c.labels) {
    const int index = a.index_of(label);
    bool in = false;
    switch (split.kind) {
      case SplitModel::Kind::kNominal:
        in = index == subset;
        break;
      case SplitModel::Kind::kBinaryNominal:
        in = (index == static_cast<int>(split.split_point)) == (subset == 0);
        break;
      default:
        in = true;
    }
    if (in) keep.push_back(label);
  }
  c.labels = std::move(keep);
}

void collect(const C45Node& node, const Header& header, std::map<std::string, RangeCondition> path,
             std::vector<InvertedRule>& out) {
  if (node.is_leaf) {
    if (node.is_empty) return;  // no training weight reached it: nothing was learned there
    InvertedRule rule;
    for (auto& [name, c] : path) rule.conditions.push_back(std::move(c));
    const auto& d = node.model.distribution;
    rule.weight = d.total();
    const Attribute& klass = header.class_attribute();
    double best = -1;
    for (int k = 0; k < klass.num_values(); ++k) {
      const double p = d.total() > 0 ? d.per_class(k) / d.total() : 0.0;
      if (p > 0) rule.outcomes[klass.values[k]] = p;
      if (p > best) {
        best = p;
        rule.majority = klass.values[k];
      }
    }
    out.push_back(std::move(rule));
    return;
  }
  for (std::size_t s = 0; s < node.children.size(); ++s) {
    auto branch = path;
    narrow(branch, header, node.model, static_cast<int>(s));
    collect(node.children[s], header, std::move(branch), out);
  }
}

}  // namespace

bool RangeCondition::admits(const Feature& feature) const {
  if (numeric) {
    const auto* d = std::get_if<double>(&feature);
    return d && *d > lower && *d <= upper;
  }
  std::string label;
  if (const auto* s = std::get_if<std::string>(&feature)) {
    label = *s;
  } else if (const auto* d = std::get_if<double>(&feature)) {
    label = number_text(*d);
  } else {
    return false;
  }
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

std::string RangeCondition::text() const {
  if (numeric) {
    const bool lo = std::isfinite(lower), hi = std::isfinite(upper);
    if (lo && hi)
      return fmt::format("{} < {} <= {}", number_text(lower), attribute, number_text(upper));
    if (lo) return fmt::format("{} > {}", attribute, number_text(lower));
    if (hi) return fmt::format("{} <= {}", attribute, number_text(upper));
    return attribute + " any";
  }
  if (labels.size() == 1) return attribute + " = " + labels.front();
  std::string out = attribute + " in {";
  for (std::size_t i = 0; i < labels.size(); ++i) out += (i ? ", " : "") + labels[i];
  return out + "}";
}

const RangeCondition* InvertedRule::condition(const std::string& attribute) const {
  for (const auto& c : conditions) {
    if (c.attribute == attribute) return &c;
  }
  return nullptr;
}

InvertedTree InvertedTree::invert(const J48& tree, std::map<std::string, AttributeRange> ranges) {
  InvertedTree out;
  out.header_ = tree.header();
  out.ranges_ = std::move(ranges);
  collect(tree.root(), out.header_, {}, out.rules_);
  return out;
}

std::optional<InvertedTree> InvertedTree::of(const ExpectationModel& model,
                                             const std::string& task_type) {
  const TaskTypeModel* m = model.model(task_type);
  if (!m || !m->outcome) return std::nullopt;
  return invert(*m->outcome, m->ranges);
}

std::vector<const InvertedRule*> InvertedTree::rules_for(const std::string& outcome) const {
  std::vector<const InvertedRule*> out;
  for (const auto& r : rules_) {
    if (r.majority == outcome) out.push_back(&r);
  }
  return out;
}

std::string InvertedTree::to_text() const {
  std::string out = "Rule <- {}\n";
  const Attribute& klass = header_.class_attribute();
  bool first = true;
  for (const auto& outcome : klass.values) {
    const auto rules = rules_for(outcome);
    if (rules.empty()) continue;
    out += fmt::format("{}if Result = {} then\n", first ? "" : "else ", outcome);
    first = false;
    std::string rule;
    for (const InvertedRule* r : rules) {
      std::string conj;
      for (const auto& c : r->conditions) conj += (conj.empty() ? "" : " and ") + c.text();
      if (conj.empty()) conj = "always";
      rule += fmt::format("{}({})  [weight {}, P = {:.3f}]", rule.empty() ? "" : "\n    or ", conj,
                          number_text(r->weight), r->outcomes.at(outcome));
    }
    out += "  Rule <- " + rule + "\n";
  }
  if (!first) out += "end if\n";
  return out;
}

std::optional<ParameterValues> InvertedTree::draw(Rng& rng, const std::string& outcome,
                                                  const ParameterValues& fixed,
                                                  const std::vector<std::string>& choosable) const {
  const FeatureRow given = features_of(fixed);
  // The leaves predicting `outcome` that the fixed parameters can reach.
  std::vector<const InvertedRule*> fits;
  std::vector<double> weights;
  double total = 0;
  for (const InvertedRule* r : rules_for(outcome)) {
    bool ok = true;
    for (const auto& c : r->conditions) {
      if (std::find(choosable.begin(), choosable.end(), c.attribute) != choosable.end()) continue;
      auto it = given.find(c.attribute);
      if (it != given.end() && !c.admits(it->second)) ok = false;
    }
    if (!ok) continue;
    const double w = r->weight * r->outcomes.at(outcome);
    if (w <= 0) continue;
    fits.push_back(r);
    weights.push_back(w);
    total += w;
  }
  if (fits.empty()) return std::nullopt;
  // Choose a leaf ∝ weight, then the values inside its ranges.
  double u = rng.uniform01() * total;
  std::size_t pick = 0;
  while (pick + 1 < fits.size() && u >= weights[pick]) u -= weights[pick++];
  const InvertedRule& rule = *fits[pick];
  ParameterValues out;
  for (const auto& name : choosable) {
    const int index = header_.index_of(name);
    if (index < 0 || index == header_.class_index) continue;
    const Attribute& a = header_.attributes[index];
    const RangeCondition* c = rule.condition(name);
    if (a.is_numeric()) {
      constexpr double kInf = std::numeric_limits<double>::infinity();
      double lo = c ? c->lower : -kInf, hi = c ? c->upper : kInf;
      auto r = ranges_.find(name);
      if (r != ranges_.end()) {
        const double clipped_lo = std::max(lo, r->second.min);
        const double clipped_hi = std::min(hi, r->second.max);
        if (clipped_lo <= clipped_hi) {
          lo = clipped_lo;
          hi = clipped_hi;
        } else {  // the observed values lie outside: stay at the interval's known edge
          lo = hi = std::isfinite(lo) ? lo : hi;
        }
      }
      if (!std::isfinite(lo) || !std::isfinite(hi)) continue;
      out[name] = lo == hi ? lo : rng.uniform(lo, hi);
    } else {
      const std::vector<std::string>& labels = c ? c->labels : a.values;
      if (labels.empty()) continue;
      out[name] = labels[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(labels.size()) - 1))];
    }
  }
  return out;
}

}  // namespace autoexp::learners
