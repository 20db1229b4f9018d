// The learning curve of a campaign as numbers (issue 8's result): per batch (the model version
// the episodes ran with) success rate, share of tasks placed, failures per episode and
// simulated duration with 95% intervals; and the control episodes of every later batch
// against the batch-0 episodes they re-run (same seed and variance), pair by pair.
#pragma once

#include <string>
#include <vector>

#include "experimenter/ask_archive.h"
#include "experimenter/report_svg.h"

namespace CLI {
class App;
}

namespace autoexp::experimenter {

/// One batch's (or its control episodes') figures.
struct BatchFigures {
  std::string batch;     ///< "batch 0" or the model version
  bool control = false;  ///< the batch's control episodes only
  long long episodes = 0;
  Estimate success;       ///< rate of episodes whose table was set
  Estimate tasks_placed;  ///< rate over all tasks of the batch
  Estimate failures;      ///< failures per episode (all classes)
  Estimate duration;      ///< simulated seconds per episode
};

/// Control episodes of a batch paired with the batch-0 episodes they re-run.
struct MatchedFigures {
  std::string batch;
  long long pairs = 0;
  Estimate failures_before, failures_after;  ///< per episode: batch 0, this batch
  Estimate duration_before, duration_after;  ///< simulated s
  Estimate placed_before, placed_after;      ///< share of tasks placed
  Estimate failures_change;  ///< mean paired difference (after - before) per episode
  Estimate duration_change;  ///< mean paired difference, s
  Estimate placed_change;    ///< mean paired difference of the share of tasks placed
};

/// Issue 8's bar for one batch against batch 0 on matched tasks: failures per episode at
/// most 50 %, simulated duration at most 80 % (each with a paired interval that excludes 0),
/// the share of tasks placed higher with intervals that do not overlap. One line each.
std::vector<std::string> bar_verdict(const MatchedFigures& matched);

struct LearningCurve {
  std::vector<BatchFigures> batches;    ///< batch order, then control rows
  std::vector<MatchedFigures> matched;  ///< one per later batch with control episodes
};

/// The curve over a campaign's episodes (only finished runs count).
LearningCurve learning_curve(const std::vector<EpisodeInfo>& episodes);

/// Plain-text tables of the curve.
std::string format_learning_curve(const LearningCurve& curve);

/// `autoexp learning-curve --archive A [--campaign ID]`.
void add_learning_curve_command(CLI::App& app);

}  // namespace autoexp::experimenter
