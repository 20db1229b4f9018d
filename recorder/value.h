// Typed values of annotated parameters (RTPs, arguments, results): number, nominal, bool,
// pose; and the kinds of parameters the recorder knows.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace autoexp::recorder {

/// A pose of something in frame `frame`: position in metres, orientation as a unit
/// quaternion (qx, qy, qz, qw). Also used for transforms (frame = parent frame).
struct Pose {
  std::string frame;
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
  bool operator==(const Pose&) const = default;
};

/// A parameter value: number (double), nominal (std::string), bool or Pose.
using Value = std::variant<double, std::string, bool, Pose>;

/// What a parameter is to its context. kRtp: a Relevant Task Parameter (thesis 5.5.1), the
/// features expectation models learn from; kArgument: a call parameter of the plan;
/// kResult: a value the plan returned; kAnnotation: any other note (e.g. CALLPATTERN).
enum class ParameterKind { kRtp, kArgument, kResult, kAnnotation };

/// "rtp", "argument", "result" or "annotation".
std::string_view to_string(ParameterKind kind);
/// Inverse of to_string; nullopt for anything else.
std::optional<ParameterKind> parse_parameter_kind(std::string_view text);

/// "number", "nominal", "bool" or "pose".
std::string_view value_type_name(const Value& value);

/// The pose as compact JSON {"frame":..,"x":..,...,"qw":..} (shortest round-trip numbers).
std::string pose_to_json(const Pose& pose);
/// Inverse of pose_to_json; nullopt when `text` is not such an object.
std::optional<Pose> pose_from_json(std::string_view text);

/// The value as text: numbers in shortest round-trip form, bools as true/false, nominals
/// unchanged, poses as pose_to_json.
std::string value_to_text(const Value& value);
/// Reads text written by value_to_text for the given value type name; nullopt when the
/// text does not fit the type or the type name is unknown.
std::optional<Value> value_from_text(std::string_view value_type, std::string_view text);

/// Shortest decimal text that reads back as exactly `v` (std::to_chars).
std::string format_double(double v);

}  // namespace autoexp::recorder
