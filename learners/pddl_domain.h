// PDDL actions learned from the task trees (thesis 5.7): the platform's primitive actions
// (learners/pddl_primitives.json: navigate, perceive, grasp, put down, ...) composed along the
// generalized task tree into constructed actions (fetch, place, fetch-and-place, ...): a
// constructed action runs its usual children in execution order, its parameters are theirs,
// its preconditions those of its steps not established by earlier steps, its effects the
// net effect of the sequence. Control-flow contexts (WithFailureHandling) are transparent.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/generalized_task_tree.h"

namespace autoexp::learners {

/// One PDDL action.
struct PddlAction {
  std::string name;                       ///< lower-case, '-' separated ("fetching-an-object")
  std::string task_type;                  ///< the task context type it stands for
  std::vector<std::string> parameters;    ///< "?obj", ... (sorted)
  std::vector<std::string> precondition;  ///< literals "(p ?x)" / "(not (p ?x))"
  std::vector<std::string> effect;
  std::vector<std::string> steps;  ///< constructed: the actions it runs, in order
  bool primitive = false;
  std::int64_t instances = 0;  ///< contexts of the node it was learned from
};

/// The primitive library (parsed from JSON in learners/pddl_primitives.json's format).
struct PddlPrimitives {
  std::map<std::string, std::string> types;   ///< variable → PDDL type
  std::vector<std::string> ignored;           ///< control-flow task types
  std::map<std::string, PddlAction> actions;  ///< by task type
  /// Children that run in fewer than this share of their parent's instances are left out.
  double min_presence = 0.5;

  /// The built-in library of the tablesetter platform.
  static PddlPrimitives builtin();
  /// Throws std::invalid_argument naming the bad field.
  static PddlPrimitives from_json(const nlohmann::json& json);
};

/// A learned domain.
struct PddlDomain {
  std::string name;
  std::map<std::string, std::string> types;
  std::vector<PddlAction> actions;  ///< primitives used, then constructed ones, by name

  /// The domain file text.
  std::string to_pddl() const;
};

/// Learns the constructed actions of `tree` (one per task type, from its most frequent node).
PddlDomain learn_pddl_domain(const GeneralizedTaskTree& tree, const PddlPrimitives& primitives,
                             const std::string& name = "autoexp-learned");

}  // namespace autoexp::learners
