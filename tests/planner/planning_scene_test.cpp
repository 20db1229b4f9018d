// Tests of planner/planning_scene.h: collision checks, the object registry (thesis 6.4),
// attach/detach and ignore scopes.
#include "planner/planning_scene.h"

#include <catch2/catch.hpp>

#include "fixture.h"
#include "learners/random.h"
#include "planner/ik.h"

using namespace autoexp::planner;

TEST_CASE("planner: the parked robot in the open is free; inside furniture it collides",
          "[scene]") {
  testing::Kitchen k;
  CHECK_FALSE(k.scene.in_collision());
  k.scene.set_base(BasePose{0.0, -2.5, 0.0});
  REQUIRE(k.scene.in_collision());
  const auto hits = k.scene.collisions();
  REQUIRE_FALSE(hits.empty());
  CHECK(hits[0].body1 == "base_link");
  CHECK(hits[0].body2 == "counter");
  // Objects resting on furniture never count: only robot contacts do.
  k.scene.set_base(BasePose{0.0, 0.0, 0.0});
  CHECK(k.scene.collisions().empty());
}

TEST_CASE("planner: collision objects can be added, removed, ignored and cleared", "[scene]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  IkSolver ik(k.scene);
  const Pose at_cup = make_pose_rpy(Eigen::Vector3d(0.0, -2.55, 0.95), 0, 0, -M_PI / 2);
  k.scene.register_object("cup");
  k.scene.remove_object("cup");
  IkOptions no_check;
  no_check.check_collisions = false;
  const IkResult r = ik.solve(0, at_cup, {}, no_check);
  REQUIRE(r.success);
  k.scene.set_arm(0, r.q);
  CHECK_FALSE(k.scene.in_collision());  // removed: the hand may pass through its place

  k.scene.add_object("cup");  // back at its synced pose: the hand now overlaps it
  CHECK(k.scene.in_collision());
  CHECK(k.scene.object_state("cup") == ObjectState::kPresent);
  {
    auto scope = k.scene.without_objects({"cup"});
    CHECK_FALSE(k.scene.in_collision());
    {
      auto inner = k.scene.without_objects({"cup"});
      CHECK_FALSE(k.scene.in_collision());
    }
    CHECK_FALSE(k.scene.in_collision());  // nested scopes restore one level at a time
  }
  CHECK(k.scene.in_collision());

  // A perceived pose elsewhere moves the object's collision model, not the world's cup.
  k.scene.add_object("cup", make_pose_rpy(Eigen::Vector3d(0.4, -2.55, 0.95), 0, 0, 0));
  CHECK_FALSE(k.scene.in_collision());
  k.scene.sync(k.data.get());  // the stored pose survives a sync
  k.scene.set_arm(0, r.q);
  CHECK_FALSE(k.scene.in_collision());

  k.scene.add_object("cup");
  k.scene.add_object("cup", make_pose_rpy(Eigen::Vector3d(0.0, -2.55, 0.95), 0, 0, 0));
  CHECK(k.scene.in_collision());
  k.scene.clear_objects();
  CHECK_FALSE(k.scene.in_collision());
  CHECK(k.scene.object_state("cup") == ObjectState::kAbsent);

  CHECK_THROWS_AS(k.scene.register_object("no_such_body"), std::invalid_argument);
  CHECK_THROWS_AS(k.scene.register_object("base_link"), std::invalid_argument);
  CHECK_THROWS_AS(k.scene.remove_object("plate"), std::invalid_argument);  // not registered
}

