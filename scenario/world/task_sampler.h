// Table-setting problems and their fetch-and-place tasks (thesis 7.1): a problem is who
// attends which meal on which day; the knowledge base turns it into tasks "object designator
// -> destination location designator" (Table 7.1). Problems are sampled by the rules of
// Algorithm 7.11 as the thesis states them (sampler.yaml explains the difference to the
// printed algorithm), or taken from the task variance.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "learners/random.h"
#include "scenario/knowledge/knowledge.h"

namespace autoexp::scenario {

/// A table-setting problem.
struct Problem {
  std::vector<std::string> attendants;  ///< in the order of sampler.yaml `guests`
  std::string day;                      ///< monday .. sunday
  std::string meal;                     ///< breakfast, lunch, dinner
  std::string table = "meal_table";     ///< the table being set (furniture.yaml `tables`)
};

/// (an object (:type "Plate")): what to fetch.
struct ObjectDesignator {
  std::string type;   ///< object type, e.g. "butter_knife"
  std::string label;  ///< designator type, e.g. "ButterKnife"
};

/// Where to put it: a seat's region(s) on a table, or anywhere free on that table.
struct LocationDesignator {
  std::string table;                 ///< e.g. "meal_table"
  std::string seat;                  ///< seat site, e.g. "meal_table_seat_1"
  std::string person;                ///< whose seat it is
  std::vector<std::string> regions;  ///< e.g. {"right", "behind"}; empty when `anywhere`
  bool anywhere = false;             ///< "unmentioned objects can go anywhere free"
};

/// One fetch-and-place task: (achieve '(object-placed-at ,obj ,loc)).
struct Task {
  ObjectDesignator object;
  LocationDesignator destination;
};

/// Bad problem input (unknown person, day, meal or table), naming the field and what was
/// expected.
class ProblemError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Draws a problem: day and meal uniformly, then the guests by the stated rules (never
/// together at the never-together meals, together with the day type's meet probability,
/// otherwise one guest uniformly; never nobody).
Problem sample_problem(const KnowledgeBase& kb, Rng& rng);

/// The problem of an episode's task variance (the experiment's `attendants` list,
/// `dayoftheweek`, `mealtime`; optional `meal-table`). Missing parts are sampled as in
/// sample_problem (the guests by the rules for the given day and meal). Throws ProblemError
/// naming the variance field for unknown values.
Problem problem_from_variance(const KnowledgeBase& kb, const nlohmann::json& variance, Rng& rng);

/// Checks a problem against the knowledge base; throws ProblemError.
void validate_problem(const KnowledgeBase& kb, const Problem& problem);

/// The fetch-and-place tasks of a problem, attendant by attendant in the order of their
/// dishes' tableware; shared types (muesli box, milk box) once per table. Someone who eats
/// out gets no tasks.
std::vector<Task> tasks_for(const KnowledgeBase& kb, const Problem& problem);

/// The designator notation of thesis Table 7.1, e.g.
/// (an object (:type "Plate")) and (a location (:centerof :seat) (:seat "...") ...).
std::string to_string(const ObjectDesignator& object);
std::string to_string(const LocationDesignator& location);

/// JSON forms (keys sorted by nlohmann::json).
nlohmann::json to_json(const Problem& problem);
nlohmann::json to_json(const Task& task);
nlohmann::json to_json(const Problem& problem, const std::vector<Task>& tasks);

}  // namespace autoexp::scenario
