// Seeded random shortcutting with an iteration budget.
#include "planner/internal/shortcut.h"

#include <vector>

namespace autoexp::planner::internal {
namespace ob = ompl::base;

namespace {

// Greedy pass: from each kept vertex, jump to the farthest vertex it connects to directly.
void drop_vertices(const ob::SpaceInformationPtr& si, ompl::geometric::PathGeometric& path) {
  std::vector<ob::State*>& states = path.getStates();
  if (states.size() < 3) return;
  std::vector<ob::State*> kept{states.front()};
  std::vector<char> keep(states.size(), 0);
  keep.front() = 1;
  std::size_t i = 0;
  while (i + 1 < states.size()) {
    std::size_t j = states.size() - 1;
    while (j > i + 1 && !si->checkMotion(states[i], states[j])) --j;
    keep[j] = 1;
    i = j;
  }
  std::vector<ob::State*> result;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (keep[k])
      result.push_back(states[k]);
    else
      si->freeState(states[k]);
  }
  states = std::move(result);
}

}  // namespace

void shortcut_path(const ob::SpaceInformationPtr& si, ompl::geometric::PathGeometric& path,
                   Rng& rng, int iterations) {
  drop_vertices(si, path);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  for (int it = 0; it < iterations; ++it) {
    std::vector<ob::State*>& states = path.getStates();
    if (states.size() < 3) break;
    // Pick two points on different segments, each at a random fraction of its segment.
    const auto segments = static_cast<std::int64_t>(states.size() - 1);
    std::int64_t s1 = rng.uniform_int(0, segments - 1);
    std::int64_t s2 = rng.uniform_int(0, segments - 1);
    if (s1 == s2) continue;
    if (s1 > s2) std::swap(s1, s2);
    const double t1 = rng.uniform01();
    const double t2 = rng.uniform01();
    si->getStateSpace()->interpolate(states[s1], states[s1 + 1], t1, a);
    si->getStateSpace()->interpolate(states[s2], states[s2 + 1], t2, b);
    const double old_length = si->distance(a, states[s1 + 1]) + si->distance(states[s2], b) + [&] {
      double l = 0.0;
      for (auto k = s1 + 1; k < s2; ++k) l += si->distance(states[k], states[k + 1]);
      return l;
    }();
    if (si->distance(a, b) >= old_length - 1e-9) continue;
    if (!si->checkMotion(a, b)) continue;
    // Replace the vertices strictly between the two points by the two points themselves.
    std::vector<ob::State*> result(states.begin(), states.begin() + s1 + 1);
    result.push_back(si->cloneState(a));
    result.push_back(si->cloneState(b));
    for (auto k = s1 + 1; k <= s2; ++k) si->freeState(states[k]);
    result.insert(result.end(), states.begin() + s2 + 1, states.end());
    states = std::move(result);
  }
  si->freeState(a);
  si->freeState(b);
  drop_vertices(si, path);
}

}  // namespace autoexp::planner::internal
