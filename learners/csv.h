// A small CSV reader (header line, comma-separated fields, optional double quotes) for the
// MMVG command and tests: thesis-style tables such as grasp_clusters.csv.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace autoexp::learners {

/// A CSV table as text fields.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Line number (1-based) of each row in the file, for messages.
  std::vector<int> lines;

  /// The index of a column by name; throws std::invalid_argument listing the columns.
  int column(const std::string& name) const;
};

/// Parses CSV text; every row must have as many fields as the header. Throws
/// std::invalid_argument "SOURCE:LINE: message".
CsvTable parse_csv(const std::string& text, const std::string& source = "<csv>");

/// Reads a CSV file (throws std::invalid_argument, also when it cannot be opened).
CsvTable read_csv_file(const std::string& path);

/// Parses a field as a number; throws std::invalid_argument naming source, line and column.
double csv_number(const CsvTable& table, std::size_t row, int column, const std::string& source);

}  // namespace autoexp::learners
