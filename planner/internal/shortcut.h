// Bounded, seeded path shortening for OMPL geometric paths: OMPL's PathSimplifier draws from
// its own global-seeded generator and, without a budget, costs several times the planning
// time (PLATFORM-NOTES), so this does a fixed number of random shortcut attempts instead.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "learners/random.h"

namespace autoexp::planner::internal {

/// Greedily drops vertices that can be skipped from the start, then tries `iterations` random
/// shortcuts between two points of the path (each checked with si->checkMotion). The path
/// stays valid at the space information's resolution and never gets longer.
void shortcut_path(const ompl::base::SpaceInformationPtr& si, ompl::geometric::PathGeometric& path,
                   Rng& rng, int iterations);

}  // namespace autoexp::planner::internal
