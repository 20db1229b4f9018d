// Tests of planner/controller.h in MuJoCo physics: arm and base trajectories are followed to
// their end, a motion into furniture ends as control-failed, monitors can stop a motion.
#include "planner/controller.h"

#include <catch2/catch.hpp>

#include "fixture.h"
#include "planner/arm_planner.h"
#include "planner/base_planner.h"

using namespace autoexp::planner;

namespace {
Trajectory arm_trajectory(const RobotModel& robot, int arm,
                          const std::vector<Eigen::VectorXd>& path) {
  return Trajectory::from_path(path, robot.arm(arm).max_velocity, robot.arm(arm).max_acceleration);
}
}  // namespace

TEST_CASE("planner: the arm follows a planned path and settles at its end", "[controller]") {
  testing::Kitchen k;
  Controller controller(Physics{k.model.get(), k.data.get(), {}}, k.config);
  controller.wait(0.3);
  const RobotModel& robot = controller.robot();
  Eigen::VectorXd goal = robot.arm(0).park;
  goal[0] = 1.0;   // pan out
  goal[1] = 0.2;   // lift up
  goal[3] = -0.8;  // elbow open
  const auto r = controller.follow_arm(
      0, arm_trajectory(robot, 0, {robot.arm_positions(k.data.get(), 0), goal}));
  INFO(r.detail);
  REQUIRE(r.status == MotionStatus::kSuccess);
  CHECK((robot.arm_positions(k.data.get(), 0) - goal).cwiseAbs().maxCoeff() < 0.01);
  CHECK(r.max_error < 0.1);
  CHECK(r.duration > 1.0);
  // The other arm held its park pose meanwhile (gravity compensation + position hold).
  CHECK((robot.arm_positions(k.data.get(), 1) - robot.arm(1).park).cwiseAbs().maxCoeff() < 0.01);
}

TEST_CASE("planner: a motion into the counter fails as control-failed", "[controller]") {
  testing::Kitchen k;
  k.place_base(0.0, -1.85, -M_PI / 2, 0.25);
  Controller controller(Physics{k.model.get(), k.data.get(), {}}, k.config);
  controller.set_target(controller.robot().torso(), 0.25);
  controller.wait(0.5);
  const RobotModel& robot = controller.robot();
  // Swing the stretched arm down through the counter top.
  Eigen::VectorXd up = Eigen::VectorXd::Zero(7);
  up[1] = -0.4;
  Eigen::VectorXd down = up;
  down[1] = 1.3;
  const auto r0 = controller.follow_arm(
      0, arm_trajectory(robot, 0, {robot.arm_positions(k.data.get(), 0), up}));
  REQUIRE(r0.status == MotionStatus::kSuccess);
  const auto r = controller.follow_arm(0, arm_trajectory(robot, 0, {up, down}));
  CHECK(r.status == MotionStatus::kControlFailed);
  CHECK_THAT(r.detail,
             Catch::Contains("tracking error") && Catch::Contains("l_shoulder_lift_joint"));
}

TEST_CASE("planner: the base follows a planned path around the corner", "[controller][base]") {
  testing::Kitchen k;
  k.place_base(2.2, -0.3, 0.0);
  Controller controller(Physics{k.model.get(), k.data.get(), {}}, k.config);
  BasePlanner planner(k.scene);
  const BasePose goal{0.0, 2.3, M_PI / 2};
  const auto plan = planner.plan(BasePose{2.2, -0.3, 0.0}, goal);
  REQUIRE(plan.status == MotionStatus::kSuccess);
  std::vector<Eigen::VectorXd> path;
  for (const auto& p : plan.path) path.push_back(Eigen::Vector3d(p.x, p.y, p.yaw));
  const BaseConfig& b = k.config.base;
  const auto t = Trajectory::from_path(
      path, Eigen::Vector3d(b.max_speed, b.max_speed, b.max_yaw_rate),
      Eigen::Vector3d(b.max_acceleration, b.max_acceleration, b.max_yaw_acceleration));
  const auto r = controller.follow_base(t);
  INFO(r.detail);
  REQUIRE(r.status == MotionStatus::kSuccess);
  const BasePose reached = controller.robot().base_pose(k.data.get());
  CHECK(std::hypot(reached.x - goal.x, reached.y - goal.y) < 0.02);
  CHECK(std::abs(reached.yaw - goal.yaw) < 0.02);
  CHECK(r.max_error < 0.05);
}

TEST_CASE("planner: a monitor stops a motion with its reason", "[controller]") {
  testing::Kitchen k;
  Controller controller(Physics{k.model.get(), k.data.get(), {}}, k.config);
  const RobotModel& robot = controller.robot();
  Eigen::VectorXd goal = robot.arm(0).park;
  goal[0] = 1.5;
  const double t0 = controller.time();
  const auto r = controller.follow_arm(
      0, arm_trajectory(robot, 0, {robot.arm_positions(k.data.get(), 0), goal}), {},
      [&]() -> std::optional<std::string> {
        if (controller.time() - t0 > 0.5) return std::string("object slipped");
        return std::nullopt;
      });
  CHECK(r.aborted);
  CHECK(r.detail == "object slipped");
  CHECK(r.duration == Approx(0.5).margin(0.01));
}
