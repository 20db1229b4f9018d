// Position-aware yaml-cpp access used by the experiment parser.
#include "experimenter/internal/yaml_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace autoexp::experimenter::internal {

namespace {

const char* kind_name(const YAML::Node& node) {
  if (!node) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined value";
  }
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

void YamlChecker::error_at(const YAML::Mark& mark, const std::string& message) {
  const int line = mark.line >= 0 ? mark.line + 1 : 1;
  const int column = mark.column >= 0 ? mark.column + 1 : 1;
  problems_.push_back(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                      message);
}

void YamlChecker::error(const YAML::Node& node, const std::string& message) {
  error_at(node ? node.Mark() : YAML::Mark(), message);
}

bool YamlChecker::expect_map(const YAML::Node& node, const std::string& what) {
  if (node.IsMap()) return true;
  error(node, std::string(what) + " is " + kind_name(node) + "; expected a map");
  return false;
}

bool YamlChecker::expect_sequence(const YAML::Node& node, const std::string& what,
                                  bool allow_empty) {
  if (!node.IsSequence()) {
    error(node, what + " is " + kind_name(node) + "; expected a list");
    return false;
  }
  if (!allow_empty && node.size() == 0) {
    error(node, "empty " + what + "; expected at least one entry");
    return false;
  }
  return true;
}

void YamlChecker::check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                             const std::string& what) {
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (known) continue;
    std::string expected, closest;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (const char* a : allowed) {
      expected += (expected.empty() ? "" : ", ") + std::string(a);
      const std::size_t d = edit_distance(key, a);
      if (d < best) best = d, closest = a;
    }
    std::string hint;
    if (best <= 3 && best < key.size()) hint = " (did you mean '" + closest + "'?)";
    error(kv.first,
          "unknown key '" + key + "' in " + what + hint + "; expected one of: " + expected);
  }
}

bool YamlChecker::require(const YAML::Node& map, const char* key, const std::string& what) {
  if (map[key]) return true;
  error(map, "missing required field '" + std::string(key) + "' in " + what);
  return false;
}

std::string YamlChecker::required_string(const YAML::Node& map, const char* key,
                                         const std::string& what) {
  if (!require(map, key, what)) return {};
  return scalar_string(map[key], key);
}

std::string YamlChecker::optional_string(const YAML::Node& map, const char* key,
                                         const std::string& fallback) {
  const YAML::Node node = map[key];
  if (!node || node.IsNull()) return fallback;
  return scalar_string(node, key);
}

std::string YamlChecker::scalar_string(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return node.Scalar();
  error(node, what + " is " + kind_name(node) + "; expected a single value");
  return {};
}

double YamlChecker::scalar_double(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    try {
      const double value = node.as<double>();
      if (std::isfinite(value)) return value;
    } catch (const YAML::Exception&) {
    }
  }
  error(node, what + " '" + (node.IsScalar() ? node.Scalar() : kind_name(node)) +
                  "' is not a number; expected a number");
  return 0;
}

bool YamlChecker::scalar_bool(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  error(node, what + " '" + (node.IsScalar() ? node.Scalar() : kind_name(node)) +
                  "' is not a boolean; expected true or false");
  return false;
}

int YamlChecker::scalar_int(const YAML::Node& node, const std::string& what, int min_value) {
  if (node.IsScalar()) {
    try {
      const long long value = node.as<long long>();
      if (value >= min_value && value <= std::numeric_limits<int>::max())
        return static_cast<int>(value);
      error(node, what + " " + node.Scalar() +
                      " is out of range; expected an integer >= " + std::to_string(min_value));
      return min_value;
    } catch (const YAML::Exception&) {
    }
  }
  error(node, what + " '" + (node.IsScalar() ? node.Scalar() : kind_name(node)) +
                  "' is not an integer; expected an integer >= " + std::to_string(min_value));
  return min_value;
}

std::uint64_t YamlChecker::scalar_uint64(const YAML::Node& node, const std::string& what) {
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] != '-') {
    try {
      return node.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
    }
  }
  error(node, what + " '" + (node.IsScalar() ? node.Scalar() : kind_name(node)) +
                  "' is not an unsigned 64-bit integer; expected 0 .. 18446744073709551615");
  return 0;
}

std::string YamlChecker::number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace autoexp::experimenter::internal
