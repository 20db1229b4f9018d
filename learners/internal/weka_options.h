// Weka-style option lists ("-M 2 -C 0.25 -U"): take flags and valued options out one by one,
// then complain about anything left, as weka.core.Utils.getOption/getFlag do.
#pragma once

#include <string>
#include <vector>

namespace autoexp::learners::internal {

/// A mutable option list.
class WekaOptions {
 public:
  explicit WekaOptions(std::vector<std::string> args) : args_(std::move(args)) {}
  /// Removes "-<letter> value" and returns the value ("" if absent). Throws
  /// std::invalid_argument if the option has no value.
  std::string take_option(char letter);
  /// Removes "-<letter>" and says whether it was present.
  bool take_flag(char letter);
  /// Parses an integer option value (throws std::invalid_argument naming the option).
  static int to_int(const std::string& value, char letter);
  static double to_double(const std::string& value, char letter);
  /// Throws std::invalid_argument listing unrecognised options.
  void check_empty() const;

 private:
  std::vector<std::string> args_;
};

}  // namespace autoexp::learners::internal
