// Number and string formatting exactly as Weka 3.6 prints it (Java's Double.toString,
// weka.core.Utils.doubleToString/roundDouble/padLeft/quote), so that printed trees,
// predictions and evaluation summaries match Weka's text byte for byte.
#pragma once

#include <string>

namespace autoexp::learners::internal {

/// Java's Double.toString: shortest digits that round-trip, "75.0", "0.001", "1.0E7",
/// "1.234E-5", "NaN", "Infinity".
std::string java_double_to_string(double value);

/// Weka's Utils.roundDouble: Math.round(value * 10^decimals) / 10^decimals.
double weka_round(double value, int decimals);

/// Weka's Utils.doubleToString(value, afterDecimalPoint): rounded half up to the given
/// number of decimals, trailing zeros (and a trailing point) removed: "75", "1.5241".
std::string weka_double_to_string(double value, int decimals);

/// Weka's Utils.doubleToString(value, width, afterDecimalPoint): the same number aligned on
/// its decimal point in a field of `width` characters (trailing zeros become blanks).
std::string weka_double_to_string(double value, int width, int decimals);

/// Weka's Utils.padLeft: right-aligns `text` in `width` characters (truncates if longer).
std::string pad_left(const std::string& text, int width);

/// Weka's Utils.padRight: left-aligns `text` in `width` characters (truncates if longer).
std::string pad_right(const std::string& text, int width);

/// Weka's Utils.quote: wraps in single quotes (with backslash escapes) when the string holds
/// blanks, commas, braces, quotes, '%', control characters, or is empty or "?".
std::string weka_quote(const std::string& text);

}  // namespace autoexp::learners::internal
