// Position-aware checked access to yaml-cpp nodes for the knowledge loader.
#include "scenario/knowledge/internal/yaml_reader.h"

#include <fmt/format.h>

#include <cmath>

namespace autoexp::scenario::internal {
namespace {

std::string position(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return fmt::format("{}:1:1", file);
  return fmt::format("{}:{}:{}", file, mark.line + 1, mark.column + 1);
}

}  // namespace

YAML::Node YamlReader::parse(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    problems_->push_back(fmt::format("{}: YAML syntax error: {}; expected valid YAML",
                                     position(file_, e.mark), e.msg));
    return YAML::Node();
  }
}

void YamlReader::error(const YAML::Node& node, const std::string& message) {
  problems_->push_back(fmt::format("{}: {}", position(file_, node.Mark()), message));
}

void YamlReader::error(const std::string& message) {
  problems_->push_back(fmt::format("{}:1:1: {}", file_, message));
}

bool YamlReader::expect_map(const YAML::Node& node, const std::string& what) {
  if (node.IsMap()) return true;
  error(node, fmt::format("{} is not a map; expected key: value pairs", what));
  return false;
}

bool YamlReader::expect_sequence(const YAML::Node& node, const std::string& what) {
  if (node.IsSequence()) return true;
  error(node, fmt::format("{} is not a list; expected [a, b, ...]", what));
  return false;
}

void YamlReader::check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                            const std::string& what) {
  if (!map.IsMap()) return;
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>("");
    bool known = false;
    std::string list;
    for (const char* name : allowed) {
      if (key == name) known = true;
      list += list.empty() ? name : std::string(", ") + name;
    }
    if (!known) {
      error(entry.first,
            fmt::format("unknown field '{}' in {}; expected one of: {}", key, what, list));
    }
  }
}

YAML::Node YamlReader::require(const YAML::Node& map, const char* key, const std::string& what) {
  if (map.IsMap() && map[key]) return map[key];
  error(map, fmt::format("missing required field '{}' in {}", key, what));
  return YAML::Node();
}

std::string YamlReader::string(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsDefined() && !node.IsNull())
    error(node, fmt::format("{}: expected a text value", what));
  return "";
}

double YamlReader::number(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    try {
      const double value = node.as<double>();
      if (std::isfinite(value)) return value;
    } catch (const YAML::Exception&) {
    }
    error(node,
          fmt::format("{}: '{}' is not a number; expected a finite number", what, node.Scalar()));
    return 0.0;
  }
  if (node.IsDefined()) error(node, fmt::format("{}: expected a number", what));
  return 0.0;
}

double YamlReader::number_in(const YAML::Node& node, double lo, double hi,
                             const std::string& what) {
  const double value = number(node, what);
  if (node.IsScalar() && (value < lo || value > hi)) {
    error(node, fmt::format("{}: {} is out of range; expected a number in [{}, {}]", what, value,
                            lo, hi));
  }
  return value;
}

int YamlReader::integer(const YAML::Node& node, int min_value, const std::string& what) {
  if (node.IsScalar()) {
    try {
      const int value = node.as<int>();
      if (value >= min_value) return value;
    } catch (const YAML::Exception&) {
    }
    error(node, fmt::format("{}: '{}' is not valid; expected an integer >= {}", what, node.Scalar(),
                            min_value));
    return min_value;
  }
  if (node.IsDefined()) error(node, fmt::format("{}: expected an integer", what));
  return min_value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  if (node.IsDefined()) error(node, fmt::format("{}: expected true or false", what));
  return false;
}

std::vector<std::string> YamlReader::strings(const YAML::Node& node, const std::string& what) {
  std::vector<std::string> out;
  if (!expect_sequence(node, what)) return out;
  for (const auto& item : node) out.push_back(string(item, what));
  return out;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, std::size_t count,
                                        const std::string& what) {
  std::vector<double> out;
  if (!expect_sequence(node, what)) return std::vector<double>(count, 0.0);
  if (node.size() != count) {
    error(node, fmt::format("{} has {} numbers; expected {}", what, node.size(), count));
    return std::vector<double>(count, 0.0);
  }
  for (const auto& item : node) out.push_back(number(item, what));
  return out;
}

std::array<double, 3> YamlReader::vec3(const YAML::Node& node, const std::string& what) {
  const auto values = numbers(node, 3, what);
  return {values[0], values[1], values[2]};
}

std::array<double, 3> YamlReader::direction(const YAML::Node& node, const std::string& what) {
  auto v = vec3(node, what);
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (std::abs(length - 1.0) > 1e-3) {
    error(node, fmt::format("{} has length {}; expected a unit vector", what, length));
    if (length > 1e-9) {
      for (double& c : v) c /= length;
    }
  }
  return v;
}

std::pair<double, double> YamlReader::interval(const YAML::Node& node, const std::string& what) {
  const auto values = numbers(node, 2, what);
  if (values[0] > values[1]) {
    error(node, fmt::format("{} is [{}, {}]; expected [lo, hi] with lo <= hi", what, values[0],
                            values[1]));
  }
  return {values[0], values[1]};
}

}  // namespace autoexp::scenario::internal
