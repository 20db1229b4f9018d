// YamlChecker: typed, position-aware access to yaml-cpp nodes that collects problems as
// "FILE:LINE:COL: what is wrong; what was expected" instead of throwing on the first one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace autoexp::experimenter::internal {

class YamlChecker {
 public:
  explicit YamlChecker(std::string file) : file_(std::move(file)) {}

  /// Records a problem at the node's position (1-based line and column).
  void error(const YAML::Node& node, const std::string& message);
  /// Records a problem at a raw yaml-cpp mark (0-based; a null mark prints line 1).
  void error_at(const YAML::Mark& mark, const std::string& message);
  const std::vector<std::string>& problems() const { return problems_; }

  /// True when `node` is a map; records "expected a map" otherwise.
  bool expect_map(const YAML::Node& node, const std::string& what);
  /// True when `node` is a sequence (non-empty unless allowed).
  bool expect_sequence(const YAML::Node& node, const std::string& what, bool allow_empty);
  /// Records every key of `map` not in `allowed`, with a "did you mean" hint.
  void check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                  const std::string& what);
  /// True when `map` has `key`; records "missing required field" otherwise.
  bool require(const YAML::Node& map, const char* key, const std::string& what);

  std::string required_string(const YAML::Node& map, const char* key, const std::string& what);
  std::string optional_string(const YAML::Node& map, const char* key, const std::string& fallback);
  std::string scalar_string(const YAML::Node& node, const std::string& what);
  double scalar_double(const YAML::Node& node, const std::string& what);
  bool scalar_bool(const YAML::Node& node, const std::string& what);
  /// An integer >= min_value.
  int scalar_int(const YAML::Node& node, const std::string& what, int min_value);
  std::uint64_t scalar_uint64(const YAML::Node& node, const std::string& what);

  /// A number as the YAML would spell it (no trailing zeros).
  static std::string number(double value);

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

/// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace autoexp::experimenter::internal
