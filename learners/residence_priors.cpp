// Counting where objects were found.
#include "learners/residence_priors.h"

#include <algorithm>
#include <stdexcept>

#include "learners/internal/json_fields.h"
#include "recorder/episode_data.h"
#include "recorder/query.h"

namespace autoexp::learners {

namespace {

constexpr const char* kFormat = "autoexp-residence-priors";
constexpr int kVersion = 1;

// The text of the active nominal parameter `name` of `t`, or "".
std::string nominal(const std::vector<recorder::ActiveParameter>& active, const std::string& name) {
  for (const auto& p : active) {
    if (p.name != name) continue;
    if (const auto* s = std::get_if<std::string>(&p.value)) return *s;
    return recorder::value_to_text(p.value);
  }
  return {};
}

void sort_priors(std::vector<ResidencePrior>& v) {
  std::sort(v.begin(), v.end(), [](const ResidencePrior& a, const ResidencePrior& b) {
    if (a.probability != b.probability) return a.probability > b.probability;
    return a.location < b.location;
  });
}

}  // namespace

ResidencePriors learn_residence_priors(const ExperienceSet& set, const ResidenceOptions& options) {
  // situation → type → location → (searches, found)
  std::map<std::string, std::map<std::string, std::map<std::string, std::pair<long, long>>>> n;
  n[""];
  for (const auto& t : set.instances) {
    if (t.task_type != options.search_task || t.outcome.empty()) continue;
    const auto active = recorder::active_parameters(t);
    const std::string type = nominal(active, options.type_parameter);
    const std::string location = nominal(active, options.location_parameter);
    if (type.empty() || location.empty()) continue;
    const bool found = t.outcome == recorder::kSuccessOutcome;
    std::vector<std::string> keys = {""};
    for (const auto& s : options.situation_parameters) {
      const std::string v = nominal(active, s);
      if (!v.empty()) keys.push_back(s + "=" + v);
    }
    for (const auto& k : keys) {
      auto& c = n[k][type][location];
      ++c.first;
      if (found) ++c.second;
    }
  }
  ResidencePriors out;
  out.options = options;
  for (const auto& [key, types] : n) {
    ResidenceTable& table = out.tables[key];
    for (const auto& [type, locations] : types) {
      auto& v = table[type];
      double finds = 0;
      for (const auto& [location, c] : locations) finds += static_cast<double>(c.second);
      const double places = static_cast<double>(locations.size());
      for (const auto& [location, c] : locations) {
        v.push_back(
            {location, c.first, c.second, (static_cast<double>(c.second) + 1) / (finds + places)});
      }
      sort_priors(v);
    }
  }
  return out;
}

std::vector<ResidencePrior> ResidencePriors::lookup(
    const std::string& object_type, const std::map<std::string, std::string>& situation) const {
  for (const auto& s : options.situation_parameters) {
    auto v = situation.find(s);
    if (v == situation.end()) continue;
    auto t = tables.find(s + "=" + v->second);
    if (t == tables.end()) continue;
    auto found = t->second.find(object_type);
    if (found != t->second.end()) return found->second;
  }
  auto general = tables.find("");
  if (general == tables.end()) return {};
  auto found = general->second.find(object_type);
  return found == general->second.end() ? std::vector<ResidencePrior>{} : found->second;
}

nlohmann::json ResidencePriors::to_json() const {
  nlohmann::json tables_json = nlohmann::json::object();
  for (const auto& [key, table] : tables) {
    nlohmann::json types = nlohmann::json::object();
    for (const auto& [type, priors] : table) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& p : priors) {
        list.push_back({{"location", p.location},
                        {"searches", p.searches},
                        {"found", p.found},
                        {"probability", p.probability}});
      }
      types[type] = std::move(list);
    }
    tables_json[key] = std::move(types);
  }
  return {{"format", kFormat},
          {"version", kVersion},
          {"search_task", options.search_task},
          {"type_parameter", options.type_parameter},
          {"location_parameter", options.location_parameter},
          {"situation_parameters", options.situation_parameters},
          {"tables", std::move(tables_json)}};
}

ResidencePriors ResidencePriors::from_json(const nlohmann::json& json) {
  using namespace internal;
  if (!json.is_object() || json.value("format", "") != kFormat) {
    throw std::invalid_argument(std::string("format: expected \"") + kFormat + "\"");
  }
  if (integer_field(json, "version", "") > kVersion) {
    throw std::invalid_argument("version: newer than this autoexp reads");
  }
  ResidencePriors out;
  out.options.search_task = string_field(json, "search_task", "");
  out.options.type_parameter = string_field(json, "type_parameter", "");
  out.options.location_parameter = string_field(json, "location_parameter", "");
  out.options.situation_parameters.clear();
  for (const auto& s : array_field(json, "situation_parameters", "")) {
    if (!s.is_string()) throw std::invalid_argument("situation_parameters: expected strings");
    out.options.situation_parameters.push_back(s.get<std::string>());
  }
  const auto& tables = field(json, "tables", "");
  if (!tables.is_object()) throw std::invalid_argument("tables: expected an object");
  for (const auto& [key, types] : tables.items()) {
    if (!types.is_object()) throw std::invalid_argument("tables." + key + ": expected an object");
    for (const auto& [type, list] : types.items()) {
      const std::string where = "tables." + key + "." + type;
      if (!list.is_array()) throw std::invalid_argument(where + ": expected an array");
      auto& v = out.tables[key][type];
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string w = where + "[" + std::to_string(i) + "]";
        v.push_back({string_field(list[i], "location", w), integer_field(list[i], "searches", w),
                     integer_field(list[i], "found", w), number_field(list[i], "probability", w)});
      }
    }
  }
  out.tables[""];
  return out;
}

}  // namespace autoexp::learners
