// The global failure taxonomy (thesis 6.1.2, Figure 6.1): failures organised by the task in
// which they were handled (parent task), the sub-task that failed, the failure class and the
// details valid for it (arm, object type, location). A handling strategy is looked up at the
// matching node, else at its parents; with none, the plan's own handler (or escalation)
// applies. A failure not yet in the taxonomy adds its leaves. Occurrences and, per strategy,
// tries and recoveries are counted, and the whole taxonomy is persisted as JSON so that the
// learning step can map learned strategies onto its nodes.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoexp::scenario::plans {

/// Bad taxonomy input, naming the file (or "taxonomy") and the JSON path of the problem.
class TaxonomyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How often a strategy was tried at a node, how often the retried task then succeeded, how
/// often the retry failed again at the same node (the strategy repeated the failure), and after
/// how many of the tries the failure handling construct still let a failure out (escalated or
/// unhandled): trying the strategy there changed nothing for the enclosing plan.
struct StrategyStats {
  long tried = 0;
  long recovered = 0;
  long repeated = 0;
  long escalated = 0;
};

/// One node. Levels from the root: "parent-task", "failed-task", "failure", "details".
struct TaxonomyNode {
  int id = 0;
  int parent = -1;    ///< -1 for the root
  std::string level;  ///< "root", "parent-task", "failed-task", "failure" or "details"
  std::string value;  ///< task type, failure class, or the details as compact JSON
  std::optional<std::string> strategy;  ///< mapped handling strategy, if any
  long occurrences = 0;                 ///< failures that matched this node (or below)
  std::map<std::string, StrategyStats> strategies;
  std::map<std::string, int> children;  ///< level/value key -> child id
};

/// The taxonomy. Node 0 is the root ("any failed task"). Deterministic: nodes are numbered
/// in creation order, children and strategies are ordered by name.
class FailureTaxonomy {
 public:
  FailureTaxonomy();

  /// The details keys that identify a failure's details node (in this order).
  static const std::vector<std::string>& identifying_details();

  /// Matches a failure and returns its most specific node, adding new leaves for parts not
  /// seen before; counts one occurrence on every node of the path. `details` is the
  /// failure's detail object (only identifying_details() keys are used).
  int observe(const std::string& parent_task, const std::string& failed_task,
              const std::string& failure_class, const nlohmann::json& details);
  /// The node's strategy, else the nearest ancestor's; nullopt when none is mapped.
  std::optional<std::string> strategy_for(int node) const;
  /// Maps `strategy` onto `node` (learned or configured).
  void set_strategy(int node, std::string strategy);
  /// Counts that `strategy` was tried at `node` (and its ancestors).
  void record_try(int node, const std::string& strategy);
  /// Counts that the task retried after `strategy` at `node` then succeeded.
  void record_recovery(int node, const std::string& strategy);
  /// Counts that the task retried after `strategy` at `node` failed at `node` again.
  void record_repeat(int node, const std::string& strategy);
  /// Counts that the construct that tried `strategy` at `node` was left by a failure after all.
  void record_escalation(int node, const std::string& strategy);
  /// Zeroes every node's counts, keeping nodes and mapped strategies: an episode that starts
  /// from a learned taxonomy records only what it saw itself.
  void clear_counts();

  /// The node of a path, or -1. Empty trailing parts stop the walk early.
  int find(const std::string& parent_task, const std::string& failed_task = {},
           const std::string& failure_class = {}, const nlohmann::json& details = nullptr) const;
  const TaxonomyNode& node(int id) const { return nodes_.at(static_cast<std::size_t>(id)); }
  const std::vector<TaxonomyNode>& nodes() const { return nodes_; }

  /// Adds the counts and strategies of `other` (same node paths are merged).
  void merge(const FailureTaxonomy& other);

  /// {"format": "autoexp-failure-taxonomy", "version": 1, "nodes": [{"id", "parent",
  /// "level", "value", "strategy" (null or name), "occurrences", "strategies":
  /// {name: {"tried", "recovered", "repeated", "escalated"}}}]} with nodes in id order.
  nlohmann::json to_json() const;
  /// Inverse of to_json; throws TaxonomyError naming the JSON path ("nodes[3].parent") and
  /// what was expected.
  static FailureTaxonomy from_json(const nlohmann::json& json);
  /// Reads a file written by save(); throws TaxonomyError naming the file.
  static FailureTaxonomy load(const std::filesystem::path& file);
  /// Writes to_json() (indented) to `file`.
  void save(const std::filesystem::path& file) const;

 private:
  int child(int parent, const std::string& level, const std::string& value, bool create);
  int lookup(int parent, const std::string& level, const std::string& value) const;
  std::vector<TaxonomyNode> nodes_;
};

/// The identifying details of a failure as compact JSON text ({} when none).
std::string details_key(const nlohmann::json& details);

}  // namespace autoexp::scenario::plans
