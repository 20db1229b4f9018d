// Checked JSON field access and header serialisation for model files.
#include "learners/internal/json_fields.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace autoexp::learners::internal {

namespace {
[[noreturn]] void bad(const std::string& path, const std::string& expected) {
  throw std::invalid_argument(fmt::format("field '{}': expected {}", path, expected));
}
}  // namespace

const nlohmann::json& field(const nlohmann::json& j, const std::string& name,
                            const std::string& path) {
  if (!j.is_object()) bad(path, "an object");
  auto it = j.find(name);
  if (it == j.end()) {
    throw std::invalid_argument(fmt::format("field '{}.{}' is missing", path, name));
  }
  return *it;
}

double number_value(const nlohmann::json& j, const std::string& path) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j.is_string()) {
    const auto s = j.get<std::string>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  if (!j.is_number()) bad(path, "a number");
  return j.get<double>();
}

nlohmann::json number_json(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double number_field(const nlohmann::json& j, const std::string& name, const std::string& path) {
  return number_value(field(j, name, path), path + "." + name);
}

long long integer_field(const nlohmann::json& j, const std::string& name, const std::string& path) {
  const auto& v = field(j, name, path);
  if (!v.is_number_integer()) bad(path + "." + name, "an integer");
  return v.get<long long>();
}

bool bool_field(const nlohmann::json& j, const std::string& name, const std::string& path) {
  const auto& v = field(j, name, path);
  if (!v.is_boolean()) bad(path + "." + name, "true or false");
  return v.get<bool>();
}

std::string string_field(const nlohmann::json& j, const std::string& name,
                         const std::string& path) {
  const auto& v = field(j, name, path);
  if (!v.is_string()) bad(path + "." + name, "a string");
  return v.get<std::string>();
}

const nlohmann::json& array_field(const nlohmann::json& j, const std::string& name,
                                  const std::string& path) {
  const auto& v = field(j, name, path);
  if (!v.is_array()) bad(path + "." + name, "an array");
  return v;
}

nlohmann::json header_to_json(const Header& header) {
  nlohmann::json attributes = nlohmann::json::array();
  for (const auto& a : header.attributes) {
    nlohmann::json entry{{"name", a.name}, {"type", a.is_numeric() ? "numeric" : "nominal"}};
    if (a.is_nominal()) entry["values"] = a.values;
    attributes.push_back(entry);
  }
  return {{"relation", header.relation},
          {"attributes", attributes},
          {"class", header.attributes.at(header.class_index).name}};
}

Header header_from_json(const nlohmann::json& j, const std::string& path) {
  Header h;
  h.relation = string_field(j, "relation", path);
  const auto& attributes = array_field(j, "attributes", path);
  for (std::size_t i = 0; i < attributes.size(); ++i) {
    const std::string p = fmt::format("{}.attributes[{}]", path, i);
    const std::string name = string_field(attributes[i], "name", p);
    const std::string type = string_field(attributes[i], "type", p);
    if (type == "numeric") {
      h.attributes.push_back(Attribute::numeric(name));
    } else if (type == "nominal") {
      const auto& values = array_field(attributes[i], "values", p);
      std::vector<std::string> labels;
      for (const auto& v : values) {
        if (!v.is_string()) bad(p + ".values", "strings");
        labels.push_back(v.get<std::string>());
      }
      h.attributes.push_back(Attribute::nominal(name, labels));
    } else {
      bad(p + ".type", "\"numeric\" or \"nominal\"");
    }
  }
  const std::string klass = string_field(j, "class", path);
  h.class_index = h.index_of(klass);
  if (h.class_index < 0) bad(path + ".class", "the name of one of the attributes");
  return h;
}

}  // namespace autoexp::learners::internal
