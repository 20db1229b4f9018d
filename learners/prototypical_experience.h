// Prototypical Experiences (thesis 5.5.2, Algorithm 5.8): every memory's task tree folded into
// one tree of task types per level — each level a chain of nodes in execution order, a node
// per task type (its first occurrence in a parent context counts), with its invocations
// (parameters), outcomes and durations — marked optional where execution sometimes went on
// without it; the 2^optional paths reconstructed from it, ranked by Table 5.3's metrics
// (OSPT, PSPT: sums of the leaves' duration confidence bounds of Equation 5.10; LPFO: the
// largest failure share of a step).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"

namespace autoexp::learners {

/// Equation 5.10: the confidence interval of the mean of `samples` (simulated seconds),
/// z = z_{1−α/2}, with the finite-population correction (1 − n/N) when `population` N is
/// given (N ≥ n, in floating point — the original tool's integer arithmetic is what made its
/// intervals zero-width); without it N is unbounded. Fewer than two samples: [mean, mean].
std::pair<double, double> confidence_interval(const std::vector<double>& samples, double z = 1.96,
                                              std::optional<double> population = std::nullopt);

/// One node of a Prototypical Experience.
struct PeNode {
  int id = 0;             ///< depth-first pre-order number (the root is -1)
  std::string task_type;  ///< "" at the root
  std::int64_t instances = 0;
  std::map<std::string, std::int64_t> outcomes;  ///< "Success" or failure class → count
  std::vector<double> durations;                 ///< simulated seconds, per instance
  /// Per instance: its parameters (name → value as text).
  std::vector<std::map<std::string, std::string>> invocations;
  bool optional = false;  ///< its predecessor (or parent) sometimes ran without it
  bool terminal = false;  ///< sometimes nothing followed it on its level (and no children)
  bool start = false;     ///< sometimes first on its level
  std::pair<double, double> duration_ci{0, 0};    ///< Equation 5.10 (seconds)
  std::vector<std::unique_ptr<PeNode>> children;  ///< the level below, in execution order

  /// Contexts of this node, (em episode, context id) — for optionality.
  std::set<std::pair<std::int64_t, std::int64_t>> contexts;
  /// Parent contexts that ran this node.
  std::set<std::pair<std::int64_t, std::int64_t>> parents;

  /// Failures / instances (0 without instances).
  double failure_rate() const;
  /// The child of type `task_type`, or nullptr.
  const PeNode* child(const std::string& task_type) const;
};

/// A path reconstructed from the PE: which optional nodes it keeps.
struct PePath {
  std::vector<int> skipped;  ///< ids of the optional nodes left out
  std::vector<int> steps;    ///< ids of the nodes kept, in pre-order
  double ospt = 0;           ///< sum of the kept leaves' lower duration bounds (s)
  double pspt = 0;           ///< ... upper bounds (s)
  double lpfo = 0;           ///< largest failure rate of a kept node
  bool seen = false;         ///< some source memory ran exactly these nodes
};

/// How to build and rank.
struct PeOptions {
  double z = 1.96;  ///< z_{1−α/2} of Equation 5.10 (α = 5 %)
  /// Equation 5.10's N: the number of contexts of the node's task type in the source
  /// memories (true), or unbounded (false, the default: a node that holds every context of
  /// its type, n = N, would get a zero-width interval although the next execution's duration
  /// is as uncertain as ever).
  bool finite_population = false;
  std::size_t max_optional = 16;  ///< paths are enumerated over at most this many
};

/// A Prototypical Experience.
class PrototypicalExperience {
 public:
  /// Algorithm 5.8 over the memories of `set`: every top-level context is one raw experience.
  static PrototypicalExperience build(const ExperienceSet& set, const PeOptions& options = {});

  const PeNode& root() const { return *root_; }
  /// Node by id (nullptr when unknown).
  const PeNode* node(int id) const;
  /// Number of optional nodes.
  std::size_t optional_count() const;
  /// Every path (2^optional, at most 2^max_optional), ranked OSPT then LPFO then PSPT.
  const std::vector<PePath>& paths() const { return paths_; }

  /// {"format": "autoexp-prototypical-experience", "version": 1, "root": ..., "paths": ...}
  /// with at most `max_paths` ranked paths.
  nlohmann::json to_json(std::size_t max_paths = 64) const;

 private:
  std::unique_ptr<PeNode> root_;
  std::vector<const PeNode*> by_id_;
  std::vector<PePath> paths_;
};

/// Table 5.3's ranking for one optional step, as the plans ask it while running (a PE
/// strategy such as leaving a container open): in `pe` (PrototypicalExperience::to_json), the
/// node reached from the root by the task types of `chain` (outermost first; each the first
/// child of that type). Its parent's subtree is ranked with and without it — OSPT, then
/// LPFO, then PSPT, as the paths are — and the answer is true when leaving it out ranks
/// better, false when keeping it ranks as well or better, nullopt when `chain` names no node
/// or one that is not optional (the robot never went on without it).
std::optional<bool> skipping_ranks_better(const nlohmann::json& pe,
                                          const std::vector<std::string>& chain);

}  // namespace autoexp::learners
