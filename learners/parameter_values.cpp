// Features of parameter values and data sets over them.
#include "learners/parameter_values.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace autoexp::learners {

namespace {

// Adds one parameter's features.
void add_features(FeatureRow& row, const std::string& name, const recorder::Value& value) {
  if (const auto* d = std::get_if<double>(&value)) {
    row[name] = *d;
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    row[name] = *s;
  } else if (const auto* b = std::get_if<bool>(&value)) {
    row[name] = std::string(*b ? "true" : "false");
  } else if (const auto* p = std::get_if<recorder::Pose>(&value)) {
    row[name + ".x"] = p->x;
    row[name + ".y"] = p->y;
    row[name + ".z"] = p->z;
    row[name + ".yaw"] =
        std::atan2(2 * (p->qw * p->qz + p->qx * p->qy), 1 - 2 * (p->qy * p->qy + p->qz * p->qz));
  }
}

}  // namespace

FeatureRow features_of(const ParameterValues& values) {
  FeatureRow row;
  for (const auto& [name, value] : values) add_features(row, name, value);
  return row;
}

FeatureRow features_of(const recorder::TaskInstance& instance) {
  FeatureRow row;
  for (const auto& p : recorder::active_parameters(instance)) add_features(row, p.name, p.value);
  return row;
}

nlohmann::json feature_json(const Feature& feature) {
  if (const auto* d = std::get_if<double>(&feature)) {
    if (!std::isfinite(*d)) return nullptr;
    return *d;
  }
  if (const auto* s = std::get_if<std::string>(&feature)) return *s;
  return nullptr;
}

Feature feature_from_json(const nlohmann::json& j, const std::string& path) {
  if (j.is_null()) return std::monostate{};
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) return j.get<std::string>();
  throw std::invalid_argument(path + ": expected null, a number or a string");
}

Dataset feature_dataset(const std::string& relation, const std::vector<FeatureRow>& rows,
                        const std::string& class_name, const std::vector<Feature>& class_values) {
  if (rows.size() != class_values.size()) {
    throw std::logic_error("feature_dataset: one class value per row expected");
  }
  // Which names hold labels anywhere: those columns are nominal throughout.
  std::set<std::string> labelled;
  for (const auto& row : rows) {
    for (const auto& [name, f] : row) {
      if (std::holds_alternative<std::string>(f)) labelled.insert(name);
    }
  }
  std::vector<NamedRow> named;
  named.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    NamedRow out;
    for (const auto& [name, f] : rows[r]) {
      if (std::holds_alternative<std::monostate>(f)) continue;
      const std::string key = name == class_name ? "param:" + name : name;
      if (const auto* d = std::get_if<double>(&f); d && labelled.count(name)) {
        out[key] = recorder::format_double(*d);
      } else {
        out[key] = f;
      }
    }
    if (!std::holds_alternative<std::monostate>(class_values[r])) out[class_name] = class_values[r];
    named.push_back(std::move(out));
  }
  NamedRowsOptions options;
  options.relation = relation;
  options.class_attribute = class_name;
  return dataset_from_named_rows(named, options);
}

std::vector<double> header_values(const Header& header, const FeatureRow& features) {
  std::vector<double> values(header.attributes.size(), kMissing);
  for (int a = 0; a < header.num_attributes(); ++a) {
    if (a == header.class_index) continue;
    const Attribute& attr = header.attributes[a];
    std::string name = attr.name;
    if (name.rfind("param:", 0) == 0 && header.class_attribute().name == name.substr(6)) {
      name = name.substr(6);
    }
    auto it = features.find(name);
    if (it == features.end()) continue;
    if (attr.is_numeric()) {
      if (const auto* d = std::get_if<double>(&it->second)) values[a] = *d;
    } else {
      std::string label;
      if (const auto* s = std::get_if<std::string>(&it->second)) {
        label = *s;
      } else if (const auto* d = std::get_if<double>(&it->second)) {
        label = recorder::format_double(*d);
      } else {
        continue;
      }
      const int index = attr.index_of(label);
      if (index >= 0) values[a] = index;
    }
  }
  return values;
}

}  // namespace autoexp::learners
