// Residence priors (thesis 7.2: "was the object found in the past? search there again"):
// per object type, and per object type within a situation (e.g. the meal), how often each
// location was searched and how often the object was found there, with a Laplace-smoothed
// probability that orders the next search.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"

namespace autoexp::learners {

/// Which contexts are searches and which parameters name the object type and the place.
struct ResidenceOptions {
  std::string search_task = "InspectingLocation";  ///< one context per place searched
  std::string type_parameter = "object-type";
  std::string location_parameter = "location";
  /// Inherited or own nominal parameters that make a situation (each gives its own table
  /// "PARAM=VALUE"); absent ones are simply not counted there.
  std::vector<std::string> situation_parameters = {"meal"};
};

/// One location of an object type.
struct ResidencePrior {
  std::string location;
  std::int64_t searches = 0;  ///< contexts of search_task for this type at this location
  std::int64_t found = 0;     ///< ... that succeeded (the object was there)
  /// (found + 1) / (finds of the type + locations searched for it): the Laplace-smoothed
  /// share of the type's finds made here, i.e. the probability that it is here (a ratio
  /// found / searches would favour places searched last, after the likely ones failed).
  double probability = 0;
};

/// The priors of one situation key ("" = all episodes, else "PARAM=VALUE").
using ResidenceTable = std::map<std::string, std::vector<ResidencePrior>>;  // type → best first

/// Residence priors of an archive.
struct ResidencePriors {
  ResidenceOptions options;
  /// Situation key → table; "" always present.
  std::map<std::string, ResidenceTable> tables;

  /// The locations for `object_type`, best first: the situation's table when it knows the
  /// type, else the general one; empty when the type was never searched.
  std::vector<ResidencePrior> lookup(const std::string& object_type,
                                     const std::map<std::string, std::string>& situation) const;

  /// {"format": "autoexp-residence-priors", "version": 1, ...}
  nlohmann::json to_json() const;
  /// Throws std::invalid_argument naming the bad field.
  static ResidencePriors from_json(const nlohmann::json& json);
};

/// Counts the searches of `set`. Sorted by probability (descending), then location name.
ResidencePriors learn_residence_priors(const ExperienceSet& set,
                                       const ResidenceOptions& options = {});

}  // namespace autoexp::learners
