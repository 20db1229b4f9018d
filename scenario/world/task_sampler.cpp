// Sampling table-setting problems by the stated rules of thesis 7.1 and turning them into
// fetch-and-place tasks with the knowledge base (Tables 1.1, 1.2, 7.1).
#include "scenario/world/task_sampler.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace autoexp::scenario {
namespace {

std::string list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) {
    if (!out.empty()) out.append(", ");
    out.append(i);
  }
  return out;
}

bool contains(const std::vector<std::string>& items, const std::string& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

template <typename T>
const T& pick(const std::vector<T>& items, Rng& rng) {
  return items[static_cast<std::size_t>(
      rng.uniform_int(0, static_cast<std::int64_t>(items.size()) - 1))];
}

/// The guests of a meal by the stated rules.
std::vector<std::string> sample_guests(const KnowledgeBase& kb, const std::string& day,
                                       const std::string& meal, Rng& rng) {
  const SamplerRules& rules = kb.sampler_rules();
  const std::string& day_type = kb.day_type(day);
  const bool never =
      std::any_of(rules.never_together.begin(), rules.never_together.end(),
                  [&](const auto& p) { return p.first == day_type && p.second == meal; });
  if (!never && rules.guests.size() > 1) {
    const double p =
        day_type == "weekend" ? rules.meet_probability_weekend : rules.meet_probability_workday;
    if (rng.bernoulli(p)) return rules.guests;
  }
  return {pick(rules.guests, rng)};
}

}  // namespace

Problem sample_problem(const KnowledgeBase& kb, Rng& rng) {
  const SamplerRules& rules = kb.sampler_rules();
  Problem p;
  p.day = pick(rules.days, rng);
  p.meal = pick(rules.meals, rng);
  p.attendants = sample_guests(kb, p.day, p.meal, rng);
  p.table = rules.table;
  return p;
}

void validate_problem(const KnowledgeBase& kb, const Problem& p) {
  const SamplerRules& rules = kb.sampler_rules();
  if (!contains(rules.days, p.day)) {
    throw ProblemError(
        fmt::format("day '{}' is unknown; expected one of {}", p.day, list(rules.days)));
  }
  if (!contains(rules.meals, p.meal)) {
    throw ProblemError(
        fmt::format("meal '{}' is unknown; expected one of {}", p.meal, list(rules.meals)));
  }
  if (p.attendants.empty()) {
    throw ProblemError("no attendants; expected at least one of " + list(kb.persons()));
  }
  std::set<std::string> seen;
  for (const auto& a : p.attendants) {
    if (!contains(kb.persons(), a)) {
      throw ProblemError(
          fmt::format("attendant '{}' is unknown; expected one of {}", a, list(kb.persons())));
    }
    if (!seen.insert(a).second) throw ProblemError("attendant '" + a + "' is listed twice");
  }
  if (!contains(kb.tables(), p.table)) {
    throw ProblemError(
        fmt::format("table '{}' is unknown; expected one of {}", p.table, list(kb.tables())));
  }
  const Table& table = kb.table(p.table);
  for (const auto& a : p.attendants) {
    if (kb.seat_number(a) >= static_cast<int>(table.seats.size())) {
      throw ProblemError(
          fmt::format("{}'s seat {} does not exist at table {}", a, kb.seat_number(a), p.table));
    }
  }
}

