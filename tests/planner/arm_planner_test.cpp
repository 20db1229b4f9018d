// Tests of planner/arm_planner.h: collision-free paths (re-checked 10× finer), determinism,
// failure classes, Cartesian lines and the dual-arm work-space split.
#include "planner/arm_planner.h"

#include <catch2/catch.hpp>

#include "fixture.h"

using namespace autoexp::planner;

namespace {

// Robot facing the counter; the cup is removed from the scene so that the hand may reach it.
struct CounterScene : testing::Kitchen {
  ArmPlanner planner{scene};
  CounterScene() {
    place_base(0.0, -1.85, -M_PI / 2, 0.25);
    scene.register_object("cup");
  }
  Eigen::VectorXd park(int arm) const { return scene.robot().arm(arm).park; }
};

// Pre-grasp 12 cm behind the cup, approach along world -y.
Pose pregrasp() { return make_pose_rpy(Eigen::Vector3d(0.0, -2.43, 0.95), 0, 0, -M_PI / 2); }

// Joint-space resolution of the planner (0.001 of the extent) in rad, for the 10× re-check.
double planner_step(const PlanningScene& scene, int arm) {
  double sum = 0.0;
  for (const auto& j : scene.robot().arm(arm).joints)
    sum += (j.upper - j.lower) * (j.upper - j.lower);
  return 0.001 * std::sqrt(sum);
}

}  // namespace

TEST_CASE("planner: planned arm paths are collision-free when re-checked 10x finer", "[arm]") {
  CounterScene s;
  const double fine = planner_step(s.scene, 0) / 10.0;
  int sampled = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    ArmPlannerOptions options;
    options.seed = seed;
    options.try_straight_line = false;  // force RRTConnect
    const ArmPlanResult r = s.planner.plan_to_pose(0, s.park(0), pregrasp(), options);
    INFO("seed " << seed << ": " << r.detail);
    REQUIRE(r.status == MotionStatus::kSuccess);
    REQUIRE(r.path.waypoints.size() >= 2);
    CHECK(r.path.waypoints.front().isApprox(s.park(0)));
    // Zero padding: the re-check asks "does it touch anything", the planner kept 1 cm.
    const double padding = s.scene.set_padding(0.0);
    CHECK(s.planner.first_invalid_segment(r.path, fine) == -1);
    s.scene.set_padding(padding);
    sampled += r.straight_line ? 0 : 1;
  }
  CHECK(sampled == 6);
}

TEST_CASE("planner: the same seed gives the same path; another seed another one", "[arm]") {
  CounterScene s;
  ArmPlannerOptions options;
  options.try_straight_line = false;
  options.seed = 99;
  const ArmPlanResult a = s.planner.plan_to_pose(0, s.park(0), pregrasp(), options);
  // Other queries in between must not shift the seeded streams.
  options.seed = 5;
  const ArmPlanResult other = s.planner.plan_to_pose(0, s.park(0), pregrasp(), options);
  options.seed = 99;
  const ArmPlanResult b = s.planner.plan_to_pose(0, s.park(0), pregrasp(), options);
  REQUIRE(a.status == MotionStatus::kSuccess);
  REQUIRE(b.status == MotionStatus::kSuccess);
  REQUIRE(a.path.waypoints.size() == b.path.waypoints.size());
  for (std::size_t i = 0; i < a.path.waypoints.size(); ++i)
    CHECK(a.path.waypoints[i] == b.path.waypoints[i]);
  CHECK(a.iterations == b.iterations);
  REQUIRE(other.status == MotionStatus::kSuccess);
  bool differs = other.path.waypoints.size() != a.path.waypoints.size();
  for (std::size_t i = 0; !differs && i < a.path.waypoints.size(); ++i)
    differs = !(other.path.waypoints[i] == a.path.waypoints[i]);
  CHECK(differs);
}

TEST_CASE("planner: arm planning failures carry the thesis classes", "[arm]") {
  CounterScene s;
  // Unreachable pose → no-ik-solution.
  const ArmPlanResult far =
      s.planner.plan_to_pose(0, s.park(0), make_pose_rpy(Eigen::Vector3d(0, -3.6, 0.9), 0, 0, 0));
  CHECK(far.status == MotionStatus::kNoIkSolution);
  CHECK_THAT(far.detail, Catch::Contains("unreachable"));
  // A joint goal inside the counter → planning-failed, naming the contact.
  IkSolver& ik = s.planner.ik();
  const IkResult inside = ik.solve(0, make_pose_rpy(Eigen::Vector3d(0, -2.5, 0.8), 0, 0, -M_PI / 2),
                                   {}, testing::unchecked_ik());
  REQUIRE(inside.success);
  const ArmPlanResult blocked = s.planner.plan_to_joints(0, s.park(0), inside.q);
  CHECK(blocked.status == MotionStatus::kPlanningFailed);
  CHECK_THAT(blocked.detail,
             Catch::Contains("goal state in collision") && Catch::Contains("counter"));
  // The search budget is a hard iteration count (never seconds).
  ArmPlannerOptions tiny;
  tiny.try_straight_line = false;
  tiny.max_iterations = 3;
  const ArmPlanResult starved = s.planner.plan_to_pose(0, s.park(0), pregrasp(), tiny);
  CHECK(starved.iterations <= 4);
  CHECK((starved.status == MotionStatus::kSuccess ||
         starved.status == MotionStatus::kPlanningFailed));
}

