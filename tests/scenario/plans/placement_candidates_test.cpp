// Placement candidates of the decision sources: the region's draws, then a grid over it that
// finds the room the draws missed.
#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/plans/decision_sources.h"

using namespace autoexp;
using namespace autoexp::scenario;
using namespace autoexp::scenario::plans;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase k = KnowledgeBase::load(KnowledgeBase::default_dir());
  return k;
}

}  // namespace

TEST_CASE("placements: a region covered but for a small patch gives a spot in the patch",
          "[plans][placements]") {
  const auto none = load_experience_models({});
  Rng rng(5);
  DecisionSources decisions(kb(), *none, rng);
  const Interval x{-0.10, 0.10}, y{-0.15, 0.15};
  // Everything is taken but a patch of 3 mm around (0.07, -0.11): 24 uniform draws over the
  // 0.2 x 0.3 m region miss it (each hits with p < 0.0005).
  auto free = [](const PlacementCandidate& c) {
    return std::hypot(c.x - 0.07, c.y + 0.11) <= 0.003;
  };
  Lazy<PlacementCandidate> spots =
      decisions.placements(Designator::location({}), "cup", x, y, {}).filter(free);
  REQUIRE(spots.has_solutions());
  const PlacementCandidate spot = spots.next_solution();
  CHECK(free(spot));
  CHECK(spot.x >= x.first);
  CHECK(spot.x <= x.second);
}

TEST_CASE("placements: the grid's successive spots lie apart where there is room",
          "[plans][placements]") {
  const auto none = load_experience_models({});
  Rng rng(5);
  DecisionSources decisions(kb(), *none, rng);
  const Interval x{0.0, 0.16}, y{0.0, 0.16};
  Lazy<PlacementCandidate> all = decisions.placements(Designator::location({}), "cup", x, y, {});
  std::vector<PlacementCandidate> grid;
  int taken = 0;
  while (all.has_solutions()) {
    const PlacementCandidate c = all.next_solution();
    if (++taken > decisions.config().placement_samples) grid.push_back(c);
  }
  CHECK(grid.size() == 17 * 17);  // every 1 cm point once
  // The 8 cm lattice first (9 points), nearest the centre first: the centre itself.
  REQUIRE(grid.size() > 9);
  CHECK(std::abs(grid[0].x - 0.08) < 1e-9);
  CHECK(std::abs(grid[0].y - 0.08) < 1e-9);
  for (int i = 1; i < 9; ++i) {
    CHECK(std::hypot(grid[i].x - grid[i - 1].x, grid[i].y - grid[i - 1].y) >= 0.08 - 1e-9);
  }
}

TEST_CASE("placements: the draws carry the yaw the object is held at", "[plans][placements]") {
  // The expectation model is asked about each spot at the yaw the object will be put down
  // with (a knife lies across the seat), not at a yaw of 0.
  const auto none = load_experience_models({});
  Rng rng(5);
  DecisionSources decisions(kb(), *none, rng);
  Lazy<PlacementCandidate> spots = decisions.placements(
      Designator::location({{"held-yaw", 1.2}}), "butter_knife", {-0.06, 0.06}, {0.17, 0.26}, {});
  for (int i = 0; i < decisions.config().placement_samples; ++i) {
    REQUIRE(spots.has_solutions());
    CHECK(spots.next_solution().yaw == Approx(1.2));
  }
}
