// Container articulation in the world's kitchen: the island drawer opens to degree 1.0 (the
// base has to back off) and closes; the fridge door opens (the robot evades it) and closes.
#include "scenario/process/articulation.h"

#include <catch2/catch.hpp>

#include "kitchen_fixture.h"

using namespace autoexp::scenario;
using autoexp::planner::Pose;

namespace {
// TCP grasp frame from its axes in the handle frame (x = approach direction).
Pose axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Pose p = Pose::Identity();
  p.linear().col(0) = x;
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  return p;
}
double degree_of(testing::Kitchen& k, const ContainerJoint& c) {
  const int j = mj_name2id(k.model.get(), mjOBJ_JOINT, c.joint.c_str());
  return opening_degree(c, k.data->qpos[k.model->jnt_qposadr[j]]);
}
}  // namespace

TEST_CASE("process: the opening trajectory follows the joint", "[articulation]") {
  testing::Kitchen k;
  const ContainerJoint drawer = articulation_from_model(
      k.model.get(), k.data.get(), "island_drawer_right_joint", "island_drawer_right_handle_site",
      axes({0, -1, 0}, {0, 0, 1}, {-1, 0, 0}));
  CHECK(drawer.type == ContainerJoint::Type::kPrismatic);
  CHECK(drawer.upper == Approx(0.45));
  // Degree 1 pulls the handle 0.45 m along +y.
  const Eigen::Vector3d closed = handle_pose(drawer, joint_value(drawer, 0.0)).translation();
  const Eigen::Vector3d open = handle_pose(drawer, joint_value(drawer, 1.0)).translation();
  CHECK((open - closed).isApprox(Eigen::Vector3d(0, 0.45, 0), 1e-9));
  const ContainerJoint door =
      articulation_from_model(k.model.get(), k.data.get(), "fridge_door_joint",
                              "fridge_door_handle_site", Pose::Identity());
  CHECK(door.type == ContainerJoint::Type::kRevolute);
  // The handle keeps its distance from the hinge and turns with the door.
  const Pose h0 = handle_pose(door, 0.0);
  const Pose h1 = handle_pose(door, 1.0);
  const Eigen::Vector3d hinge = door.axis_frame.translation();
  CHECK((h0.translation() - hinge).head<2>().norm() ==
        Approx((h1.translation() - hinge).head<2>().norm()));
  CHECK(std::abs(autoexp::planner::wrap_angle(autoexp::planner::yaw_of(h1) -
                                              autoexp::planner::yaw_of(h0))) == Approx(1.0));
}

TEST_CASE("process: the knowledge base's containers give the model's opening trajectories",
          "[articulation]") {
  testing::Kitchen k;
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  struct Case {
    const char* container;
    const char* site;
    Pose grasp;
  };
  for (const Case& t :
       {Case{"island_drawer_right", "island_drawer_right_handle_site",
             axes({0, -1, 0}, {0, 0, 1}, {-1, 0, 0})},
        Case{"fridge", "fridge_door_handle_site", axes({-1, 0, 0}, {0, 1, 0}, {0, 0, -1})}}) {
    INFO(t.container);
    const ContainerJoint from_kb = container_joint(kb.container(t.container));
    const ContainerJoint from_model =
        articulation_from_model(k.model.get(), k.data.get(), from_kb.joint, t.site, t.grasp);
    CHECK(from_kb.type == from_model.type);
    CHECK(from_kb.upper == Approx(from_model.upper));
    for (double degree : {0.0, 0.5, 1.0}) {
      const Pose a = handle_pose(from_kb, joint_value(from_kb, degree)) * from_kb.grasp;
      const Pose b = handle_pose(from_model, joint_value(from_model, degree)) * from_model.grasp;
      CHECK((a.translation() - b.translation()).norm() < 0.002);
      CHECK(Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() < 0.01);
    }
  }
}

TEST_CASE("process: a drawer opens to degree 1.0 and closes again", "[articulation][drawer]") {
  testing::Kitchen k(3);
  const ContainerJoint drawer = container_joint(
      KnowledgeBase::load(KnowledgeBase::default_dir()).container("island_drawer_right"));
  Embodiment& body = *k.body;
  REQUIRE(body.navigate({-0.5, 0.35, -M_PI / 2}).ok());
  REQUIRE(body.move_torso(0.1).ok());
  const autoexp::planner::BasePose before = body.robot().base_pose(k.data.get());
  const Outcome opened = open_container(body, body.arm("left"), drawer, 1.0);
  INFO(to_json(opened).dump());
  REQUIRE(opened.ok());
  CHECK(degree_of(k, drawer) == Approx(1.0).margin(0.05));
  // The drawer opens further than the arm reaches: the base backed off (thesis Figure 4.9a).
  const autoexp::planner::BasePose after = body.robot().base_pose(k.data.get());
  CHECK(after.y - before.y > 0.1);
  const Outcome closed = close_container(body, body.arm("left"), drawer);
  INFO(to_json(closed).dump());
  REQUIRE(closed.ok());
  CHECK(degree_of(k, drawer) == Approx(0.0).margin(0.05));
  CHECK(body.held_object(body.arm("left")).empty());
}

