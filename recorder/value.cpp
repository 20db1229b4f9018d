// Conversions of parameter values and kinds to and from text.
#include "recorder/value.h"

#include <charconv>
#include <nlohmann/json.hpp>

namespace autoexp::recorder {

std::string_view to_string(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kRtp:
      return "rtp";
    case ParameterKind::kArgument:
      return "argument";
    case ParameterKind::kResult:
      return "result";
    case ParameterKind::kAnnotation:
      return "annotation";
  }
  return "annotation";
}

std::optional<ParameterKind> parse_parameter_kind(std::string_view text) {
  if (text == "rtp") return ParameterKind::kRtp;
  if (text == "argument") return ParameterKind::kArgument;
  if (text == "result") return ParameterKind::kResult;
  if (text == "annotation") return ParameterKind::kAnnotation;
  return std::nullopt;
}

std::string_view value_type_name(const Value& value) {
  switch (value.index()) {
    case 0:
      return "number";
    case 1:
      return "nominal";
    case 2:
      return "bool";
    default:
      return "pose";
  }
}

std::string format_double(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string pose_to_json(const Pose& pose) {
  // Written by hand (not nlohmann) so that any frame bytes survive and number text is the
  // same shortest form everywhere.
  nlohmann::json frame = pose.frame;
  std::string out = "{\"frame\":";
  out += frame.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::pair<const char*, double> fields[] = {
      {"x", pose.x},   {"y", pose.y},   {"z", pose.z},  {"qx", pose.qx},
      {"qy", pose.qy}, {"qz", pose.qz}, {"qw", pose.qw}};
  for (const auto& [name, v] : fields) {
    out += ",\"";
    out += name;
    out += "\":";
    out += format_double(v);
  }
  out += '}';
  return out;
}

std::optional<Pose> pose_from_json(std::string_view text) {
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("frame") || !j["frame"].is_string()) return std::nullopt;
  Pose pose;
  pose.frame = j["frame"].get<std::string>();
  double* targets[] = {&pose.x, &pose.y, &pose.z, &pose.qx, &pose.qy, &pose.qz, &pose.qw};
  const char* names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  for (int i = 0; i < 7; ++i) {
    if (!j.contains(names[i]) || !j[names[i]].is_number()) return std::nullopt;
    *targets[i] = j[names[i]].get<double>();
  }
  return pose;
}

std::string value_to_text(const Value& value) {
  switch (value.index()) {
    case 0:
      return format_double(std::get<double>(value));
    case 1:
      return std::get<std::string>(value);
    case 2:
      return std::get<bool>(value) ? "true" : "false";
    default:
      return pose_to_json(std::get<Pose>(value));
  }
}

std::optional<Value> value_from_text(std::string_view value_type, std::string_view text) {
  if (value_type == "nominal") return Value{std::string(text)};
  if (value_type == "bool") {
    if (text == "true" || text == "1") return Value{true};
    if (text == "false" || text == "0") return Value{false};
    return std::nullopt;
  }
  if (value_type == "number") {
    double v = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() || text.empty())
      return std::nullopt;
    return Value{v};
  }
  if (value_type == "pose") {
    auto pose = pose_from_json(text);
    if (!pose) return std::nullopt;
    return Value{std::move(*pose)};
  }
  return std::nullopt;
}

}  // namespace autoexp::recorder
