// Deterministic task-variance sampling.
#include "experimenter/variance.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "learners/random.h"

namespace autoexp::experimenter {

namespace {

// A normal centred in [lo, hi) with sigma = width/6, truncated by rejection.
double truncated_normal(Rng& rng, double lo, double hi) {
  if (hi <= lo) return lo;
  const double mean = 0.5 * (lo + hi), sigma = (hi - lo) / 6.0;
  for (;;) {
    const double x = rng.normal(mean, sigma);
    if (x >= lo && x < hi) return x;
  }
}

nlohmann::json draw_range(const TaskVariance& v, Rng& rng, double lo, double hi) {
  if (v.type == VarianceType::kIntegerRange) {
    const auto ilo = static_cast<std::int64_t>(std::llround(lo));
    const auto ihi = static_cast<std::int64_t>(std::llround(hi));
    if (v.distribution == Distribution::kUniform) return rng.uniform_int(ilo, ihi);
    const double x = truncated_normal(rng, ilo - 0.5, ihi + 0.5);
    return std::clamp<std::int64_t>(std::llround(x), ilo, ihi);
  }
  if (lo == hi) return lo;
  return v.distribution == Distribution::kUniform ? rng.uniform(lo, hi)
                                                  : truncated_normal(rng, lo, hi);
}

nlohmann::json draw_multiple_choice(const TaskVariance& v, Rng& rng) {
  const double p = v.mean_amount ? *v.mean_amount / static_cast<double>(v.items.size()) : 0.5;
  for (;;) {
    nlohmann::json chosen = nlohmann::json::array();
    for (const auto& item : v.items)
      if (rng.bernoulli(p)) chosen.push_back(item.symbol);
    if (!chosen.empty() || v.allow_empty) return chosen;
  }
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  if (text.empty()) return parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) parts.push_back(part);
  return parts;
}

bool has_symbol(const TaskVariance& v, const std::string& symbol) {
  for (const auto& item : v.items)
    if (item.symbol == symbol) return true;
  return false;
}

std::string known_symbols(const TaskVariance& v) {
  std::string known;
  for (const auto& item : v.items) known += (known.empty() ? "" : ", ") + item.symbol;
  return known;
}

// The value of one `--set NAME=VALUE`, checked against the variance.
nlohmann::json parse_override(const TaskVariance& v, const std::string& text) {
  const std::string where = "--set " + v.name + "=" + text + ": ";
  switch (v.type) {
    case VarianceType::kChoice:
      if (!has_symbol(v, text))
        throw VarianceOverrideError(where + "unknown item; expected one of " + known_symbols(v));
      return text;
    case VarianceType::kMultipleChoice: {
      nlohmann::json chosen = nlohmann::json::array();
      const auto parts = split_commas(text);
      for (const auto& item : v.items)  // item order, like sampled values
        for (const auto& p : parts)
          if (p == item.symbol) {
            chosen.push_back(item.symbol);
            break;
          }
      for (const auto& p : parts)
        if (!has_symbol(v, p))
          throw VarianceOverrideError(where + "unknown item '" + p +
                                      "'; expected a comma-separated subset of " +
                                      known_symbols(v));
      if (chosen.empty() && !v.allow_empty)
        throw VarianceOverrideError(where + "empty selection but allow-empty is false");
      return chosen;
    }
    case VarianceType::kPercentageRange:
    case VarianceType::kIntegerRange: {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size() || !std::isfinite(value))
        throw VarianceOverrideError(where + "not a number; expected a number");
      if (value < v.range_lo || value > v.range_hi)
        throw VarianceOverrideError(where + "outside value-range [" + std::to_string(v.range_lo) +
                                    ", " + std::to_string(v.range_hi) + "]");
      if (v.type == VarianceType::kIntegerRange) {
        if (value != std::floor(value))
          throw VarianceOverrideError(where + "not an integer; expected an integer");
        return static_cast<std::int64_t>(value);
      }
      return value;
    }
  }
  throw std::logic_error("unknown variance type");
}

const TaskVariance* find_variance(const std::vector<TaskVariance>& variances,
                                  const std::string& name) {
  for (const auto& v : variances)
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace

void validate_overrides(const std::vector<TaskVariance>& variances,
                        const std::map<std::string, std::string>& overrides) {
  for (const auto& [name, text] : overrides) {
    const TaskVariance* v = find_variance(variances, name);
    if (!v) {
      std::string known;
      for (const auto& x : variances) known += (known.empty() ? "" : ", ") + x.name;
      throw VarianceOverrideError("--set " + name + "=" + text +
                                  ": no such task variance; expected one of " +
                                  (known.empty() ? std::string("(none defined)") : known));
    }
    parse_override(*v, text);
  }
}

nlohmann::json sample_variance(const std::vector<TaskVariance>& variances,
                               std::uint64_t episode_seed, const VarianceOptions& options) {
  const std::uint64_t variance_seed = stream_seed(episode_seed, "variance");
  nlohmann::json values = nlohmann::json::object();
  for (const auto& v : variances) {
    Rng rng(stream_seed(variance_seed, v.name));
    if (auto it = options.overrides.find(v.name); it != options.overrides.end()) {
      values[v.name] = parse_override(v, it->second);
      continue;
    }
    switch (v.type) {
      case VarianceType::kChoice:
        values[v.name] = options.use_defaults
                             ? v.default_symbols.front()
                             : v.items[static_cast<std::size_t>(rng.uniform_int(
                                           0, static_cast<std::int64_t>(v.items.size()) - 1))]
                                   .symbol;
        break;
      case VarianceType::kMultipleChoice:
        if (options.use_defaults) {
          nlohmann::json chosen = nlohmann::json::array();
          for (const auto& item : v.items)
            for (const auto& s : v.default_symbols)
              if (s == item.symbol) chosen.push_back(s);
          values[v.name] = chosen;
        } else {
          values[v.name] = draw_multiple_choice(v, rng);
        }
        break;
      case VarianceType::kPercentageRange:
      case VarianceType::kIntegerRange:
        values[v.name] = options.use_defaults ? draw_range(v, rng, v.default_lo, v.default_hi)
                                              : draw_range(v, rng, v.range_lo, v.range_hi);
        break;
    }
  }
  return values;
}

}  // namespace autoexp::experimenter