TEST_CASE("process: the fridge door opens while the robot evades it, and closes",
          "[articulation][door]") {
  testing::Kitchen k(5);
  const ContainerJoint door =
      container_joint(KnowledgeBase::load(KnowledgeBase::default_dir()).container("fridge"));
  Embodiment& body = *k.body;
  REQUIRE(body.navigate({-1.6, 1.0, M_PI}).ok());
  REQUIRE(body.move_torso(0.2).ok());
  // 0.7 of the door's 2 rad: wide open for the shelves; the island keeps the robot from
  // orbiting further round the hinge in this kitchen.
  const Outcome opened = open_container(body, body.arm("left"), door, 0.7);
  INFO(to_json(opened).dump());
  REQUIRE(opened.ok());
  CHECK(degree_of(k, door) == Approx(0.7).margin(0.05));
  const Outcome closed = close_container(body, body.arm("left"), door);
  INFO(to_json(closed).dump());
  REQUIRE(closed.ok());
  CHECK(degree_of(k, door) == Approx(0.0).margin(0.05));
}

TEST_CASE("process: a fridge door blocked by an open island drawer names the drawer",
          "[articulation][door]") {
  // Campaign 23: robots that had left island_drawer_left open opened the fridge from the
  // semantic map's stand; the base, orbiting with the door, ran into the drawer behind it at
  // degree 0.30 and the failure said only that every pose "collides with the fridge".
  testing::Kitchen k(5);
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const ContainerJoint door = container_joint(kb.container("fridge"));
  const int drawer = mj_name2id(k.model.get(), mjOBJ_JOINT, "island_drawer_left_joint");
  k.data->qpos[k.model->jnt_qposadr[drawer]] = 0.45;
  Embodiment& body = *k.body;
  REQUIRE(body.navigate({-1.57, 0.50, M_PI}).ok());
  REQUIRE(body.move_torso(0.25).ok());
  const Outcome opened = open_container(body, body.arm("right"), door, 0.64);
  INFO(to_json(opened).dump());
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.failure == Failure::kManipulationPoseUnreachable);
  CHECK_THAT(opened.detail, Catch::Contains("touches island_drawer_left"));
}

TEST_CASE(
    "process: the cupboard door opens from in front of its hinge, closes, and the robot "
    "drives off",
    "[articulation][door]") {
  testing::Kitchen k(5);
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const Container& kc = kb.container("cupboard");
  const ContainerJoint door = container_joint(kc);
  Embodiment& body = *k.body;
  // 0.7 m back from the handle and 85 % of the way across towards the hinge (the plans'
  // stand pose for doors), facing the cupboard; the handle is on the robot's left.
  const double x = kc.handle_position[0] + 0.85 * (kc.anchor[0] - kc.handle_position[0]);
  REQUIRE(body.navigate({x, kc.handle_position[1] - 0.7, M_PI / 2}).ok());
  REQUIRE(body.move_torso(0.25).ok());
  const Outcome opened = open_container(body, body.arm("left"), door, 0.64);
  INFO(to_json(opened).dump());
  REQUIRE(opened.ok());
  CHECK(degree_of(k, door) >= kc.open_degree);
  const Outcome closed = close_container(body, body.arm("left"), door);
  INFO(to_json(closed).dump());
  REQUIRE(closed.ok());
  CHECK(degree_of(k, door) == Approx(0.0).margin(0.05));
  // Nothing of the arm is left touching the fridge next to it: the robot can drive away.
  const Outcome away = body.navigate({-1.5, 0.9, 0.0});
  INFO(to_json(away).dump());
  CHECK(away.ok());
}

TEST_CASE("process: a door the arm cannot follow to the end is moved as far as it can",
          "[articulation][door]") {
  testing::Kitchen k(5);
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const Container& kc = kb.container("dishwasher");
  const ContainerJoint door = container_joint(kc);
  Embodiment& body = *k.body;
  REQUIRE(body.navigate({kc.handle_position[0], kc.handle_position[1] - 0.55, M_PI / 2}).ok());
  REQUIRE(body.move_torso(0.2).ok());
  // The drop-down door's handle sinks out of reach before 0.6: the failure is reported, the
  // door stays where the arm could take it, and the hand is free again.
  const Outcome opened = open_container(body, body.arm("right"), door, 0.6);
  INFO(to_json(opened).dump());
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.failure == Failure::kManipulationPoseUnreachable);
  CHECK_THAT(opened.detail, Catch::Contains("stopped at degree"));
  CHECK(degree_of(k, door) > 0.4);
  CHECK(body.held_object(body.arm("right")).empty());
}
