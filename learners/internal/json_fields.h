// Checked access to the fields of model-file JSON: every failure names the field's path and
// what was expected, so a wrong or truncated model file gives one clear message.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/dataset.h"

namespace autoexp::learners::internal {

/// The member `name` of object `j` at `path` (throws std::invalid_argument if absent).
const nlohmann::json& field(const nlohmann::json& j, const std::string& name,
                            const std::string& path);
double number_field(const nlohmann::json& j, const std::string& name, const std::string& path);
long long integer_field(const nlohmann::json& j, const std::string& name, const std::string& path);
bool bool_field(const nlohmann::json& j, const std::string& name, const std::string& path);
std::string string_field(const nlohmann::json& j, const std::string& name, const std::string& path);
/// An array member (throws if absent or not an array).
const nlohmann::json& array_field(const nlohmann::json& j, const std::string& name,
                                  const std::string& path);
/// A number that may be written as null (NaN), or the strings "inf"/"-inf".
double number_value(const nlohmann::json& j, const std::string& path);
/// A double for JSON: finite numbers as-is, NaN as null, infinities as strings.
nlohmann::json number_json(double v);

/// A Header as JSON and back.
nlohmann::json header_to_json(const Header& header);
Header header_from_json(const nlohmann::json& j, const std::string& path);

}  // namespace autoexp::learners::internal
