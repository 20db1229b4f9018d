// The generalized task tree of thesis Algorithm 5.3: every memory's task tree merged under a
// common root ("Toplevel"), children keyed by task type along the path from the root, so
// that one node stands for every context reached by the same path of task types. Each node
// keeps its RTP/outcome collection — per individual (context) the active parameters, those
// handed down from ancestors included, its outcome class and duration — and the statistics
// Algorithm 5.6 needs to combine a node's prediction with its children's.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"
#include "learners/parameter_values.h"

namespace autoexp::learners {

/// The task name of the common root of Algorithm 5.3.
inline constexpr const char* kGeneralizedRoot = "Toplevel";

/// Count, mean, sample standard deviation, min and max of durations (simulated seconds).
struct DurationStats {
  std::int64_t n = 0;
  double mean = 0, sd = 0, min = 0, max = 0;
};

/// One recorded context at a node.
struct Individual {
  std::int64_t episode = 0;        ///< em_episodes.id
  std::int64_t context = 0;        ///< context id in that memory
  std::string outcome;             ///< "Success" or the failure class
  std::optional<double> duration;  ///< simulated seconds
  std::vector<Feature> values;     ///< one per GttNode::columns entry
};

/// A node of the generalized task tree.
struct GttNode {
  std::string task_type;          ///< "" at the root
  std::vector<std::string> path;  ///< task types from the top down to this node (inclusive)
  std::int64_t instances = 0;     ///< contexts at this node (the root: memories)
  std::map<std::string, std::int64_t> outcomes;  ///< outcome class → contexts
  DurationStats duration;
  /// How optional the node is (0..1): of the parent node's instances that ran this node or
  /// succeeded without it, the share that ran it. Parent instances that failed without
  /// running it (they failed before getting here) do not count. Top-level nodes: the share
  /// of memories that ran them.
  double presence = 1;
  /// Where the node runs among its siblings: the mean sibling index of its contexts (the
  /// order in which predict() treats children as a sequence).
  double order = 0;
  /// Per failure class f: share of this node's f-outcomes after which the parent context
  /// ended with f too (the failure escalated instead of being handled).
  std::map<std::string, double> escalation;
  /// Per failure class f: share of this node's f-outcomes that were thrown in the context
  /// itself (not propagated from a failed child).
  std::map<std::string, double> origin;
  /// Feature names of the individuals' values, sorted.
  std::vector<std::string> columns;
  std::vector<Individual> individuals;
  /// The children in execution order (by `order`, then type).
  std::vector<const GttNode*> ordered_children() const;
  /// Children by task type.
  std::map<std::string, std::unique_ptr<GttNode>> children;

  /// The child of type `task_type`, or nullptr.
  const GttNode* child(const std::string& task_type) const;
  /// The features of individual `i` by name (missing values left out).
  FeatureRow features(std::size_t i) const;
  /// Number of nodes in this subtree (itself included).
  std::size_t size() const;
};

/// The tree over a set of memories.
class GeneralizedTaskTree {
 public:
  GeneralizedTaskTree();
  /// Algorithm 5.3 over every finished context of `set`.
  static GeneralizedTaskTree build(const ExperienceSet& set);

  const GttNode& root() const { return *root_; }
  /// The node reached by `path` of task types from the top, or nullptr.
  const GttNode* find(std::span<const std::string> path) const;
  /// Every node of type `task_type`, in depth-first order.
  std::vector<const GttNode*> nodes_of(const std::string& task_type) const;
  /// Every task type in the tree, sorted.
  std::vector<std::string> task_types() const;

  /// The tree as JSON ({"format": "autoexp-task-tree", "version": 1, "root": ...}); with
  /// `max_individuals` > 0 each node keeps an evenly spaced subset of that many individuals
  /// (the ones ExpectationModel::predict uses with the same limit), its counts stay whole.
  nlohmann::json to_json(std::size_t max_individuals = 0) const;
  /// Reads to_json's output; throws std::invalid_argument naming the bad field.
  static GeneralizedTaskTree from_json(const nlohmann::json& json);

 private:
  std::unique_ptr<GttNode> root_;
};

}  // namespace autoexp::learners
