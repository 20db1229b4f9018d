// YamlReader: typed, position-aware access to yaml-cpp nodes of one knowledge file. Problems
// are collected as "FILE:LINE:COL: what is wrong; expected ..." instead of thrown one by one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace autoexp::scenario::internal {

class YamlReader {
 public:
  /// `file` is the path shown in messages; `problems` collects them (shared by all files).
  YamlReader(std::string file, std::vector<std::string>* problems)
      : file_(std::move(file)), problems_(problems) {}

  /// Parses `text`; on a syntax error records it and returns a null node.
  YAML::Node parse(const std::string& text);

  /// Records a problem at the node's position (1-based line and column).
  void error(const YAML::Node& node, const std::string& message);
  /// Records a problem for the whole file (line 1).
  void error(const std::string& message);

  /// True when `node` is a map; records "expected a map" otherwise.
  bool expect_map(const YAML::Node& node, const std::string& what);
  /// True when `node` is a sequence; records "expected a list" otherwise.
  bool expect_sequence(const YAML::Node& node, const std::string& what);
  /// Records every key of `map` not in `allowed`.
  void check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                  const std::string& what);
  /// The child `key` of `map`; records "missing required field" when absent.
  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what);

  std::string string(const YAML::Node& node, const std::string& what);
  double number(const YAML::Node& node, const std::string& what);
  /// A number in [lo, hi].
  double number_in(const YAML::Node& node, double lo, double hi, const std::string& what);
  int integer(const YAML::Node& node, int min_value, const std::string& what);
  bool boolean(const YAML::Node& node, const std::string& what);
  std::vector<std::string> strings(const YAML::Node& node, const std::string& what);
  std::vector<double> numbers(const YAML::Node& node, std::size_t count, const std::string& what);
  std::array<double, 3> vec3(const YAML::Node& node, const std::string& what);
  /// A unit vector (normalised; records a problem when its length is far from 1).
  std::array<double, 3> direction(const YAML::Node& node, const std::string& what);
  /// [lo, hi] with lo <= hi.
  std::pair<double, double> interval(const YAML::Node& node, const std::string& what);

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string>* problems_;
};

}  // namespace autoexp::scenario::internal
