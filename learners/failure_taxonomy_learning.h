// Learned failure handling mapped onto the global failure taxonomy (thesis 6.1.2, 6.1.3;
// issue 8): every episode records the taxonomy it saw (metadata "failure-taxonomy": nodes by
// parent task, failed task, failure class and details, with per strategy how often it was
// tried there and how often the retried task then succeeded). The learner merges those by
// node path and maps a strategy onto a details node where experience decides:
//  - several strategies were tried there: the one that recovered best of those tried often
//    enough to judge;
//  - every strategy judged there failed to recover: one not judged yet; else, where the
//    construct that tried them was left by a failure after (nearly) every try anyway (in
//    memories that do not count that: where the retries mostly failed at the same node
//    again), "escalate", so the plan hands the failure to its parent at once instead of a
//    futile retry (looking again at a place where the object never turned up on a second
//    look, one more base pose where no base pose ever reached the object, searching the
//    whole kitchen for a second milk box). Escalating closes a way out for a whole model
//    version, so it takes evidence: the one-sided 95 % Wilson bound of the share of tries
//    that the construct survived must lie below hopeless_rate (16 tries at least when it
//    never survived one; two rescues in 30 tries are worth keeping: a second plate fetched
//    after the first one's carry failed). A strategy that ever recovered at the node is never
//    escalated away (looking again found the plate 4 times in 68 at the island; without the
//    second look the search went through the whole kitchen and the task was lost), nor is a
//    construct that survived its retries (gave the task up, say).
// Unseen nodes keep the plans' own handlers: the search space is not closed for them.
#pragma once

#include <nlohmann/json.hpp>

#include "learners/experience_source.h"

namespace autoexp::learners {

/// When the evidence of a node decides its strategy.
struct TaxonomyLearningOptions {
  long min_tries = 6;         ///< tries of a strategy at a node before it is judged
  double futile_rate = 0.15;  ///< Laplace recovery rate (r+1)/(t+2) below which it is futile
  /// Share of tries after which the construct did not let a failure out (its one-sided
  /// upper confidence bound, at hopeless_z) below which escalating at once loses (almost)
  /// nothing.
  double hopeless_rate = 0.15;
  double hopeless_z = 1.6448536269514722;  ///< one-sided 95 %
};

/// The merged taxonomy with learned strategies, in the plans' format
/// (scenario/plans/failure_taxonomy.h: {"format": "autoexp-failure-taxonomy", "version": 1,
/// "nodes": [...]}) — nodes numbered in first-seen order over the memories (deterministic),
/// counts summed, "strategy" the learned mapping or null. Memories without a recorded
/// taxonomy are skipped; a malformed one throws ExperienceError naming the episode.
nlohmann::json learn_failure_taxonomy(const ExperienceSet& set,
                                      const TaxonomyLearningOptions& options = {});

}  // namespace autoexp::learners