TEST_CASE("planner: an attached object moves with the hand and is checked with it", "[scene]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  IkSolver ik(k.scene);
  k.scene.register_object("cup");
  // Hand around the cup (touching it is allowed once attached).
  const IkResult grasp =
      ik.solve(0, make_pose_rpy(Eigen::Vector3d(0.0, -2.55, 0.95), 0, 0, -M_PI / 2), {},
               testing::unchecked_ik());
  REQUIRE(grasp.success);
  k.scene.set_arm(0, grasp.q);
  k.scene.attach_object("cup", 0);
  CHECK(k.scene.attached_arm("cup") == 0);
  // Lifted 10 cm: free. Lowered 10 cm: the cup (not the hand) hits the counter.
  auto tcp_at = [&](double z) {
    const IkResult r =
        ik.solve_local(0, make_pose_rpy(Eigen::Vector3d(0.0, -2.55, z), 0, 0, -M_PI / 2), grasp.q);
    REQUIRE(r.success);
    k.scene.set_arm(0, r.q);
  };
  tcp_at(1.05);
  CHECK_FALSE(k.scene.in_collision());
  tcp_at(0.9);
  const auto hits = k.scene.collisions();
  REQUIRE_FALSE(hits.empty());
  bool cup_hits_counter = false;
  for (const auto& h : hits) cup_hits_counter |= (h.body1 == "cup" && h.body2 == "counter");
  CHECK(cup_hits_counter);

  // Detached at a lifted pose: it stays there (the planning belief), not in the hand.
  tcp_at(1.05);
  k.scene.detach_object("cup");
  CHECK(k.scene.object_state("cup") == ObjectState::kPresent);
  k.scene.set_arm(0, k.scene.robot().arm(0).park);
  k.scene.forward();
  const Pose cup = body_pose(k.scene.data(), k.scene.body_id("cup"));
  CHECK(cup.translation().z() == Approx(1.05).margin(0.002));
}

TEST_CASE("planner: focused checks agree with MuJoCo's full collision pass", "[scene][focus]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  autoexp::Rng rng(8);
  const ArmModel& arm = k.scene.robot().arm(0);
  int colliding = 0;
  for (int i = 0; i < 300; ++i) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j)
      q[j] = rng.uniform(arm.joints[static_cast<std::size_t>(j)].lower,
                         arm.joints[static_cast<std::size_t>(j)].upper);
    k.scene.set_arm(0, q);
    const bool full = k.scene.in_collision();
    std::vector<double> reference(k.scene.data()->geom_xpos,
                                  k.scene.data()->geom_xpos + 3 * k.model->ngeom);
    bool focused = false;
    {
      auto focus = k.scene.focus_arm(0);
      focused = k.scene.in_collision();
      // The arm-only kinematics reproduce mj_kinematics for every geom.
      for (int g = 0; g < 3 * k.model->ngeom; ++g)
        REQUIRE(k.scene.data()->geom_xpos[g] ==
                Approx(reference[static_cast<std::size_t>(g)]).margin(1e-9));
    }
    CHECK(full == focused);
    colliding += full ? 1 : 0;
    // The whole-robot focus (base planning) sees the same robot-environment contacts.
    auto robot_focus = k.scene.focus_robot();
    const bool base_view = k.scene.in_collision();
    if (!full) CHECK_FALSE(base_view);
  }
  CHECK(colliding > 30);  // the sample exercised both outcomes
  CHECK(colliding < 270);
}

// A plate held at its rim reaches 0.2 m beside the hand: flexing the wrist swings it into the
// forearm (in the world the arm then jams against its own load).
TEST_CASE("planner: a held object counts against the arm holding it, beyond the hand", "[scene]") {
  testing::Kitchen k;
  const ArmModel& arm = k.scene.robot().arm(0);
  Eigen::VectorXd q(7);
  q << 0.5, 0.0, 0.0, -0.5, 0.0, 0.0, 0.0;  // stretched out beside the robot, in the open
  k.scene.set_arm(0, q);
  k.scene.forward();
  const Pose tcp = site_pose(k.scene.data(), arm.tcp_site);
  k.scene.register_object("plate");
  k.scene.add_object("plate",
                     tcp * make_pose_rpy(Eigen::Vector3d(0.0, 0.0, 0.115), M_PI / 2, 0, 0));
  k.scene.attach_object("plate", 0);
  auto check_both = [&](bool expected) {
    CHECK(k.scene.in_collision() == expected);
    auto focus = k.scene.focus_arm(0);
    CHECK(k.scene.in_collision() == expected);
  };
  check_both(false);  // the fingers hold it: touching the hand is allowed
  q[5] = -1.9;        // wrist flexed: the plate lies across the forearm
  k.scene.set_arm(0, q);
  check_both(true);
  const auto hits = k.scene.collisions();
  REQUIRE_FALSE(hits.empty());
  for (const auto& h : hits) {  // the robot's side first
    CHECK(h.body1 == "l_forearm_roll_link");
    CHECK(h.body2 == "plate");
  }
  CHECK(hits[0].distance < -0.02);
  // Let go, the plate stays where it was put down; the arm is free again.
  q[5] = 0.0;
  k.scene.set_arm(0, q);
  k.scene.detach_object("plate");
  k.scene.set_arm(0, arm.park);
  check_both(false);
}
