// Tests of planner/astar.h on the shopping-rack domain of thesis 4.5.2 (planner/shopping_rack.h):
// optimality against uniform-cost search, several goals, several solutions in descending
// quality, generic goals, impossible goals and determinism.
#include "planner/astar.h"

#include <catch2/catch.hpp>

#include "planner/shopping_rack.h"

using namespace autoexp::planner;
using namespace autoexp::planner::shopping;

namespace {

// The same domain without a heuristic: plain uniform-cost search, the reference optimum.
struct Blind : Rack {
  using Rack::Rack;
  double heuristic(const State&, const Goal&) const { return 0.0; }
  bool satisfies(const State& s, const Goal& g) const { return Rack::heuristic(s, g) == 0.0; }
};

// Start of Figure 4.12's kind: 3 columns × 4 levels, two objects per shelf, robot at column 0
// with its torso low; cereal and milk on the lower shelves, soap on top.
Rack make_rack() { return Rack(3, 4, 2, {"cereal", "milk", "soap"}); }
State start_state() {
  State s;
  s.objects = {Placement{Placement::kRack, {0, 0}}, Placement{Placement::kRack, {1, 1}},
               Placement{Placement::kRack, {2, 3}}};
  s.base = 0;
  s.torso_high = false;
  return s;
}

}  // namespace

TEST_CASE("planner: A* finds the cheapest re-arrangement (Table 4.4 weights)", "[astar]") {
  const Rack rack = make_rack();
  // Cereal to the top of column 2, soap down to the bottom of column 0.
  Goal goal;
  goal.entries = {{0, 2, 3}, {2, 0, 0}};
  const auto r = astar_search(rack, start_state(), {goal});
  REQUIRE(r.solutions.size() == 1);
  const auto& best = r.solutions[0];
  std::string plan;
  for (const auto& a : best.actions) plan += rack.describe(a) + " ";
  INFO(plan);
  CHECK(rack.satisfies(best.states.back(), goal));
  CHECK(best.states.size() == best.actions.size() + 1);
  // Optimal: equal to uniform-cost search over the same transitions.
  const Blind blind(3, 4, 2, {"cereal", "milk", "soap"});
  const auto reference = astar_search(blind, start_state(), {goal});
  REQUIRE(reference.solutions.size() == 1);
  CHECK(best.cost == Approx(reference.solutions[0].cost));
  CHECK(r.expansions < reference.expansions);  // the heuristic prunes
  // The cost is the sum of the action weights.
  double sum = 0.0;
  const Weights w;
  for (const auto& a : best.actions)
    sum += a.kind == Action::kPick        ? w.pick
           : a.kind == Action::kPlace     ? w.place
           : a.kind == Action::kHandover  ? w.handover
           : a.kind == Action::kMoveTorso ? w.move_torso
                                          : w.move_base;
  CHECK(best.cost == Approx(sum));
}

TEST_CASE("planner: several solutions come in descending quality and differ", "[astar]") {
  const Rack rack = make_rack();
  Goal goal;
  goal.entries = {{1, 0, 1}};  // milk one column to the left
  AStarOptions options;
  options.solutions = 5;
  const auto r = astar_search(rack, start_state(), {goal}, options);
  REQUIRE(r.solutions.size() == 5);
  for (std::size_t i = 0; i + 1 < r.solutions.size(); ++i)
    CHECK(r.solutions[i].cost <= r.solutions[i + 1].cost + 1e-12);
  // The best: reach column 1 with the left hand from base 0, put it on column 0 (2.4).
  CHECK(r.solutions[0].cost == Approx(2.4));
  for (std::size_t i = 0; i < r.solutions.size(); ++i)
    for (std::size_t j = i + 1; j < r.solutions.size(); ++j) {
      bool same = r.solutions[i].states.size() == r.solutions[j].states.size();
      for (std::size_t k = 0; same && k < r.solutions[i].states.size(); ++k)
        same = r.solutions[i].states[k] == r.solutions[j].states[k];
      CHECK_FALSE(same);
    }
}

