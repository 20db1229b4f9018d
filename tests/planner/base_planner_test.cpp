// Tests of planner/base_planner.h: paths around the concave corner (and checking a path),
// blocked goals, determinism.
#include "planner/base_planner.h"

#include <catch2/catch.hpp>

#include "fixture.h"

using namespace autoexp::planner;

TEST_CASE("planner: the base plans around the pantry's concave corner", "[base]") {
  testing::Kitchen k;
  BasePlanner planner(k.scene);
  CHECK(planner.bounds().x_min == Approx(-3.1).margin(0.05));
  CHECK(planner.bounds().y_max == Approx(3.1).margin(0.05));
  const BasePose start{2.2, -0.3, 0.0};
  const BasePose goal{0.0, 2.3, M_PI / 2};
  const BasePlanResult r = planner.plan(start, goal);
  INFO(r.detail);
  REQUIRE(r.status == MotionStatus::kSuccess);
  CHECK_FALSE(r.straight_line);
  REQUIRE(r.path.size() >= 3);
  CHECK(r.path.front().x == start.x);
  CHECK(r.path.back().x == Approx(goal.x));
  CHECK(r.path.back().yaw == Approx(goal.yaw));
  CHECK(planner.path_free(r.path, 0.0));
  // Straight from start to goal would go through the pantry block.
  CHECK_FALSE(planner.path_free({start, goal}, 0.0));
  // Every vertex stays out of the pantry block (x > 0.8 and y > 0.8).
  for (const auto& p : r.path) CHECK_FALSE((p.x > 0.5 && p.y > 0.5));
}

TEST_CASE("planner: a blocked or unreachable goal is reported, not approached", "[base]") {
  testing::Kitchen k;
  BasePlanner planner(k.scene);
  const BasePlanResult inside = planner.plan(BasePose{0, 0, 0}, BasePose{0.0, -2.6, 0.0});
  CHECK(inside.status == MotionStatus::kPlanningFailed);
  CHECK(inside.goal_blocked);
  CHECK_THAT(inside.detail, Catch::Contains("goal blocked") && Catch::Contains("counter"));
  const BasePlanResult outside = planner.plan(BasePose{0, 0, 0}, BasePose{9.0, 0.0, 0.0});
  CHECK(outside.goal_blocked);
  // Inside the pantry block: free space exists nowhere near, the goal collides.
  const BasePlanResult pantry = planner.plan(BasePose{0, 0, 0}, BasePose{2.0, 2.0, 0.0});
  CHECK(pantry.goal_blocked);
}

TEST_CASE("planner: base plans are deterministic per seed and keep yaw continuous", "[base]") {
  testing::Kitchen k;
  k.place_base(2.2, -0.3, 4 * M_PI);  // two full turns already on the yaw joint
  BasePlanner planner(k.scene);
  BasePlannerOptions options;
  options.seed = 3;
  const BasePlanResult a =
      planner.plan(BasePose{2.2, -0.3, 4 * M_PI}, BasePose{-0.2, 2.2, 0.5}, options);
  const BasePlanResult b =
      planner.plan(BasePose{2.2, -0.3, 4 * M_PI}, BasePose{-0.2, 2.2, 0.5}, options);
  REQUIRE(a.status == MotionStatus::kSuccess);
  REQUIRE(a.path.size() == b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    CHECK(a.path[i].x == b.path[i].x);
    CHECK(a.path[i].y == b.path[i].y);
    CHECK(a.path[i].yaw == b.path[i].yaw);
  }
  CHECK(a.path.front().yaw == Approx(4 * M_PI));
  CHECK(wrap_angle(a.path.back().yaw) == Approx(0.5));
  for (std::size_t i = 0; i + 1 < a.path.size(); ++i)
    CHECK(std::abs(a.path[i + 1].yaw - a.path[i].yaw) <= M_PI + 1e-9);
}
