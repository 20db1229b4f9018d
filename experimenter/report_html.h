// HTML text helpers of `autoexp report`: escaping of anything that comes from an archive
// (invalid UTF-8 and control characters included) and number formatting.
#pragma once

#include <string>
#include <string_view>

namespace autoexp::experimenter {

/// `text` as HTML/XML character data or attribute value: & < > " ' escaped, invalid UTF-8
/// bytes replaced by U+FFFD, control characters other than tab/newline shown as U+FFFD.
std::string html_escape(std::string_view text);

/// A number with `digits` decimals ("-" for NaN).
std::string fixed(double value, int digits);

/// A percentage of a fraction 0..1 with no decimals, e.g. "42%".
std::string percent_text(double fraction);

/// Wall-clock seconds since the epoch as "YYYY-MM-DD HH:MM:SS UTC".
std::string utc_time(double epoch_seconds);

}  // namespace autoexp::experimenter