TEST_CASE("planner: generic goals and several goal states match many end states", "[astar]") {
  const Rack rack = make_rack();
  // "Soap anywhere on the bottom shelves": the nearest bottom shelf wins.
  Goal anywhere_low;
  anywhere_low.entries = {{2, -1, 0}};
  const auto r = astar_search(rack, start_state(), {anywhere_low});
  REQUIRE(r.solutions.size() == 1);
  CHECK(r.solutions[0].states.back().objects[2].location.level == 0);
  // Two alternative goals: the cheaper one is reached and named.
  Goal far;
  far.entries = {{0, 2, 3}};
  Goal near;
  near.entries = {{0, 0, 1}};
  const auto two = astar_search(rack, start_state(), {far, near});
  REQUIRE(two.solutions.size() == 1);
  CHECK(two.solutions[0].goal_index == 1);
  CHECK(two.solutions[0].cost == Approx(2.4));
}

TEST_CASE("planner: impossible goals exhaust the space; the budget is an expansion count",
          "[astar]") {
  const Rack tight(1, 2, 1, {"a", "b"});
  State s;
  s.objects = {Placement{Placement::kRack, {0, 0}}, Placement{Placement::kRack, {0, 1}}};
  Goal both_low;
  both_low.entries = {{0, 0, 0}, {1, 0, 0}};  // one place per shelf: impossible
  const auto r = astar_search(tight, s, {both_low});
  CHECK(r.solutions.empty());
  CHECK(r.exhausted);
  AStarOptions small;
  small.max_expansions = 10;
  const auto cut = astar_search(make_rack(), start_state(), {Goal{{{0, 2, 3}, {2, 0, 0}}}}, small);
  CHECK(cut.expansions == 10);
  CHECK_FALSE(cut.exhausted);
}

TEST_CASE("planner: handover is used when it beats moving the base", "[astar]") {
  // With Table 4.4's weights one base move (1.0) is cheaper than a handover (1.5)...
  State s = start_state();
  s.base = 1;
  s.objects[0] = Placement{Placement::kRack, {0, 1}};  // cereal at column 0 (right hand only)
  Goal goal;
  goal.entries = {{0, 2, 1}};  // to column 2 (left hand only)
  const auto cheap_base = astar_search(make_rack(), s, {goal});
  REQUIRE(cheap_base.solutions.size() == 1);
  CHECK(cheap_base.solutions[0].cost == Approx(1.2 + 1.0 + 1.2));
  // ...in a crowded aisle where moving the base costs 2.0, pick-handover-place wins.
  Weights crowded;
  crowded.move_base = 2.0;
  const Rack rack(3, 4, 2, {"cereal", "milk", "soap"}, crowded);
  const auto r = astar_search(rack, s, {goal});
  REQUIRE(r.solutions.size() == 1);
  CHECK(r.solutions[0].cost == Approx(1.2 + 1.5 + 1.2));
  bool handover = false;
  for (const auto& a : r.solutions[0].actions) handover |= a.kind == Action::kHandover;
  CHECK(handover);
}

TEST_CASE("planner: the search is deterministic", "[astar]") {
  const Rack rack = make_rack();
  Goal goal;
  goal.entries = {{0, 2, 3}, {1, 0, 2}, {2, 1, 0}};
  AStarOptions options;
  options.solutions = 3;
  const auto a = astar_search(rack, start_state(), {goal}, options);
  const auto b = astar_search(rack, start_state(), {goal}, options);
  REQUIRE(a.solutions.size() == b.solutions.size());
  for (std::size_t i = 0; i < a.solutions.size(); ++i) {
    REQUIRE(a.solutions[i].actions.size() == b.solutions[i].actions.size());
    for (std::size_t k = 0; k < a.solutions[i].actions.size(); ++k)
      CHECK(rack.describe(a.solutions[i].actions[k]) == rack.describe(b.solutions[i].actions[k]));
  }
  CHECK(a.expansions == b.expansions);
}
