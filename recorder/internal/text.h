// Byte-level text helpers shared by the exporters: UTF-8 checks, escaping for XML, DOT and
// ARFF, base64, and a display-safe form of arbitrary bytes.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace autoexp::recorder::internal {

/// True when `text` is well-formed UTF-8 (no overlongs, surrogates or code points > 10FFFF).
bool is_valid_utf8(std::string_view text);

/// True when `text` can be written as XML 1.0 character data and read back unchanged:
/// valid UTF-8 and only characters XML allows (tab, LF, CR, U+0020..U+D7FF, U+E000..U+FFFD,
/// U+10000..).
bool is_xml_safe(std::string_view text);

/// Escapes &, <, >, " and ' as entities and CR (and, in attributes, TAB and LF) as character
/// references, so that a parser returns exactly `text`. `text` must be is_xml_safe.
std::string xml_escape(std::string_view text, bool attribute);

/// Standard base64 (RFC 4648, with padding).
std::string base64_encode(std::string_view bytes);
/// Inverse of base64_encode; whitespace is ignored; nullopt on any other non-alphabet byte
/// or bad padding.
std::optional<std::string> base64_decode(std::string_view text);

/// `text` with invalid UTF-8 bytes as "\xHH" and control characters as "\n", "\t", "\r" or
/// "\xHH": safe for terminals, DOT labels and ARFF.
std::string printable(std::string_view text);

}  // namespace autoexp::recorder::internal