TEST_CASE("planner: a start just beyond a joint limit is planned from, one far beyond is not",
          "[arm]") {
  CounterScene s;
  // Physics settles joints slightly outside their limits; push the parked arm's joint that is
  // nearest a limit 2 cm (rad) beyond it.
  const ArmModel& a = s.scene.robot().arm(0);
  const Eigen::VectorXd park = s.park(0);
  std::size_t nearest = 0;
  double gap = 1e9;
  bool at_lower = true;
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const double lo = park[static_cast<Eigen::Index>(j)] - a.joints[j].lower;
    const double hi = a.joints[j].upper - park[static_cast<Eigen::Index>(j)];
    if (std::min(lo, hi) < gap) {
      gap = std::min(lo, hi);
      nearest = j;
      at_lower = lo <= hi;
    }
  }
  auto beyond = [&](double by) {
    Eigen::VectorXd q = park;
    q[static_cast<Eigen::Index>(nearest)] =
        at_lower ? a.joints[nearest].lower - by : a.joints[nearest].upper + by;
    return q;
  };
  const Eigen::VectorXd start = beyond(0.02);
  const ArmPlanResult r = s.planner.plan_to_joints(0, start, park);
  INFO(r.detail);
  REQUIRE(r.status == MotionStatus::kSuccess);
  CHECK(r.path.waypoints.front() == start);  // the path begins where the arm really is
  const auto& second = r.path.waypoints.at(1);
  CHECK(second[static_cast<Eigen::Index>(nearest)] ==
        Approx(at_lower ? a.joints[nearest].lower : a.joints[nearest].upper));
  const ArmPlanResult far = s.planner.plan_to_joints(0, beyond(0.2), park);
  CHECK(far.status == MotionStatus::kPlanningFailed);
  CHECK_THAT(far.detail, Catch::Contains("start joint") && Catch::Contains("outside its limits"));
}

TEST_CASE("planner: Cartesian lines keep the TCP on the segment and respect collisions", "[arm]") {
  CounterScene s;
  IkSolver& ik = s.planner.ik();
  const IkResult pre = ik.solve(0, pregrasp());
  REQUIRE(pre.success);
  const Pose grasp = make_pose_rpy(Eigen::Vector3d(0.0, -2.55, 0.95), 0, 0, -M_PI / 2);
  // With the cup in the scene the approach is blocked by it...
  const ArmPlanResult blocked = s.planner.plan_linear(0, pre.q, grasp);
  CHECK(blocked.status == MotionStatus::kPlanningFailed);
  CHECK_THAT(blocked.detail, Catch::Contains("cup"));
  // ...and with the cup ignored (force grasp) it goes through, staying on the line.
  auto scope = s.scene.without_objects({"cup"});
  const ArmPlanResult line = s.planner.plan_linear(0, pre.q, grasp);
  REQUIRE(line.status == MotionStatus::kSuccess);
  CHECK(line.path.waypoints.size() >= 24);  // 12 cm in 5 mm steps
  for (const auto& q : line.path.waypoints) {
    const Pose p = ik.forward(0, q);
    CHECK(std::abs(p.translation().x()) < 0.0015);
    CHECK(std::abs(p.translation().z() - 0.95) < 0.0015);
  }
  CHECK((ik.forward(0, line.path.waypoints.back()).translation() - grasp.translation()).norm() <
        0.0011);
}

