// Encoding of names for the OWL format and derivation of individual names.
#include "recorder/internal/owl_names.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace autoexp::recorder::internal {

namespace {

bool safe_byte(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

constexpr std::string_view kArgumentPrefix = "parameter-";
constexpr std::string_view kResultPrefix = "result-";
constexpr std::string_view kRtpPrefix = "rtp-";

std::uint64_t fnv1a(std::uint64_t hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string escape_byte(unsigned char c) { return fmt::format("_x{:02X}_", c); }

// Looks up `key` in parallel vectors (keys sorted ascending).
const std::string& lookup(const std::vector<std::int64_t>& keys,
                          const std::vector<std::string>& names, std::int64_t key) {
  const auto it = std::lower_bound(keys.begin(), keys.end(), key);
  if (it == keys.end() || *it != key) throw std::out_of_range("no individual for row");
  return names[static_cast<std::size_t>(it - keys.begin())];
}

}  // namespace

std::string encode_name(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    const bool leading_bad = i == 0 && (c == '.' || c == '-' || (c >= '0' && c <= '9'));
    const bool underscore_x = c == '_' && i + 1 < name.size() && name[i + 1] == 'x';
    if (!safe_byte(c) || leading_bad || underscore_x) {
      out += escape_byte(c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string decode_name(std::string_view encoded) {
  std::string out;
  for (std::size_t i = 0; i < encoded.size(); ++i) {
    if (encoded[i] == '_' && i + 4 < encoded.size() && encoded[i + 1] == 'x' &&
        encoded[i + 4] == '_') {
      const int hi = hex_value(encoded[i + 2]);
      const int lo = hex_value(encoded[i + 3]);
      if (hi >= 0 && lo >= 0) {
        out += static_cast<char>(hi * 16 + lo);
        i += 4;
        continue;
      }
    }
    out += encoded[i];
  }
  return out;
}

std::string format_time(double seconds) {
  char buffer[400];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, seconds, std::chars_format::fixed);
  std::string text(buffer, result.ptr);
  const auto dot = text.find('.');
  if (dot == std::string::npos) {
    text += ".000";
  } else {
    const auto decimals = text.size() - dot - 1;
    if (decimals < 3) text.append(3 - decimals, '0');
  }
  return text;
}

std::string timepoint_name(double seconds) { return "timepoint_" + format_time(seconds); }

std::optional<double> parse_timepoint_name(std::string_view name) {
  constexpr std::string_view kPrefix = "timepoint_";
  if (name.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const auto number = name.substr(kPrefix.size());
  double v = 0;
  const auto result = std::from_chars(number.data(), number.data() + number.size(), v);
  if (number.empty() || result.ec != std::errc() || result.ptr != number.data() + number.size())
    return std::nullopt;
  return v;
}

std::string parameter_property(ParameterKind kind, std::string_view name) {
  switch (kind) {
    case ParameterKind::kArgument:
      return std::string(kArgumentPrefix) + encode_name(name);
    case ParameterKind::kResult:
      return std::string(kResultPrefix) + encode_name(name);
    case ParameterKind::kRtp:
      return std::string(kRtpPrefix) + encode_name(name);
    case ParameterKind::kAnnotation:
      break;
  }
  std::string encoded = encode_name(name);
  for (const auto prefix : {kArgumentPrefix, kResultPrefix, kRtpPrefix}) {
    if (encoded.substr(0, prefix.size()) == prefix) {
      encoded = escape_byte(static_cast<unsigned char>(encoded[0])) + encoded.substr(1);
      break;
    }
  }
  return encoded;
}

std::pair<ParameterKind, std::string> parse_parameter_property(std::string_view local_name) {
  const std::pair<std::string_view, ParameterKind> prefixes[] = {
      {kArgumentPrefix, ParameterKind::kArgument},
      {kResultPrefix, ParameterKind::kResult},
      {kRtpPrefix, ParameterKind::kRtp}};
  for (const auto& [prefix, kind] : prefixes) {
    if (local_name.substr(0, prefix.size()) == prefix) {
      return {kind, decode_name(local_name.substr(prefix.size()))};
    }
  }
  return {ParameterKind::kAnnotation, decode_name(local_name)};
}

IndividualNames::IndividualNames(const EpisodeData& data) {
  // The tag: a hash of the task tree's shape and times, independent of where it is stored.
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const auto& c : data.contexts) {
    hash = fnv1a(hash, c.task_type);
    hash = fnv1a(hash, format_time(c.start_sim));
    hash = fnv1a(hash, c.end_sim ? format_time(*c.end_sim) : "-");
  }
  const std::string tag = fmt::format("{:08x}", static_cast<std::uint32_t>(hash ^ (hash >> 32)));
  const auto derive = [&tag](const std::string& stored, const std::string& prefix,
                             std::int64_t id) {
    return stored.empty() ? fmt::format("{}_{}_{}", prefix, tag, id) : stored;
  };
  for (const auto& c : data.contexts) {
    contexts_.push_back(derive(c.individual, encode_name(c.owl_class), c.id));
  }
  for (const auto& f : data.failures) {
    failure_ids_.push_back(f.id);
    failures_.push_back(derive(f.individual, "failure", f.id));
  }
  for (const auto& d : data.designators) {
    designator_ids_.push_back(d.id);
    designators_.push_back(derive(d.individual, "designator", d.id));
  }
  for (const auto& o : data.objects) {
    object_seqs_.push_back(o.seq);
    objects_.push_back(derive(o.individual, "object", o.seq));
  }
  for (const auto& i : data.images) {
    image_seqs_.push_back(i.seq);
    images_.push_back(derive(i.individual, "image", i.seq));
  }
  experiment_ = data.individual.empty() ? "RobotExperiment_" + tag : data.individual;
  const auto underscore = experiment_.find('_');
  annotation_information_ =
      "AnnotationInformation_" +
      (underscore == std::string::npos ? experiment_ : experiment_.substr(underscore + 1));
}

const std::string& IndividualNames::context(std::int64_t id) const {
  if (id < 1 || id > static_cast<std::int64_t>(contexts_.size())) {
    throw std::out_of_range("no individual for context");
  }
  return contexts_[static_cast<std::size_t>(id - 1)];
}
const std::string& IndividualNames::failure(std::int64_t id) const {
  return lookup(failure_ids_, failures_, id);
}
const std::string& IndividualNames::designator(std::int64_t id) const {
  return lookup(designator_ids_, designators_, id);
}
const std::string& IndividualNames::object(std::int64_t seq) const {
  return lookup(object_seqs_, objects_, seq);
}
const std::string& IndividualNames::image(std::int64_t seq) const {
  return lookup(image_seqs_, images_, seq);
}

}  // namespace autoexp::recorder::internal
