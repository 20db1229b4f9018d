// The common face of the trained trees (J48, REPTree), so that evaluation, prediction
// printing and the command line treat them alike.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "learners/dataset.h"

namespace autoexp::learners {

/// A trained classifier or regressor over a fixed Header.
class Classifier {
 public:
  virtual ~Classifier() = default;
  /// The structure of the data it was trained on.
  virtual const Header& header() const = 0;
  /// Class probabilities (nominal class) or {prediction} (numeric class) for one instance
  /// (values in header order; the class value is ignored; NaN = missing).
  virtual std::vector<double> distribution(std::span<const double> values) const = 0;
  /// The predicted label index (nominal class) or value (numeric class); NaN if none.
  virtual double predict(std::span<const double> values) const = 0;
  /// The model printed in Weka's format.
  virtual std::string to_string() const = 0;
};

}  // namespace autoexp::learners
