// The one exception type of the recorder: bad input or a storage failure, with the file.
#pragma once

#include <stdexcept>
#include <string>

namespace autoexp::recorder {

/// Thrown for bad input (malformed OWL, truncated episode.db, missing archive, ...) and for
/// storage failures. what() reads "FILE: DETAIL"; DETAIL names the position (line and
/// column, table and row) and what was expected where one is known.
class RecorderError : public std::runtime_error {
 public:
  RecorderError(std::string file, std::string detail);
  /// The file concerned (may be empty when there is none).
  const std::string& file() const { return file_; }
  /// What is wrong, without the file name.
  const std::string& detail() const { return detail_; }

 private:
  std::string file_;
  std::string detail_;
};

}  // namespace autoexp::recorder