Problem problem_from_variance(const KnowledgeBase& kb, const nlohmann::json& variance, Rng& rng) {
  if (!variance.is_object()) throw ProblemError("variance: expected a JSON object");
  const SamplerRules& rules = kb.sampler_rules();
  auto text = [&](const char* key) -> std::string {
    const auto& v = variance.at(key);
    if (!v.is_string()) {
      throw ProblemError(fmt::format("variance.{}: expected a string, got {}", key, v.dump()));
    }
    return v.get<std::string>();
  };
  Problem p;
  p.table = rules.table;
  p.day = variance.contains("dayoftheweek") ? text("dayoftheweek") : pick(rules.days, rng);
  p.meal = variance.contains("mealtime") ? text("mealtime") : pick(rules.meals, rng);
  if (variance.contains("meal-table")) p.table = text("meal-table");
  if (!contains(rules.days, p.day)) {
    throw ProblemError(fmt::format("variance.dayoftheweek: '{}' is unknown; expected one of {}",
                                   p.day, list(rules.days)));
  }
  if (!contains(rules.meals, p.meal)) {
    throw ProblemError(fmt::format("variance.mealtime: '{}' is unknown; expected one of {}", p.meal,
                                   list(rules.meals)));
  }
  if (variance.contains("attendants")) {
    const auto& a = variance.at("attendants");
    if (!a.is_array()) {
      throw ProblemError("variance.attendants: expected a list of persons, got " + a.dump());
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string() || !contains(kb.persons(), a[i].get<std::string>())) {
        throw ProblemError(
            fmt::format("variance.attendants[{}]: {} is not a person; expected one "
                        "of {}",
                        i, a[i].dump(), list(kb.persons())));
      }
    }
    // in the order of the guests list (then any other person), each once
    std::vector<std::string> order = rules.guests;
    for (const auto& person : kb.persons()) {
      if (!contains(order, person)) order.push_back(person);
    }
    for (const auto& g : order) {
      if (std::any_of(a.begin(), a.end(),
                      [&](const nlohmann::json& v) { return v.get<std::string>() == g; })) {
        p.attendants.push_back(g);
      }
    }
    if (p.attendants.empty()) {
      throw ProblemError("variance.attendants: empty; expected at least one of " +
                         list(kb.persons()));
    }
  } else {
    p.attendants = sample_guests(kb, p.day, p.meal, rng);
  }
  try {
    validate_problem(kb, p);
  } catch (const ProblemError& e) {
    throw ProblemError(std::string("variance: ") + e.what());
  }
  return p;
}

std::vector<Task> tasks_for(const KnowledgeBase& kb, const Problem& problem) {
  validate_problem(kb, problem);
  const Table& table = kb.table(problem.table);
  std::vector<Task> tasks;
  std::set<std::string> shared_done;
  for (const auto& person : problem.attendants) {
    const std::string& seat = table.seats[static_cast<std::size_t>(kb.seat_number(person))];
    for (const auto& type : kb.objects_for(person, problem.day, problem.meal)) {
      const ObjectType& t = kb.object_type(type);
      if (t.shared && !shared_done.insert(type).second) continue;
      Task task;
      task.object = {type, t.label};
      task.destination.table = problem.table;
      task.destination.seat = seat;
      task.destination.person = person;
      task.destination.regions = kb.seat_places(type);
      task.destination.anywhere = kb.goes_anywhere(type);
      tasks.push_back(task);
    }
  }
  return tasks;
}

std::string to_string(const ObjectDesignator& object) {
  return fmt::format("(an object (:type \"{}\"))", object.label);
}

std::string to_string(const LocationDesignator& location) {
  std::string out = "(a location";
  if (location.anywhere) {
    out += " (:free :table)";
  }
  for (const auto& r : location.regions) {
    if (r == "center") {
      out += " (:centerof :seat)";
    } else if (r == "left") {
      out += " (:leftof :seat)";
    } else if (r == "right") {
      out += " (:rightof :seat)";
    } else if (r == "behind") {
      out += " (:behind :seat)";
    } else if (r == "front") {
      out += " (:infrontof :seat)";
    } else {
      out += fmt::format(" (:{} :seat)", r);
    }
  }
  out += fmt::format(" (:seat \"{}\") (:for \"{}\") (:on \"{}\"))", location.seat, location.person,
                     location.table);
  return out;
}

nlohmann::json to_json(const Problem& problem) {
  return {{"attendants", problem.attendants},
          {"day", problem.day},
          {"meal", problem.meal},
          {"table", problem.table}};
}

nlohmann::json to_json(const Task& task) {
  return {{"object", {{"type", task.object.type}, {"label", task.object.label}}},
          {"destination",
           {{"table", task.destination.table},
            {"seat", task.destination.seat},
            {"person", task.destination.person},
            {"regions", task.destination.regions},
            {"anywhere", task.destination.anywhere}}}};
}

nlohmann::json to_json(const Problem& problem, const std::vector<Task>& tasks) {
  nlohmann::json out = to_json(problem);
  out["tasks"] = nlohmann::json::array();
  for (const auto& t : tasks) out["tasks"].push_back(to_json(t));
  return out;
}

}  // namespace autoexp::scenario
