// Process modules in the world's kitchen: navigation around the island and its failure
// class, look, the failure classes of reach and enclose, in-hand monitoring, JSON outcomes.
#include <catch2/catch.hpp>

#include <optional>

#include "kitchen_fixture.h"
#include "scenario/process/grasp_choice.h"
#include "scenario/process/grasp_fixation.h"

using namespace autoexp::scenario;
using autoexp::planner::BasePose;
using autoexp::planner::Pose;

TEST_CASE("process: navigation reaches a goal behind the island; blocked goals fail",
          "[navigate]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  // From the free floor at the origin to the pantry side of the island (concave floor).
  const Outcome there = body.navigate({-1.0, -1.85, 0.0});
  INFO(to_json(there).dump());
  REQUIRE(there.ok());
  const BasePose at = body.robot().base_pose(k.data.get());
  CHECK(std::hypot(at.x + 1.0, at.y + 1.85) < 0.03);
  // A goal inside the island: location-not-reached, naming what blocks it.
  const Outcome blocked = body.navigate({-0.7, -0.8, 0.0});
  CHECK(blocked.failure == Failure::kLocationNotReached);
  CHECK(blocked.motion == autoexp::planner::MotionStatus::kPlanningFailed);
  CHECK_THAT(blocked.detail, Catch::Contains("goal blocked") && Catch::Contains("island"));
  const BasePose still = body.robot().base_pose(k.data.get());
  CHECK(std::hypot(still.x - at.x, still.y - at.y) < 0.01);  // nothing moved
}

TEST_CASE("process: look points the head camera at a point", "[look]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const Eigen::Vector3d target(1.5, -1.0, 0.75);
  REQUIRE(body.look_at(target).ok());
  const int cam = body.robot().head_camera();
  const Eigen::Vector3d eye(k.data->cam_xpos[3 * cam], k.data->cam_xpos[3 * cam + 1],
                            k.data->cam_xpos[3 * cam + 2]);
  // MuJoCo cameras look along -z of their frame.
  const Eigen::Vector3d view(-k.data->cam_xmat[9 * cam + 2], -k.data->cam_xmat[9 * cam + 5],
                             -k.data->cam_xmat[9 * cam + 8]);
  CHECK(std::acos(view.dot((target - eye).normalized())) < 0.06);
  const Outcome behind = body.look_at(Eigen::Vector3d(0.0, 0.0, 5.0));  // straight up
  CHECK(behind.failure == Failure::kManipulationPoseUnreachable);
}

TEST_CASE("process: unreachable reaches and empty grasps carry their failure classes",
          "[reach][enclose]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int left = body.arm("left");
  const Outcome far = body.reach(left, autoexp::planner::make_pose_rpy({2.5, 0.0, 1.0}, 0, 0, 0));
  CHECK(far.failure == Failure::kManipulationPoseUnreachable);
  CHECK(far.motion == autoexp::planner::MotionStatus::kNoIkSolution);
  CHECK(far.arm == "left");
  REQUIRE(far.pose.has_value());
  // Closing on nothing: no weld, manipulation-failed.
  const Outcome nothing = body.enclose(left, "cup_0");
  CHECK(nothing.failure == Failure::kManipulationFailed);
  CHECK_THAT(nothing.detail, Catch::Contains("0 of 2 fingers"));
  CHECK_FALSE(welded(k.model.get(), body.robot().arm(left),
                     mj_name2id(k.model.get(), mjOBJ_BODY, "cup_0")));
  CHECK(body.held_object(left).empty());
  // The JSON form names class, motion result, arm and object.
  const auto json = to_json(nothing);
  CHECK(json["failure"] == "manipulation-failed");
  CHECK(json["primitive"] == "enclose");
  CHECK(json["object"] == "cup_0");
  CHECK(json["motion"] == "success");
}

