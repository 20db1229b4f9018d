// Weka-identical number and string formatting.
#include "learners/internal/weka_text.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace autoexp::learners::internal {

std::string java_double_to_string(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
  if (value == 0) return std::signbit(value) ? "-0.0" : "0.0";

  // Shortest round-trip digits in the form d.ddde±x.
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  std::string sci(buffer, result.ptr);
  std::string sign;
  if (sci[0] == '-') {
    sign = "-";
    sci.erase(0, 1);
  }
  const auto e_pos = sci.find('e');
  std::string digits = sci.substr(0, e_pos);
  const int exponent = std::atoi(sci.c_str() + e_pos + 1);
  if (digits.size() > 1) digits.erase(1, 1);  // drop the point

  const double magnitude = std::fabs(value);
  std::string out;
  if (magnitude >= 1e-3 && magnitude < 1e7) {
    if (exponent >= 0) {
      std::string integer = digits.substr(0, std::min<std::size_t>(digits.size(), exponent + 1));
      while (static_cast<int>(integer.size()) < exponent + 1) integer += '0';
      std::string fraction = digits.size() > static_cast<std::size_t>(exponent + 1)
                                 ? digits.substr(exponent + 1)
                                 : "0";
      out = integer + "." + fraction;
    } else {
      out = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    }
  } else {
    std::string fraction = digits.size() > 1 ? digits.substr(1) : "0";
    out = digits.substr(0, 1) + "." + fraction + "E" + std::to_string(exponent);
  }
  return sign + out;
}

double weka_round(double value, int decimals) {
  const double mask = std::pow(10.0, decimals);
  // Java's Math.round: floor(x + 0.5) as a long.
  const double scaled = value * mask;
  const double rounded = std::floor(scaled + 0.5);
  return rounded / mask;
}

std::string weka_double_to_string(double value, int decimals) {
  const double temp = value * std::pow(10.0, decimals);
  if (!(std::fabs(temp) < static_cast<double>(std::numeric_limits<std::int64_t>::max()))) {
    return java_double_to_string(value);
  }
  const std::int64_t precision_value = temp > 0 ? static_cast<std::int64_t>(temp + 0.5)
                                                : -static_cast<std::int64_t>(std::fabs(temp) + 0.5);
  // Digits with the point inserted, built by prepending (avoids in-place inserts).
  const bool negative = precision_value < 0;
  std::string digits = std::to_string(negative ? -precision_value : precision_value);
  if (decimals == 0) return (negative ? "-" : "") + digits;
  std::string s;
  int dot;
  if (static_cast<int>(digits.size()) > decimals) {
    const std::size_t integer = digits.size() - static_cast<std::size_t>(decimals);
    s = digits.substr(0, integer) + "." + digits.substr(integer);
    dot = static_cast<int>(integer);
  } else {
    s = "0." + std::string(static_cast<std::size_t>(decimals) - digits.size(), '0') + digits;
    dot = 1;
  }
  if (negative) {
    s = "-" + s;
    ++dot;
  }
  int pos = static_cast<int>(s.size()) - 1;
  while (pos > dot && s[pos] == '0') s[pos--] = ' ';
  if (s[pos] == '.') s[pos] = ' ';
  // trim
  const auto first = s.find_first_not_of(' ');
  const auto last = s.find_last_not_of(' ');
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

std::string weka_double_to_string(double value, int width, int decimals) {
  const std::string temp = weka_double_to_string(value, decimals);
  if (decimals >= width || temp.find('E') != std::string::npos) return temp;
  std::string result(static_cast<std::size_t>(width), ' ');
  int dot;
  if (decimals > 0) {
    const auto p = temp.find('.');
    if (p == std::string::npos) {
      dot = static_cast<int>(temp.size());
    } else {
      dot = static_cast<int>(p);
      result[width - decimals - 1] = '.';
    }
  } else {
    dot = static_cast<int>(temp.size());
  }
  int offset = width - decimals - dot;
  if (decimals > 0) --offset;
  if (offset < 0) return temp;
  for (int i = 0; i < dot; ++i) result[offset + i] = temp[i];
  for (int i = dot + 1; i < static_cast<int>(temp.size()); ++i) result[offset + i] = temp[i];
  return result;
}

std::string pad_left(const std::string& text, int width) {
  if (static_cast<int>(text.size()) >= width)
    return text.substr(0, static_cast<std::size_t>(width));
  return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

std::string pad_right(const std::string& text, int width) {
  if (static_cast<int>(text.size()) >= width)
    return text.substr(0, static_cast<std::size_t>(width));
  return text + std::string(static_cast<std::size_t>(width) - text.size(), ' ');
}

std::string weka_quote(const std::string& text) {
  bool quote = false;
  std::string s = text;
  if (s.find_first_of("\n\r'\"\\\t%\x1e") != std::string::npos) {
    std::string escaped;
    for (char c : s) {
      switch (c) {
        case '\\':
          escaped += "\\\\";
          break;
        case '\'':
          escaped += "\\'";
          break;
        case '\t':
          escaped += "\\t";
          break;
        case '\n':
          escaped += "\\n";
          break;
        case '\r':
          escaped += "\\r";
          break;
        case '"':
          escaped += "\\\"";
          break;
        case '%':
          escaped += "\\%";
          break;
        case '\x1e':
          escaped += "\\u001E";
          break;
        default:
          escaped += c;
      }
    }
    s = escaped;
    quote = true;
  }
  if (quote || s.find_first_of("{},") != std::string::npos || s == "?" ||
      s.find(' ') != std::string::npos || s.empty()) {
    s = "'" + s + "'";
  }
  return s;
}

}  // namespace autoexp::learners::internal
