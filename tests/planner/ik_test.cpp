// Tests of planner/ik.h and the grasp pose chain of planner/pose.h (thesis 6.3.2).
#include "planner/ik.h"

#include <catch2/catch.hpp>

#include "fixture.h"

using namespace autoexp::planner;

namespace {
// Side grasp of the cup standing on the counter, seen from a robot facing south at y=-1.85
// (torso up 0.25 m); `x` shifts the cup in front of one shoulder.
Pose cup_grasp(double x = 0.0) {
  return make_pose_rpy(Eigen::Vector3d(x, -2.55, 0.95), 0.0, 0.0, -M_PI / 2);
}
}  // namespace

TEST_CASE("planner: IK converges on reachable poses within tolerance", "[ik]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  IkSolver ik(k.scene);
  k.scene.register_object("cup");
  k.scene.remove_object("cup");  // grasping: the cup itself does not block the hand
  for (int arm = 0; arm < 2; ++arm) {
    const Pose target = cup_grasp(arm == 0 ? 0.15 : -0.15);  // left shoulder is at world +x
    const IkResult r = ik.solve(arm, target);
    INFO("arm " << arm << ": " << r.detail);
    REQUIRE(r.success);
    const Pose reached = ik.forward(arm, r.q);
    CHECK((reached.translation() - target.translation()).norm() < 0.0011);
    CHECK(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle() < 0.011);
    // Joint limits hold.
    const ArmModel& a = k.scene.robot().arm(arm);
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
      CHECK(r.q[static_cast<Eigen::Index>(j)] >= a.joints[j].lower - 1e-9);
      CHECK(r.q[static_cast<Eigen::Index>(j)] <= a.joints[j].upper + 1e-9);
    }
  }
}

TEST_CASE("planner: IK reports unreachable and colliding poses instead of returning them", "[ik]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  IkSolver ik(k.scene);
  const Eigen::VectorXd before = k.scene.robot().arm_positions(k.scene.data(), 0);

  const IkResult far = ik.solve(0, make_pose_rpy(Eigen::Vector3d(0.0, -3.5, 0.9), 0, 0, -M_PI / 2));
  CHECK_FALSE(far.success);
  CHECK_THAT(far.detail, Catch::Contains("unreachable"));
  CHECK(far.position_error > 0.5);

  // Inside the counter top: kinematically reachable, but every solution collides.
  const IkResult inside =
      ik.solve(0, make_pose_rpy(Eigen::Vector3d(0.0, -2.5, 0.8), 0, 0, -M_PI / 2));
  CHECK_FALSE(inside.success);
  CHECK_THAT(inside.detail, Catch::Contains("in collision") && Catch::Contains("counter"));

  // The scene's arm state is restored.
  CHECK(k.scene.robot().arm_positions(k.scene.data(), 0).isApprox(before));
}

TEST_CASE("planner: IK is deterministic for a seed", "[ik]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  k.scene.register_object("cup");
  k.scene.remove_object("cup");
  IkSolver ik(k.scene);
  IkOptions options;
  options.seed = 42;
  // A far-off start forces random restarts; the same seed must give the same answer.
  const Eigen::VectorXd odd = Eigen::VectorXd::Constant(7, -0.4);
  const IkResult a = ik.solve(0, cup_grasp(), odd, options);
  const IkResult b = ik.solve(0, cup_grasp(), odd, options);
  REQUIRE(a.success);
  CHECK(a.q == b.q);
  CHECK(a.attempts == b.attempts);
}

TEST_CASE("planner: the grasp chain places the wrist so that the TCP meets the handle",
          "[ik][pose]") {
  // Thesis figure 6.3: object with a handle on its side; the TCP should stop 5 cm before it.
  const Pose world_object = make_pose_rpy(Eigen::Vector3d(1.0, 2.0, 0.8), 0.0, 0.0, 0.7);
  const Pose object_handle = make_pose_rpy(Eigen::Vector3d(0.06, 0.0, 0.03), 0.0, 0.0, M_PI);
  const Pose tcp_handle =
      make_pose(Eigen::Vector3d(0.05, 0.0, 0.0), Eigen::Quaterniond::Identity());
  const Pose wrist_tcp =
      make_pose(Eigen::Vector3d(0.135, 0.0, 0.0), Eigen::Quaterniond::Identity());
  const Pose wrist = wrist_pose_for_handle(world_object, object_handle, tcp_handle, wrist_tcp);
  // Going wrist → TCP → handle lands on object → handle.
  const Pose via_robot = wrist * wrist_tcp * tcp_handle;
  const Pose via_object = world_object * object_handle;
  CHECK(via_robot.isApprox(via_object, 1e-12));
  // The handle's frame points back at the object (yaw 0.7+π), so the wrist stands outside it:
  // 0.135 + 0.05 m from the handle, on the far side of the object's centre.
  const Eigen::Vector3d handle = via_object.translation();
  CHECK((wrist.translation() - handle).norm() == Approx(0.185));
  CHECK((wrist.translation() - world_object.translation()).norm() >
        (handle - world_object.translation()).norm());

  // On the robot: IK for the chain's TCP pose puts the hand body at the chain's wrist pose.
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  k.scene.register_object("cup");
  k.scene.remove_object("cup");
  const ArmModel& arm = k.scene.robot().arm(0);
  const Pose cup = make_pose_rpy(Eigen::Vector3d(0.0, -2.55, 0.95), 0, 0, 0);
  const Pose side = make_pose_rpy(Eigen::Vector3d(0, 0, 0), 0, 0, -M_PI / 2);  // approach from +y
  const Pose tcp = tcp_pose_for_handle(cup, side, Pose::Identity());
  IkSolver ik(k.scene);
  const IkResult r = ik.solve(0, tcp);
  REQUIRE(r.success);
  ik.forward(0, r.q);
  const Pose hand = body_pose(k.scene.data(), arm.hand_body);
  const Pose expected = wrist_pose_for_handle(cup, side, Pose::Identity(), arm.hand_to_tcp);
  CHECK((hand.translation() - expected.translation()).norm() < 0.0015);
}