TEST_CASE("process: a held cup that slips during transport is reported as object-lost",
          "[monitor]") {
  // The world's grasp fixation is used when it is wired in (here: a recording stand-in that
  // welds the way scenario::World::attach does).
  std::vector<std::string> calls;
  autoexp::planner::Physics hooks;
  testing::Kitchen* kitchen = nullptr;
  hooks.attach = [&](int arm, const std::string& body) {
    calls.push_back("attach " + std::to_string(arm) + " " + body);
    const int id = mj_name2id(kitchen->model.get(), mjOBJ_BODY, body.c_str());
    weld_to_hand(kitchen->model.get(), kitchen->data.get(), kitchen->body->robot().arm(arm), id);
    return true;
  };
  hooks.detach = [&](int arm) { calls.push_back("detach " + std::to_string(arm)); };
  testing::Kitchen k(1, hooks);
  kitchen = &k;
  Embodiment& body = *k.body;
  const int left = body.arm("left");
  // Put the cup between the open fingers and enclose it.
  body.controller().set_gripper(left, 0.04);
  body.controller().wait_gripper(left);
  body.sync();
  const Pose tcp = autoexp::planner::site_pose(k.data.get(), body.robot().arm(left).tcp_site);
  Pose cup = tcp;
  cup.linear() =
      Eigen::AngleAxisd(autoexp::planner::yaw_of(tcp), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cup.translation().z() -= 0.045;  // body frame at the cup's bottom
  k.place("cup_0", cup);
  const Outcome grasped = body.enclose(left, "cup_0");
  INFO(to_json(grasped).dump());
  REQUIRE(grasped.ok());
  CHECK(body.held_object(left) == "cup_0");
  // It stays put while driving a bit...
  REQUIRE(body.navigate({0.3, 0.2, 0.3}).ok());
  CHECK(body.in_hand_displacement(left) < 0.002);
  // ...until the grasp gives way (weld off, fingers open): the next drive reports the loss.
  release_weld(k.model.get(), body.robot().arm(left));
  body.controller().set_gripper(left, 0.04);
  const Outcome lost = body.navigate({0.0, 0.0, 0.0});
  INFO(to_json(lost).dump());
  CHECK(lost.failure == Failure::kObjectLost);
  CHECK_THAT(lost.detail, Catch::Contains("cup_0"));
  REQUIRE(calls.size() == 1);
  CHECK(calls[0] == "attach 0 cup_0");
  body.release(left);
  CHECK(calls.back() == "detach 0");
}

TEST_CASE("process: the same seed replays the same motions bit for bit", "[determinism]") {
  auto run = [](std::uint64_t seed) {
    testing::Kitchen k(seed);
    Embodiment& body = *k.body;
    REQUIRE(body.navigate({0.4, 0.9, 1.2}).ok());
    const Outcome reach = body.reach(
        body.arm("right"), autoexp::planner::make_pose_rpy({0.76, 1.41, 0.95}, 0, 0.3, 1.2));
    INFO(to_json(reach).dump());
    REQUIRE(reach.ok());
    return std::vector<double>(k.data->qpos, k.data->qpos + k.model->nq);
  };
  const auto a = run(21);
  const auto b = run(21);
  CHECK(a == b);
}

TEST_CASE("process: knowledge-base grasps become grasp frames facing away from the robot",
          "[grasp]") {
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const Grasp* side = nullptr;
  const Grasp* top = nullptr;
  for (const Grasp& g : kb.grasps("cup")) {
    if (g.name == "side") side = &g;
    if (g.name == "top") top = &g;
  }
  REQUIRE(side != nullptr);
  REQUIRE(top != nullptr);
  CHECK(grasp_frames(*side).size() == 1);
  CHECK(grasp_frames(*top).size() == 8);  // symmetry 0: any rotation about z, every 45 degrees
  // Cup turned a quarter (handle along world +y), robot south of it: the side grasp approaches
  // along +y; tipped down, its approach points below the horizon.
  const Pose cup = autoexp::planner::make_pose_rpy({0.5, 2.0, 0.86}, 0, 0, M_PI / 2);
  const Pose level = choose_grasp_frame(*side, cup, Eigen::Vector3d(0.5, 1.3, 0.0));
  const Eigen::Vector3d approach = (cup * level).linear().col(0);
  CHECK(approach.isApprox(Eigen::Vector3d(0, 1, 0), 1e-9));
  const Pose tipped = choose_grasp_frame(*side, cup, Eigen::Vector3d(0.5, 1.3, 0.0), 0.5);
  CHECK((cup * tipped).linear().col(0).z() == Approx(-std::sin(0.5)));
  CHECK((cup * tipped).translation().z() == Approx(0.86 + 0.05));
  // The top grasp of the symmetric variants that faces away from a robot in the west.
  const Pose from_west = choose_grasp_frame(*top, cup, Eigen::Vector3d(-1.0, 2.0, 0.0));
  CHECK((cup * from_west).linear().col(0).z() == Approx(-1.0));
  // Every frame is a proper rotation, also for a hand-made grasp whose axes are slightly off.
  Grasp skew = *side;
  skew.closing = {0.0005, 1.0, 0.0};
  for (const Pose& f : grasp_frames(skew)) {
    CHECK((f.linear().transpose() * f.linear()).isIdentity(1e-12));
    CHECK(f.linear().determinant() == Approx(1.0));
  }
  // A robot straight above the object: no preferred side, still a valid frame (the first).
  const Pose above = choose_grasp_frame(*top, cup, cup.translation());
  CHECK(above.isApprox(grasp_frames(*top).front(), 1e-12));
}

TEST_CASE("process: a base left touching furniture backs out of contact and drives on",
          "[navigate]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const autoexp::planner::RobotModel robot(k.model.get(), k.config);
  // Pressed 1 cm into the kitchen island's north side (it spans y -1.2 .. -0.4).
  const autoexp::planner::BasePose stuck{-0.7, -0.4 + 0.324, 0.0};
  robot.set_base_pose(k.data.get(), stuck);
  for (const auto* j : {&robot.base_x(), &robot.base_y(), &robot.base_yaw()}) {
    if (j->actuator >= 0) k.data->ctrl[j->actuator] = k.data->qpos[j->qpos];
  }
  mj_forward(k.model.get(), k.data.get());
  body.sync();
  const Outcome o = body.navigate({0.5, 0.6, 0.0});
  INFO(to_json(o).dump());
  CHECK(o.ok());
}

TEST_CASE("process: base_pose_free tells a free stand from one inside the island", "[navigate]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  CHECK(body.base_pose_free({0.5, 0.6, 0.0}));
  CHECK_FALSE(body.base_pose_free({-0.7, -0.6, 0.0}));  // the island spans y -1.2 .. -0.4
  // Asking changes nothing: the robot still stands where it stood.
  const auto here = body.robot().base_pose(body.data());
  CHECK(here.x == Approx(0.0).margin(0.01));
  CHECK(here.y == Approx(0.0).margin(0.01));
}

TEST_CASE("process: a loose object against the arm does not keep it from parking", "[park]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int arm = body.arm("left");
  // A cup (known to the planning scene) held against the outside of the parked left elbow,
  // as a dropped object can come to rest.
  body.scene().register_object("cup_0");
  const int elbow = mj_name2id(k.model.get(), mjOBJ_BODY, "l_elbow_flex_link");
  const double* at = k.data->xpos + 3 * elbow;
  k.place("cup_0", autoexp::planner::make_pose(Eigen::Vector3d(at[0], at[1] + 0.07, at[2] - 0.05),
                                               Eigen::Quaterniond::Identity()));
  bool touching = false;
  for (const auto& c : body.scene().collisions()) touching = touching || c.body2 == "cup_0";
  REQUIRE(touching);
  const Outcome o = body.park(arm);
  INFO(to_json(o).dump());
  CHECK(o.ok());
}

TEST_CASE("process: an object dropped onto the robot does not block the park pose", "[park]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int arm = body.arm("left");
  // Where the parked left hand is, then the arm raised out of the way.
  const int palm = mj_name2id(k.model.get(), mjOBJ_BODY, "l_gripper_palm_link");
  const int palm_geom = k.model->body_geomadr[palm];
  const Eigen::Vector3d parked_palm(k.data->geom_xpos[3 * palm_geom],
                                    k.data->geom_xpos[3 * palm_geom + 1],
                                    k.data->geom_xpos[3 * palm_geom + 2]);
  Eigen::VectorXd away = body.robot().arm(arm).park;
  away[0] += 0.6;  // shoulder pan: the arm out to the side
  away[1] -= 0.3;  // shoulder lift: and up
  REQUIRE(body.reach_joints(arm, away, "raise").ok());
  // A spoon fell where the parked hand goes, on the robot's base (it rides along).
  body.scene().register_object("spoon_0");
  k.place("spoon_0", autoexp::planner::make_pose(parked_palm, Eigen::Quaterniond::Identity()));
  {
    autoexp::planner::PlanningScene::StateScope keep(body.scene());
    body.scene().set_arm(arm, body.robot().arm(arm).park);
    const double padding = body.scene().set_padding(0.0);
    bool blocks = false;
    for (const auto& c : body.scene().collisions()) blocks = blocks || c.body2 == "spoon_0";
    body.scene().set_padding(padding);
    REQUIRE(blocks);  // the park pose goes through it
  }
  const Outcome o = body.park(arm);
  INFO(to_json(o).dump());
  CHECK(o.ok());
}

TEST_CASE("process: an object believed where the arm already is does not keep it from moving",
          "[park]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int arm = body.arm("left");
  // The planning scene believes a spoon through the parked left upper arm (a stale pose: the
  // real spoon is in its drawer). The arm is physically there, so the spoon is not.
  body.scene().register_object("spoon_0");
  const int upper_arm = mj_name2id(k.model.get(), mjOBJ_BODY, "l_upper_arm_roll_link");
  const int g = k.model->body_geomadr[upper_arm];
  const Eigen::Vector3d inside(k.data->geom_xpos[3 * g], k.data->geom_xpos[3 * g + 1],
                               k.data->geom_xpos[3 * g + 2]);
  body.scene().add_object("spoon_0",
                          autoexp::planner::make_pose(inside, Eigen::Quaterniond::Identity()));
  {
    body.sync();
    bool overlaps = false;
    for (const auto& c : body.scene().collisions()) overlaps = overlaps || c.body2 == "spoon_0";
    REQUIRE(overlaps);
  }
  Eigen::VectorXd away = body.robot().arm(arm).park;
  away[0] += 0.6;
  away[1] -= 0.3;
  const Outcome o = body.reach_joints(arm, away, "raise");
  INFO(to_json(o).dump());
  CHECK(o.ok());
}

TEST_CASE("process: an arm held a degree off its park pose counts as parked", "[park]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int arm = body.arm("left");
  Eigen::VectorXd raised = body.robot().arm(arm).park;
  raised[5] -= 0.5;  // wrist flex
  REQUIRE(body.reach_joints(arm, raised, "raise").ok());
  // Something holds the wrist 0.02 rad short of its park angle (as a door the hand rests
  // against): in the simulation its range ends there (the planning scene does not know).
  const int wrist = mj_name2id(k.model.get(), mjOBJ_JOINT, "l_wrist_flex_joint");
  k.model->jnt_range[2 * wrist + 1] = body.robot().arm(arm).park[5] - 0.02;
  const Outcome parked = body.park(arm);
  INFO(to_json(parked).dump());
  CHECK(parked.ok());
  const double off =
      std::abs(k.data->qpos[k.model->jnt_qposadr[wrist]] - body.robot().arm(arm).park[5]);
  CHECK(off > body.config().arm_tracking.settle_angular);
  CHECK(off < body.config().park_tolerance);
  // Driving does not try to park it again.
  const std::size_t motions = body.log().size();
  REQUIRE(body.navigate({0.3, 0.0, 0.0}).ok());
  for (std::size_t i = motions; i < body.log().size(); ++i)
    CHECK(body.log()[i].primitive != "park");
}

TEST_CASE("process: a robot whose park pose would go through an open drawer steps away to park",
          "[park][navigate]") {
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int arm = body.arm("left");
  const BasePose home = body.robot().base_pose(k.data.get());
  const int drawer = mj_name2id(k.model.get(), mjOBJ_JOINT, "island_drawer_left_joint");
  k.data->qpos[k.model->jnt_qposadr[drawer]] = 0.45;  // pulled out over the floor
  mj_forward(k.model.get(), k.data.get());
  body.sync();
  // A stand beside the open drawer (the base fits under it) where the arm, raised, is free but
  // parked would go through the drawer, as after working in it.
  Eigen::VectorXd raised(7);
  raised << 0.0, -0.5, 0.0, -2.0, 0.0, -0.5, 0.0;  // upper arm raised, forearm folded
  REQUIRE(body.reach_joints(arm, raised, "raise").ok());
  auto& scene = body.scene();
  std::optional<BasePose> stand;
  {
    autoexp::planner::PlanningScene::StateScope keep(scene);
    for (double x = -1.8; x <= -0.4 && !stand; x += 0.05)
      for (double y = -0.3; y <= 0.6 && !stand; y += 0.05)
        for (double yaw : {0.0, M_PI / 2, M_PI, -M_PI / 2}) {
          scene.set_base({x, y, yaw});
          scene.set_arm(arm, raised);
          if (scene.in_collision()) continue;
          scene.set_arm(arm, body.robot().arm(arm).park);
          if (!scene.in_collision()) continue;
          stand = BasePose{x, y, yaw};
          break;
        }
  }
  REQUIRE(stand);
  const autoexp::planner::RobotModel& robot = body.robot();
  k.data->qpos[robot.base_x().qpos] = stand->x;
  k.data->qpos[robot.base_y().qpos] = stand->y;
  k.data->qpos[robot.base_yaw().qpos] = stand->yaw;
  body.controller().hold_base(*stand);
  mj_forward(k.model.get(), k.data.get());
  body.sync();
  INFO("stand " << stand->x << ", " << stand->y << ", " << stand->yaw);
  const Outcome there = body.navigate(home);
  INFO(to_json(there).dump());
  CHECK(there.ok());
}

TEST_CASE("process: a milk box believed 8 mm beside where it stands is still grasped, not pushed",
          "[grasp][enclose]") {
  // Perception reports positions with a few millimetres of noise (perception.yaml: 5 mm std.
  // dev.). The fingers must straddle a 7 cm box with that much error: a finger landing on the
  // box's side pushes a tall box over instead of enclosing it.
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const Grasp* side = nullptr;
  for (const Grasp& g : kb.grasps("milk_box"))
    if (g.name == "side") side = &g;
  REQUIRE(side != nullptr);
  const Pose box = autoexp::planner::make_pose_rpy({0.75, 2.05, 0.861}, 0, 0, M_PI / 2);
  k.place("milk_box_0", box);
  const BasePose stand{0.75, 1.38, M_PI / 2};
  REQUIRE(body.navigate(stand).ok());
  REQUIRE(body.move_torso(0.3).ok());
  // Believed 8 mm to the east of the truth: across the approach (north), along the closing.
  body.scene().register_object("milk_box_0");
  body.scene().add_object("milk_box_0",
                          autoexp::planner::make_pose_rpy({0.758, 2.05, 0.861}, 0, 0, M_PI / 2));
  const Pose grasp = choose_grasp_frame(*side, box, Eigen::Vector3d(stand.x, stand.y, 0.0), 0.5);
  const Outcome picked = body.pick(body.arm("left"), "milk_box_0", grasp);
  INFO(to_json(picked).dump());
  CHECK(picked.ok());
  const Pose now = body.true_pose("milk_box_0");
  CHECK(now.translation().z() > 0.861 + 0.03);             // lifted
  CHECK(Eigen::Vector3d(now.linear().col(2)).z() > 0.95);  // upright in the hand
}

namespace {
/// Stands in front of the fridge, its door at `door_angle` (rad), close enough to reach the
/// back of the top shelf, and picks the milk box there with `arm` (side grasp) and lifts it.
Outcome lift_box_from_top_shelf(testing::Kitchen& k, int arm, double door_angle) {
  Embodiment& body = *k.body;
  const int door = mj_name2id(k.model.get(), mjOBJ_JOINT, "fridge_door_joint");
  k.data->qpos[k.model->jnt_qposadr[door]] = door_angle;
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const Grasp* side = nullptr;
  for (const Grasp& g : kb.grasps("milk_box"))
    if (g.name == "side") side = &g;
  REQUIRE(side != nullptr);
  const Pose box = autoexp::planner::make_pose_rpy({-2.571, 0.747, 1.14}, 0, 0, 0.0);
  k.place("milk_box_0", box);
  const BasePose stand{-1.852, 0.991, 3.468};
  REQUIRE(body.navigate(stand).ok());
  REQUIRE(body.move_torso(0.25).ok());
  body.scene().register_object("milk_box_0");
  body.scene().add_object("milk_box_0", box);
  const Pose grasp = choose_grasp_frame(*side, box, Eigen::Vector3d(stand.x, stand.y, 0.0), 0.5);
  Outcome o = body.pregrasp(arm, "milk_box_0", grasp, side->width);
  if (o.ok()) o = body.grasp(arm, "milk_box_0", grasp);
  if (o.ok()) o = body.enclose(arm, "milk_box_0");
  if (o.ok()) o = body.lift(arm);
  return o;
}
}  // namespace

TEST_CASE("process: a box taken from the fridge's top shelf is backed out to be carried",
          "[grasp][carry]") {
  // Standing close enough to reach the back of the shelf, the carry pose in front of the robot
  // lies inside the fridge: the base backs out with the box in the hand, then the arm carries.
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int right = body.arm("right");
  const Outcome lifted = lift_box_from_top_shelf(k, right, 1.3);
  INFO(to_json(lifted).dump());
  REQUIRE(lifted.ok());
  const BasePose before = body.robot().base_pose(k.data.get());
  const Outcome carried = body.carry(right);
  INFO(to_json(carried).dump());
  CHECK(carried.ok());
  const BasePose after = body.robot().base_pose(k.data.get());
  CHECK(std::hypot(after.x - before.x, after.y - before.y) > 0.1);  // it backed out
  CHECK(body.held_object(right) == "milk_box_0");
}

TEST_CASE("process: the hand beside the open fridge door carries the box nearer the middle",
          "[grasp][carry]") {
  // Campaign 23: learned robots took the milk box from the top shelf with the left hand, the
  // open door on that side (degree 0.64 of its 2 rad); backed out, the left upper arm still
  // swung into the door on its way to the carry pose beside the robot.
  testing::Kitchen k;
  Embodiment& body = *k.body;
  const int left = body.arm("left");
  const Outcome lifted = lift_box_from_top_shelf(k, left, 0.64 * 2.0);
  INFO(to_json(lifted).dump());
  REQUIRE(lifted.ok());
  const Outcome carried = body.carry(left);
  INFO(to_json(carried).dump());
  CHECK(carried.ok());
  CHECK(body.held_object(left) == "milk_box_0");
}

TEST_CASE("process: a drive that finds no way on retraces the drive that brought it there",
          "[navigate]") {
  // RRTConnect may not find the way back out of a narrow pocket (between a chair and the
  // table) that the last drive threaded into. Here the planner gets a single iteration, so
  // only straight lines are found: east of the island to its south-east corner, then to the
  // floor north of it — a straight line through the island (y -1.2 .. -0.4), while the way
  // back north and then west is two straight lines.
  testing::Kitchen k;
  ProcessConfig process;
  process.base_planning.max_iterations = 1;
  autoexp::planner::Physics hooks;
  hooks.model = k.model.get();
  hooks.data = k.data.get();
  Embodiment body(hooks, k.config, 1, process);
  const BasePose north_east{0.6, 0.3, 0.0};
  const BasePose south_east{0.6, -1.6, 0.0};
  const BasePose north_west{-1.0, 0.3, 0.0};
  REQUIRE(body.navigate(north_east).ok());
  REQUIRE(body.navigate(south_east).ok());
  const Outcome o = body.navigate(north_west);
  INFO(to_json(o).dump());
  REQUIRE(o.ok());
  const BasePose at = body.robot().base_pose(k.data.get());
  CHECK(std::hypot(at.x - north_west.x, at.y - north_west.y) < 0.03);
  // Straight through the island it would not have gone: it went back north first.
  const Outcome back = body.navigate(south_east);
  CHECK(back.ok());
}

TEST_CASE("process: beside an open drawer the base finds a way narrower than its padding",
          "[navigate]") {
  // Campaign 22's episode 107: with the sink's top drawer open, between it and the fridge,
  // every drive found no path with 3 cm of padding (and each found one with 1 cm); the robot
  // was taken for boxed in and gave its tasks up.
  testing::Kitchen k;
  const int drawer = mj_name2id(k.model.get(), mjOBJ_JOINT, "drawer_sink_top_joint");
  REQUIRE(drawer >= 0);
  const BasePose start{-1.604, 0.996, 1.664};
  const BasePose goal{-1.929, 1.259, 0.887};
  auto drive = [&](double relaxed_padding) {
    k.data->qpos[k.model->jnt_qposadr[drawer]] = k.model->jnt_range[2 * drawer + 1];
    k.data->qpos[k.body->robot().torso().qpos] = 0.25;  // the working height
    k.body->robot().set_base_pose(k.data.get(), start);
    mj_forward(k.model.get(), k.data.get());
    ProcessConfig process;
    process.base_planning.relaxed_padding = relaxed_padding;
    Embodiment body(autoexp::planner::Physics(k.model.get(), k.data.get()), k.config, 1, process);
    const Outcome o = body.navigate(goal);
    return std::make_pair(o, body.robot().base_pose(k.data.get()));
  };
  const auto [padded, stayed] = drive(0.03);
  INFO(to_json(padded).dump());
  CHECK(padded.failure == Failure::kLocationNotReached);
  CHECK_THAT(padded.detail, Catch::StartsWith("no path"));
  CHECK(std::hypot(stayed.x - start.x, stayed.y - start.y) < 0.02);
  const auto [relaxed, at] = drive(autoexp::planner::BasePlannerOptions{}.relaxed_padding);
  INFO(to_json(relaxed).dump());
  REQUIRE(relaxed.ok());
  CHECK(std::hypot(at.x - goal.x, at.y - goal.y) < 0.03);
}
