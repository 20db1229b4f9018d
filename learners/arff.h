// Reading and writing Weka's ARFF text format: comments (%), quoted names and labels with
// blanks and escaped quotes, {…} nominal lists, '?' for missing values, numeric / real /
// integer / nominal attributes, dense and sparse data rows and {weight} instance weights.
// String, date and relational attributes are rejected with a clear message.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "learners/dataset.h"

namespace autoexp::learners {

/// A malformed ARFF input; what() reads "FILE:LINE:COLUMN: message".
class ArffError : public std::runtime_error {
 public:
  ArffError(std::string source, int line, int column, const std::string& message);
  const std::string& source() const { return source_; }
  /// 1-based line of the offending token.
  int line() const { return line_; }
  /// 1-based column of the offending token.
  int column() const { return column_; }

 private:
  std::string source_;
  int line_;
  int column_;
};

/// Parses ARFF text. `source` names the input in error messages. The class is the last
/// attribute (Weka's command-line default); change it with Dataset::set_class_index.
/// Throws ArffError on malformed input.
Dataset parse_arff(const std::string& text, const std::string& source = "<arff>");

/// Reads an ARFF file (throws ArffError, also when the file cannot be opened).
Dataset read_arff_file(const std::string& path);

/// Writes `data` as ARFF (dense rows; weights other than 1 as {w}); values round-trip exactly.
void write_arff(const Dataset& data, std::ostream& out);

/// Writes `data` to an ARFF file (throws std::runtime_error if it cannot be written).
void write_arff_file(const Dataset& data, const std::string& path);

}  // namespace autoexp::learners