TEST_CASE("planner: with the work-space split each arm stays on its side", "[arm][dual]") {
  CounterScene s;
  ArmPlannerOptions split;
  split.workspace_split = true;
  split.try_straight_line = false;
  // The left arm reaching 10 cm right of the robot's middle (world x < 0 when facing south)
  // crosses it: allowed without the split, refused with it.
  const Pose right_side = make_pose_rpy(Eigen::Vector3d(-0.1, -2.43, 1.0), 0, 0, -M_PI / 2);
  const ArmPlanResult free = s.planner.plan_to_pose(0, s.park(0), right_side);
  REQUIRE(free.status == MotionStatus::kSuccess);
  const ArmPlanResult refused = s.planner.plan_to_pose(0, s.park(0), right_side, split);
  CHECK(refused.status == MotionStatus::kNoIkSolution);
  CHECK_THAT(refused.detail, Catch::Contains("side of the work space"));
  // A joint goal on the wrong side is refused by the planner itself.
  const IkResult across = s.planner.ik().solve(0, right_side);
  REQUIRE(across.success);
  const ArmPlanResult refused_joints = s.planner.plan_to_joints(0, s.park(0), across.q, split);
  CHECK(refused_joints.status == MotionStatus::kPlanningFailed);
  CHECK_THAT(refused_joints.detail, Catch::Contains("goal state") && Catch::Contains("side"));
  // The right arm plans it with the split, and its path never leaves its half.
  const ArmPlanResult right = s.planner.plan_to_pose(1, s.park(1), right_side, split);
  INFO(right.detail);
  REQUIRE(right.status == MotionStatus::kSuccess);
  const mjModel* m = s.scene.model();
  for (const auto& q : right.path.waypoints) {
    s.scene.set_arm(1, q);
    s.scene.forward();
    const Pose base_inverse = body_pose(s.scene.data(), s.scene.robot().root_body()).inverse();
    for (int b : s.scene.robot().arm(1).hand_bodies) {
      const Eigen::Vector3d p = base_inverse * Eigen::Vector3d(s.scene.data()->xpos[3 * b],
                                                               s.scene.data()->xpos[3 * b + 1],
                                                               s.scene.data()->xpos[3 * b + 2]);
      CHECK(p.y() <= 0.02 + 1e-9);
    }
  }
  (void)m;
}

TEST_CASE(
    "planner: an arm resting against furniture moves clear of it first, one deep in it does not",
    "[arm]") {
  CounterScene s;
  // Physics leaves fingers pressed a little into a surface (a door swung against the arm, a
  // put-down that pushed); planning from there must still get the arm back to its park pose.
  IkSolver& ik = s.planner.ik();
  auto arm_at = [&](double y, double z) {
    const IkResult r = ik.solve(0, make_pose_rpy(Eigen::Vector3d(0.0, y, z), 0, 0, -M_PI / 2),
                                s.park(0), testing::unchecked_ik());
    REQUIRE(r.success);
    return r.q;
  };
  const Eigen::VectorXd pressed = arm_at(-2.42, 0.895);
  const double padding = s.scene.set_padding(0.0);
  s.scene.set_arm(0, pressed);
  const auto hits = s.scene.collisions();
  s.scene.set_padding(padding);
  s.scene.sync(s.data.get());
  REQUIRE(!hits.empty());  // really touching the counter
  CHECK_THAT(hits.front().body2, Catch::Contains("counter"));

  const ArmPlanResult r = s.planner.plan_to_joints(0, pressed, s.park(0));
  INFO(r.detail);
  REQUIRE(r.status == MotionStatus::kSuccess);
  CHECK(r.path.waypoints.front() == pressed);  // the path begins where the arm really is
  CHECK(r.path.waypoints.back().isApprox(s.park(0)));
  // The step clear of the counter is small; after it the path is collision-free.
  const double step = (r.path.waypoints.at(1) - pressed).cwiseAbs().maxCoeff();
  CHECK(step <= ArmPlannerOptions{}.start_escape_radius + 1e-9);
  JointPath rest{0, {r.path.waypoints.begin() + 1, r.path.waypoints.end()}};
  CHECK(s.planner.first_invalid_segment(rest, planner_step(s.scene, 0) / 10.0) == -1);

  // Allowed only a short step, the arm cannot get a padding's width clear of the counter; it
  // steps to a state that touches nothing and plans on from there.
  ArmPlannerOptions tiny_step;
  tiny_step.start_escape_radius = 0.05;
  const ArmPlanResult wedged = s.planner.plan_to_joints(0, pressed, s.park(0), tiny_step);
  INFO(wedged.detail);
  CHECK(wedged.status == MotionStatus::kSuccess);
  CHECK(s.scene.config().padding == padding);  // restored after the query

  // A hand deep inside the counter is no start to plan from.
  const ArmPlanResult deep = s.planner.plan_to_joints(0, arm_at(-2.55, 0.80), s.park(0));
  CHECK(deep.status == MotionStatus::kPlanningFailed);
  CHECK(deep.start_in_collision);
  CHECK_THAT(deep.detail, Catch::Contains("start state in collision"));
}
