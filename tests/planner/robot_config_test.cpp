// Tests of planner/robot_config.h and planner/robot_model.h: YAML loading, precise errors,
// resolution of names against the model.
#include "planner/robot_config.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "fixture.h"
#include "planner/robot_model.h"

using namespace autoexp::planner;
using autoexp::planner::testing::testdata;

namespace {
std::string write_temp(const std::string& text) {
  const std::string path = "/tmp/autoexp_robot_config_test_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("planner: robot.yaml of the test kitchen loads and resolves", "[robot_config]") {
  const RobotConfig config = load_robot_config(testdata("robot.yaml"));
  REQUIRE(config.arms.size() == 2);
  CHECK(config.arms[0].name == "left");
  CHECK(config.arms[0].joints.size() == 7);
  CHECK(arm_index(config, "right") == 1);
  CHECK_THROWS_AS(arm_index(config, "middle"), std::invalid_argument);

  auto model = load_model(testdata("kitchen_robot.xml"));
  const RobotModel robot(model.get(), config);
  CHECK(robot.arm(0).joints.size() == 7);
  CHECK(robot.arm(0).fingers.size() == 2);
  CHECK(robot.arm(0).grasp_weld >= 0);
  CHECK(robot.is_robot_body(robot.arm(1).hand_body));
  CHECK_FALSE(robot.is_robot_body(mj_name2id(model.get(), mjOBJ_BODY, "cup")));
  // The TCP sits 0.135 m along the palm's x axis.
  CHECK(robot.arm(0).hand_to_tcp.translation().x() == Approx(0.135));
}

TEST_CASE("planner: malformed robot configurations name file, line and field", "[robot_config]") {
  const std::string bad_type = write_temp("arms:\n  - name: left\n    joints: 3\n");
  try {
    load_robot_config(bad_type);
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    CHECK(message.find(bad_type + ":3:13") != std::string::npos);
    CHECK(message.find("arms[0].joints") != std::string::npos);
  }
  const std::string typo = write_temp("root_bodyy: base_link\n");
  CHECK_THROWS_WITH(load_robot_config(typo), Catch::Contains("unknown field"));
  const std::string mismatch =
      write_temp("arms:\n  - name: left\n    joints: [a, b]\n    actuators: [x]\n");
  CHECK_THROWS_WITH(load_robot_config(mismatch), Catch::Contains("one actuator per joint"));
  CHECK_THROWS_WITH(load_robot_config("/nonexistent/robot.yaml"), Catch::Contains("cannot read"));
  std::remove(bad_type.c_str());
  std::remove(typo.c_str());
  std::remove(mismatch.c_str());
}

TEST_CASE("planner: a configuration naming parts the model lacks is rejected", "[robot_config]") {
  RobotConfig config = load_robot_config(testdata("robot.yaml"));
  config.arms[0].tcp_site = "no_such_site";
  auto model = load_model(testdata("kitchen_robot.xml"));
  CHECK_THROWS_WITH(RobotModel(model.get(), config),
                    Catch::Contains("arms[0].tcp_site") && Catch::Contains("no_such_site"));
  CHECK_THROWS_WITH(load_model("/nonexistent.xml"), Catch::Contains("/nonexistent.xml"));
}
