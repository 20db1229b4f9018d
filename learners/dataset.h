// The tabular data the learners train on: a header (relation name, typed attributes, class
// attribute) and rows of values with instance weights, in the shape of Weka's Instances.
// Values are doubles: numeric values as-is, nominal values as the index of the label in the
// attribute's value list, missing values as NaN. A Dataset is built row by row (from ARFF, or
// from rows of named values such as the archive's task-instance view).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace autoexp::learners {

/// The marker for a missing value inside a Dataset.
inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// True if `value` is the missing-value marker.
inline bool is_missing(double value) { return std::isnan(value); }

/// An attribute (column): numeric, or nominal with an ordered list of labels.
struct Attribute {
  enum class Type { kNumeric, kNominal };

  std::string name;
  Type type = Type::kNumeric;
  /// The labels of a nominal attribute, in declaration order; empty for numeric ones.
  std::vector<std::string> values;

  /// A numeric attribute called `name`.
  static Attribute numeric(std::string name);
  /// A nominal attribute called `name` with the given labels (must be distinct).
  static Attribute nominal(std::string name, std::vector<std::string> labels);

  bool is_numeric() const { return type == Type::kNumeric; }
  bool is_nominal() const { return type == Type::kNominal; }
  /// Number of labels (0 for numeric attributes).
  int num_values() const { return static_cast<int>(values.size()); }
  /// The index of `label`, or -1 if it is not one of the labels.
  int index_of(const std::string& label) const;

  bool operator==(const Attribute&) const = default;
};

/// The structure of a data set without its rows: what a trained model needs to keep.
struct Header {
  std::string relation;
  std::vector<Attribute> attributes;
  /// Index of the class attribute in `attributes`.
  int class_index = -1;

  int num_attributes() const { return static_cast<int>(attributes.size()); }
  const Attribute& class_attribute() const { return attributes.at(class_index); }
  /// Number of class labels (1 for a numeric class, as in Weka).
  int num_classes() const;
  /// The index of the attribute called `name`, or -1.
  int index_of(const std::string& name) const;

  bool operator==(const Header&) const = default;
};

/// Rows of values over a Header, stored column by column, each row with a weight.
class Dataset {
 public:
  Dataset() = default;
  /// An empty data set with the given structure; the class is the last attribute unless
  /// `class_index` says otherwise (-1 = last).
  Dataset(std::string relation, std::vector<Attribute> attributes, int class_index = -1);
  explicit Dataset(Header header);

  const Header& header() const { return header_; }
  const std::string& relation() const { return header_.relation; }
  int num_attributes() const { return header_.num_attributes(); }
  std::size_t num_rows() const { return weights_.size(); }
  const Attribute& attribute(int index) const { return header_.attributes.at(index); }
  int class_index() const { return header_.class_index; }
  const Attribute& class_attribute() const { return header_.class_attribute(); }
  int num_classes() const { return header_.num_classes(); }
  /// Makes attribute `index` the class (throws std::out_of_range for a bad index).
  void set_class_index(int index);

  /// Appends a row: one value per attribute (NaN = missing; nominal values as label index,
  /// checked against the label count), with the given instance weight (>= 0).
  void add_row(std::span<const double> values, double weight = 1.0);

  double value(std::size_t row, int attribute) const { return columns_[attribute][row]; }
  bool missing(std::size_t row, int attribute) const { return is_missing(value(row, attribute)); }
  double weight(std::size_t row) const { return weights_[row]; }
  void set_weight(std::size_t row, double weight) { weights_[row] = weight; }
  /// All values of one attribute, row order.
  const std::vector<double>& column(int attribute) const { return columns_.at(attribute); }
  /// The class value of `row` (label index, or the number for a numeric class).
  double class_value(std::size_t row) const { return columns_[header_.class_index][row]; }
  /// The values of one row, in attribute order.
  std::vector<double> row(std::size_t row) const;

  /// A new data set with the same header holding the given rows, in the given order.
  Dataset subset(std::span<const std::size_t> rows) const;
  /// The same data without rows whose class is missing (Weka's deleteWithMissingClass).
  Dataset without_missing_class() const;
  /// The label of a value of a nominal attribute, or the number printed for a numeric one.
  std::string value_text(std::size_t row, int attribute) const;
  /// Sum of all instance weights.
  double sum_of_weights() const;

 private:
  Header header_;
  std::vector<std::vector<double>> columns_;
  std::vector<double> weights_;
};

/// One cell of a row given by name: missing, a number, or a label.
using Cell = std::variant<std::monostate, double, std::string>;
/// A row as attribute name → value; attributes absent from the map are missing.
using NamedRow = std::map<std::string, Cell>;

/// How to turn named rows into a Dataset.
struct NamedRowsOptions {
  std::string relation = "autoexp";
  /// The class attribute's name (required).
  std::string class_attribute;
  /// Declared attributes, in order; those not declared are inferred from the rows (numeric if
  /// every present value is a number, else nominal with labels sorted) and appended in
  /// name order. The class attribute is always placed last.
  std::vector<Attribute> declared;
};

/// Builds a Dataset from rows of named values (the shape of the archive's task-instance
/// view: one row per task instance, RTP columns, outcome class or duration). Throws
/// std::invalid_argument naming the row and attribute when a value does not fit its
/// attribute (a label for a numeric attribute, an undeclared label for a declared nominal).
Dataset dataset_from_named_rows(const std::vector<NamedRow>& rows, const NamedRowsOptions& options);

}  // namespace autoexp::learners
