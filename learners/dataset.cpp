// Dataset storage and the conversion from rows of named values.
#include "learners/dataset.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "learners/internal/weka_text.h"

namespace autoexp::learners {

Attribute Attribute::numeric(std::string name) {
  Attribute a;
  a.name = std::move(name);
  a.type = Type::kNumeric;
  return a;
}

Attribute Attribute::nominal(std::string name, std::vector<std::string> labels) {
  std::set<std::string> seen;
  for (const auto& label : labels) {
    if (!seen.insert(label).second) {
      throw std::invalid_argument(
          fmt::format("attribute '{}': label '{}' is declared twice", name, label));
    }
  }
  Attribute a;
  a.name = std::move(name);
  a.type = Type::kNominal;
  a.values = std::move(labels);
  return a;
}

int Attribute::index_of(const std::string& label) const {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] == label) return static_cast<int>(i);
  }
  return -1;
}

int Header::num_classes() const {
  const Attribute& c = class_attribute();
  return c.is_nominal() ? c.num_values() : 1;
}

int Header::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < attributes.size(); ++i) {
    if (attributes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Dataset::Dataset(std::string relation, std::vector<Attribute> attributes, int class_index) {
  header_.relation = std::move(relation);
  header_.attributes = std::move(attributes);
  header_.class_index = class_index < 0 ? header_.num_attributes() - 1 : class_index;
  if (header_.class_index >= header_.num_attributes()) {
    throw std::out_of_range("class index beyond the attributes");
  }
  columns_.resize(header_.attributes.size());
}

Dataset::Dataset(Header header) : header_(std::move(header)) {
  columns_.resize(header_.attributes.size());
}

void Dataset::set_class_index(int index) {
  if (index < 0 || index >= num_attributes()) {
    throw std::out_of_range(fmt::format("class index {} out of range", index));
  }
  header_.class_index = index;
}

void Dataset::add_row(std::span<const double> values, double weight) {
  if (static_cast<int>(values.size()) != num_attributes()) {
    throw std::invalid_argument(fmt::format("row has {} values, the data set has {} attributes",
                                            values.size(), num_attributes()));
  }
  if (!(weight >= 0)) throw std::invalid_argument("instance weight must be >= 0");
  for (int a = 0; a < num_attributes(); ++a) {
    const double v = values[a];
    const Attribute& attr = header_.attributes[a];
    if (!is_missing(v) && attr.is_nominal() &&
        (v < 0 || v >= attr.num_values() || v != std::floor(v))) {
      throw std::invalid_argument(
          fmt::format("attribute '{}': {} is not a label index", attr.name, v));
    }
  }
  for (int a = 0; a < num_attributes(); ++a) columns_[a].push_back(values[a]);
  weights_.push_back(weight);
}

std::vector<double> Dataset::row(std::size_t r) const {
  std::vector<double> out(columns_.size());
  for (std::size_t a = 0; a < columns_.size(); ++a) out[a] = columns_[a][r];
  return out;
}

Dataset Dataset::subset(std::span<const std::size_t> rows) const {
  Dataset out(header_);
  for (std::size_t a = 0; a < columns_.size(); ++a) {
    out.columns_[a].reserve(rows.size());
    for (std::size_t r : rows) out.columns_[a].push_back(columns_[a].at(r));
  }
  out.weights_.reserve(rows.size());
  for (std::size_t r : rows) out.weights_.push_back(weights_.at(r));
  return out;
}

Dataset Dataset::without_missing_class() const {
  std::vector<std::size_t> keep;
  for (std::size_t r = 0; r < num_rows(); ++r) {
    if (!is_missing(class_value(r))) keep.push_back(r);
  }
  if (keep.size() == num_rows()) return *this;
  return subset(keep);
}

std::string Dataset::value_text(std::size_t r, int a) const {
  const double v = value(r, a);
  if (is_missing(v)) return "?";
  const Attribute& attr = attribute(a);
  if (attr.is_nominal()) return attr.values[static_cast<std::size_t>(v)];
  return internal::java_double_to_string(v);
}

double Dataset::sum_of_weights() const {
  double sum = 0;
  for (double w : weights_) sum += w;
  return sum;
}

namespace {

// What the rows say about one attribute: whether every value is a number, and the labels.
struct Observed {
  bool any_label = false;
  std::size_t first_number = SIZE_MAX, first_label = SIZE_MAX;
  std::set<std::string> labels;
};

}  // namespace

Dataset dataset_from_named_rows(const std::vector<NamedRow>& rows,
                                const NamedRowsOptions& options) {
  if (options.class_attribute.empty()) {
    throw std::invalid_argument("named rows: no class attribute given");
  }
  // Collect what each undeclared attribute holds.
  std::map<std::string, Observed> observed;
  std::set<std::string> declared_names;
  for (const auto& a : options.declared) declared_names.insert(a.name);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const auto& [name, cell] : rows[r]) {
      if (declared_names.count(name)) continue;
      Observed& o = observed[name];
      if (const auto* label = std::get_if<std::string>(&cell)) {
        o.any_label = true;
        o.first_label = std::min(o.first_label, r);
        o.labels.insert(*label);
      } else if (std::holds_alternative<double>(cell)) {
        o.first_number = std::min(o.first_number, r);
      }
    }
  }
  for (const auto& [name, o] : observed) {
    if (o.first_label != SIZE_MAX && o.first_number != SIZE_MAX) {
      throw std::invalid_argument(
          fmt::format("named rows: attribute '{}' has numbers (row {}) and labels (row {})", name,
                      o.first_number, o.first_label));
    }
  }
  if (!declared_names.count(options.class_attribute) && !observed.count(options.class_attribute)) {
    throw std::invalid_argument(
        fmt::format("named rows: class attribute '{}' appears in no row", options.class_attribute));
  }
  // Declared attributes first, then inferred ones in name order, the class last.
  std::vector<Attribute> attributes;
  std::optional<Attribute> class_attr;
  auto place = [&](Attribute a) {
    if (a.name == options.class_attribute) {
      class_attr = std::move(a);
    } else {
      attributes.push_back(std::move(a));
    }
  };
  for (const auto& a : options.declared) place(a);
  for (auto& [name, o] : observed) {
    if (o.any_label) {
      place(Attribute::nominal(name, std::vector<std::string>(o.labels.begin(), o.labels.end())));
    } else {
      place(Attribute::numeric(name));
    }
  }
  attributes.push_back(std::move(*class_attr));
  Dataset data(options.relation, attributes);

  // Convert each row.
  std::vector<double> values(attributes.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t a = 0; a < attributes.size(); ++a) {
      const Attribute& attr = attributes[a];
      auto it = rows[r].find(attr.name);
      values[a] = kMissing;
      if (it == rows[r].end() || std::holds_alternative<std::monostate>(it->second)) continue;
      if (const auto* number = std::get_if<double>(&it->second)) {
        if (attr.is_nominal()) {
          throw std::invalid_argument(
              fmt::format("named rows: row {}: attribute '{}' is nominal, got the number {}", r,
                          attr.name, *number));
        }
        values[a] = *number;
      } else {
        const auto& label = std::get<std::string>(it->second);
        if (attr.is_numeric()) {
          throw std::invalid_argument(
              fmt::format("named rows: row {}: attribute '{}' is numeric, got the label '{}'", r,
                          attr.name, label));
        }
        const int index = attr.index_of(label);
        if (index < 0) {
          throw std::invalid_argument(fmt::format(
              "named rows: row {}: '{}' is not a label of attribute '{}'", r, label, attr.name));
        }
        values[a] = index;
      }
    }
    data.add_row(values);
  }
  return data;
}

}  // namespace autoexp::learners
