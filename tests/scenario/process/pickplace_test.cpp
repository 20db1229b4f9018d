// The transport test in the world's kitchen (a scenario::World): a cup is grasped from
// the sink counter, carried more than 3 m with base motion and a turn, and put down upright on
// the meal table within 2 cm; its in-hand pose moves less than 2 mm on the way.
#include "scenario/process/pickplace_demo.h"

#include <catch2/catch.hpp>

using namespace autoexp::scenario;

TEST_CASE("process: pick up cup, carry it across the kitchen, put it down on the table",
          "[pickplace]") {
  PickPlaceDemoOptions options;
  options.seed = 11;
  const PickPlaceDemoResult r = run_pickplace_demo(options);
  std::string failures;
  for (const auto& o : r.outcomes)
    if (!o.ok()) failures += to_json(o).dump() + "\n";
  INFO(failures);
  REQUIRE(r.success);
  CHECK(r.carried_distance > 3.0);
  CHECK(r.placement_error < 0.02);
  CHECK(r.in_hand_displacement < 0.002);
  CHECK(r.tilt < 0.05);
  CHECK(r.world_fixation);  // the scenario::World knew what the hand held, and when
  // The primitives of Figure 4.8a/b ran in order, each reported.
  std::vector<std::string> names;
  for (const auto& o : r.outcomes) names.push_back(o.primitive);
  const std::vector<std::string> chain{"pre-grasp", "grasp", "enclose", "lift", "carry", "pick"};
  auto it = std::search(names.begin(), names.end(), chain.begin(), chain.end());
  CHECK(it != names.end());
  const std::vector<std::string> down{"pre-putdown", "putdown", "release",
                                      "unhand",      "park",    "put-down"};
  CHECK(std::search(names.begin(), names.end(), down.begin(), down.end()) != names.end());
}
