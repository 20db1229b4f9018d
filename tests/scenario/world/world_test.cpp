// Tests of scenario/world/world.h and scene.h: the default kitchen loads without
// interpenetration, nothing at rest drifts, sleeping objects wake when something comes near,
// drawers carry their contents, grasp welds hold and release, gravity compensation holds arms,
// cam hinges shut the fridge and the cupboard.
#include "scenario/world/world.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scenario/world/scene.h"
#include "scenario/world/scene_sampler.h"

using namespace autoexp::scenario;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

World::Options no_sleep() {
  World::Options o;
  o.sleep = false;
  return o;
}

/// Damped least squares on one arm: brings the TCP to `target` with its x axis along
/// `approach` and its y axis along `closing` (world frame). Kinematic (qpos only).
void reach(World& w, Arm arm, const Vec3& target, const Vec3& approach, const Vec3& closing) {
  mjModel* m = w.model();
  mjData* d = w.data();
  const std::string p = arm_prefix(arm);
  const int site = mj_name2id(m, mjOBJ_SITE, (p + "_gripper_tool_frame").c_str());
  const char* names[7] = {"shoulder_pan", "shoulder_lift", "upper_arm_roll", "elbow_flex",
                          "forearm_roll", "wrist_flex",    "wrist_roll"};
  int dofs[7], qadr[7];
  for (int k = 0; k < 7; ++k) {
    const int j = mj_name2id(m, mjOBJ_JOINT, (p + "_" + names[k] + "_joint").c_str());
    dofs[k] = m->jnt_dofadr[j];
    qadr[k] = m->jnt_qposadr[j];
  }
  // start from an elbow-up configuration above the table
  const double seed[7] = {0.0, -0.3, 3.14, -1.2, 0.0, -0.8, 0.0};
  for (int k = 0; k < 7; ++k)
    d->qpos[qadr[k]] = arm == Arm::kLeft ? seed[k] : (k % 2 == 0 ? -seed[k] : seed[k]);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  for (int it = 0; it < 300; ++it) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const mjtNum* x = d->site_xpos + 3 * site;
    const mjtNum* R = d->site_xmat + 9 * site;  // row-major; column k = axis k
    double err[6];
    for (int k = 0; k < 3; ++k) err[k] = target[k] - x[k];
    // orientation error: 0.5 * sum(current_axis x desired_axis) for x and y axes
    const double cx[3] = {R[0], R[3], R[6]}, cy[3] = {R[1], R[4], R[7]};
    auto cross = [](const double* a, const Vec3& b, double* out) {
      out[0] = a[1] * b[2] - a[2] * b[1];
      out[1] = a[2] * b[0] - a[0] * b[2];
      out[2] = a[0] * b[1] - a[1] * b[0];
    };
    double ex[3], ey[3];
    cross(cx, approach, ex);
    cross(cy, closing, ey);
    for (int k = 0; k < 3; ++k) err[3 + k] = 0.5 * (ex[k] + ey[k]);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    // J (6x7) for this arm; dq = J^T (J J^T + l I)^-1 err
    double J[6][7];
    for (int k = 0; k < 7; ++k) {
      for (int r = 0; r < 3; ++r) {
        J[r][k] = jacp[r * m->nv + dofs[k]];
        J[3 + r][k] = jacr[r * m->nv + dofs[k]];
      }
    }
    double A[36];
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        double s = 0;
        for (int k = 0; k < 7; ++k) s += J[r][k] * J[c][k];
        A[6 * r + c] = s + (r == c ? 1e-4 : 0.0);
      }
    }
    double y[6];
    mju_copy(y, err, 6);
    mju_cholFactor(A, 6, 0);
    mju_cholSolve(y, A, y, 6);
    for (int k = 0; k < 7; ++k) {
      double dq = 0;
      for (int r = 0; r < 6; ++r) dq += J[r][k] * y[r];
      const int j = m->dof_jntid[dofs[k]];
      d->qpos[qadr[k]] =
          std::clamp(d->qpos[qadr[k]] + 0.5 * dq, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
    }
  }
  ArmJoints q;
  for (int k = 0; k < 7; ++k) q[k] = d->qpos[qadr[k]];
  w.set_arm(arm, q);
  mj_forward(m, d);
}

int actuator(World& w, const char* name) {
  const int a = mj_name2id(w.model(), mjOBJ_ACTUATOR, name);
  REQUIRE(a >= 0);
  return a;
}

}  // namespace

TEST_CASE("world: the default kitchen loads with every documented name", "[world]") {
  World w(kb(), default_scene_spec());
  const mjModel* m = w.model();
  for (const char* body : {"base_link", "torso_lift_link", "head_tilt_link", "l_gripper_palm_link",
                           "r_gripper_palm_link", "cupboard_door", "fridge_door", "dishwasher_door",
                           "drawer_sink_top", "island_drawer_left"}) {
    CHECK(mj_name2id(m, mjOBJ_BODY, body) >= 0);
  }
  for (const char* site : {"l_gripper_tool_frame", "r_gripper_tool_frame", "head_camera_site",
                           "meal_table_seat_0", "meal_table_seat_1"}) {
    CHECK(mj_name2id(m, mjOBJ_SITE, site) >= 0);
  }
  CHECK(mj_name2id(m, mjOBJ_CAMERA, "head_camera") >= 0);
  CHECK(mj_name2id(m, mjOBJ_EQUALITY, "l_grasp") >= 0);
  CHECK(m->nu == 22);
  for (const auto& o : w.objects()) {
    INFO(o.name);
    CHECK(w.location_at(w.object_pose(o.name).position) == o.location);
  }
  const Vec3 base = w.base_pose();
  CHECK(base[0] == Approx(0).margin(1e-3));
}

TEST_CASE("world: objects_default.xml is what the scene builder writes", "[world]") {
  std::ifstream in(default_models_dir() / "objects_default.xml");
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == objects_xml(kb(), default_scene_spec()));
}

TEST_CASE("world: nothing at rest drifts more than 1 mm in 60 s", "[world][slow]") {
  World w(kb(), default_scene_spec(), no_sleep());
  std::vector<Vec3> start;
  for (const auto& o : w.objects()) start.push_back(w.object_pose(o.name).position);
  const Vec3 base = w.base_pose();
  w.step(30000);
  for (std::size_t i = 0; i < start.size(); ++i) {
    INFO(w.objects()[i].name);
    CHECK(distance(start[i], w.object_pose(w.objects()[i].name).position) < 0.001);
  }
  CHECK(distance(base, w.base_pose()) < 0.001);
  for (const auto& c : kb().containers()) {
    INFO(c);
    CHECK(w.opening_degree(c) < 0.01);
  }
}

TEST_CASE("world: a sampled scene stays at rest for 60 s", "[world][slow]") {
  const KitchenLayout layout(kb());
  const auto e = sample_episode(kb(), layout, {{"object-availability-factor", 2.0}}, 3);
  World w(kb(), e.scene, no_sleep());
  std::vector<Vec3> start;
  for (const auto& o : w.objects()) start.push_back(w.object_pose(o.name).position);
  REQUIRE(start.size() >= 10);
  w.step(30000);
  for (std::size_t i = 0; i < start.size(); ++i) {
    INFO(w.objects()[i].name << " at " << w.objects()[i].location);
    CHECK(distance(start[i], w.object_pose(w.objects()[i].name).position) < 0.001);
  }
}

TEST_CASE("world: cups standing on a newspaper on the table stay where they were put",
          "[world][slow]") {
  // A free body on a free body: a load off the newspaper's centre creeps a little under soft
  // contacts (measured 2.9 mm here); one hanging over its edge slid off (a plate, 12 cm in
  // 1000 s), which is why the plans put down only what wholly fits on it.
  SceneSpec spec = default_scene_spec();
  spec.objects.push_back(
      {"newspaper_0", "newspaper", "meal_table", {1.7, -1.6, 0.7405}, 0.4, false, "clutter"});
  spec.objects.push_back({"cup_1", "cup", "meal_table", {1.7, -1.6, 0.7527}, 0.0, false, "extra"});
  spec.objects.push_back(
      {"newspaper_1", "newspaper", "meal_table", {2.4, -1.6, 0.7405}, 0.4, false, "clutter"});
  // Near a corner of the newspaper (the cup's disc 1 cm inside its edges).
  spec.objects.push_back(
      {"cup_2", "cup", "meal_table", {2.469, -1.506, 0.7527}, 0.0, false, "extra"});
  World w(kb(), spec, no_sleep());
  w.step(200);  // settle
  std::map<std::string, Vec3> start;
  for (const char* name : {"newspaper_0", "cup_1", "newspaper_1", "cup_2"}) {
    start[name] = w.object_pose(name).position;
  }
  CHECK(start["cup_1"][2] > start["newspaper_0"][2] + 0.011);  // on it, not through it
  w.step(30000);
  auto moved = [&](const std::string& name) {
    return distance(start[name], w.object_pose(name).position);
  };
  CHECK(moved("cup_1") < 0.001);
  CHECK(moved("newspaper_0") < 0.001);
  CHECK(moved("cup_2") < 0.005);
  CHECK(moved("newspaper_1") < 0.001);
}

TEST_CASE("world: resting objects sleep and wake when the robot comes near", "[world]") {
  SceneSpec spec = default_scene_spec();
  // a cup on the counter in line with the left arm of a robot facing the sink counter
  spec.objects.push_back({"cup_1", "cup", "sink_area", {0.112, 2.1, 0.86}, 0.0, false, "extra"});
  spec.robot_start = {0.3, 1.45, M_PI / 2};
  World w(kb(), spec);
  w.step(200);
  CHECK(w.sleeping_count() == static_cast<int>(w.objects().size()));
  const Vec3 cup = w.object_pose("cup_1").position;
  // raise the torso, then stretch the left arm forward over the counter
  const int torso = actuator(w, "torso_lift_joint");
  for (int i = 1; i <= 500; ++i) {
    w.data()->ctrl[torso] = 0.2 * i / 500.0;
    w.step();
  }
  const ArmJoints park = park_pose(Arm::kLeft);
  const char* joints[7] = {"l_shoulder_pan_joint",   "l_shoulder_lift_joint",
                           "l_upper_arm_roll_joint", "l_elbow_flex_joint",
                           "l_forearm_roll_joint",   "l_wrist_flex_joint",
                           "l_wrist_roll_joint"};
  int ids[7];
  for (int k = 0; k < 7; ++k) ids[k] = actuator(w, joints[k]);
  bool woke = false;
  double moved_at_wake = -1;
  for (int i = 1; i <= 1500 && !woke; ++i) {
    for (int k = 0; k < 7; ++k) w.data()->ctrl[ids[k]] = park[k] * (1 - i / 1500.0);
    w.step();
    if (!w.asleep("cup_1")) {
      woke = true;
      moved_at_wake = distance(cup, w.object_pose("cup_1").position);
    }
  }
  CHECK(woke);
  CHECK(moved_at_wake == Approx(0.0).margin(1e-6));  // woken before anything touched it
  CHECK(w.asleep("milk_box_0"));                     // far away in the fridge
}

TEST_CASE("world: stepping with raw mj_step in between never teleports objects", "[world]") {
  World w(kb(), default_scene_spec());
  w.step(200);
  REQUIRE(w.asleep("bowl_0"));
  // move the bowl by hand, step MuJoCo directly, then continue with World::step
  const int b = w.object_body("bowl_0");
  const int q = w.model()->jnt_qposadr[w.model()->body_jntadr[b]];
  w.data()->qpos[q] += 0.1;
  mj_step(w.model(), w.data());
  w.step(100);
  CHECK(w.object_pose("bowl_0").position[0] == Approx(-0.3 + 0.1).margin(0.002));
}

TEST_CASE("world: a drawer pulled open carries its cutlery", "[world]") {
  World w(kb(), default_scene_spec());
  w.step(200);
  REQUIRE(w.asleep("spoon_0"));
  const Vec3 spoon = w.object_pose("spoon_0").position;
  const Container& drawer = kb().container("drawer_sink_top");
  const int j = mj_name2id(w.model(), mjOBJ_JOINT, drawer.joint.c_str());
  const int dof = w.model()->jnt_dofadr[j];
  // pull it like a robot would: follow a target moving out at 0.15 m/s to 90% open
  const double goal = drawer.joint_value(0.9);
  for (int i = 0; i < 3000; ++i) {
    const double target = std::min(goal, 0.15 * i * w.model()->opt.timestep);
    const double q = w.joint_position(drawer.joint);
    w.data()->qfrc_applied[dof] = 400.0 * (target - q) - 60.0 * w.data()->qvel[dof];
    w.step();
  }
  w.data()->qfrc_applied[dof] = 0.0;
  w.step(500);
  CHECK(w.is_open("drawer_sink_top"));
  const double travel = w.joint_position(drawer.joint);
  const Vec3 moved = w.object_pose("spoon_0").position;
  // the drawer opens toward -y; the spoon moved with it
  CHECK(spoon[1] - moved[1] == Approx(travel).margin(0.02));
  CHECK(std::abs(moved[2] - spoon[2]) < 0.005);
}

TEST_CASE("world: grasp fixation welds an object only when both fingers touch it", "[world]") {
  SceneSpec spec = default_scene_spec();
  for (auto& o : spec.objects) {
    if (o.name == "bowl_0") o.position = {-0.2, -0.55, 0.92};  // 15 cm from the island edge
  }
  World w(kb(), spec);
  const std::string cup = "bowl_0";
  // stand in front of the island, facing it (south), and open the left gripper
  w.set_base({-0.2, 0.0, -M_PI / 2});
  const int torso = actuator(w, "torso_lift_joint");
  w.data()->qpos[w.model()->jnt_qposadr[mj_name2id(w.model(), mjOBJ_JOINT, "torso_lift_joint")]] =
      0.2;
  w.data()->ctrl[torso] = 0.2;
  w.step(50);
  const int grip = actuator(w, "l_gripper");
  w.data()->ctrl[grip] = 0.04;
  w.step(200);
  CHECK_FALSE(w.attach(Arm::kLeft, cup));  // not touching
  // top grasp on the rim facing the robot: the rim at the bowl's yaw + 90 degrees
  const Pose bowl = w.object_pose(cup);
  const Grasp& rim = kb().grasps("bowl")[0];
  const double yaw = 2 * std::atan2(bowl.quaternion[3], bowl.quaternion[0]) + M_PI / 2;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec3 target{bowl.position[0] + c * rim.position[0], bowl.position[1] + s * rim.position[0],
                    bowl.position[2] + rim.position[2] - 0.01};
  reach(w, Arm::kLeft, target, {0, 0, -1}, {c, s, 0});
  w.step(100);
  w.data()->ctrl[grip] = 0.0;  // close
  w.step(300);
  REQUIRE(w.fingers_touch(Arm::kLeft, cup));
  REQUIRE(w.attach(Arm::kLeft, cup));
  CHECK(w.attached(Arm::kLeft) == cup);
  CHECK_FALSE(w.attach(Arm::kRight, cup, true));  // already held
  // lift the torso by 10 cm: the bowl rises with the hand
  const Vec3 before = w.object_pose(cup).position;
  for (int i = 1; i <= 1000; ++i) {
    w.data()->ctrl[torso] = 0.2 + 0.1 * i / 1000.0;
    w.step();
  }
  w.step(500);
  const Vec3 lifted = w.object_pose(cup).position;
  CHECK(lifted[2] - before[2] == Approx(0.1).margin(0.005));
  CHECK(std::abs(lifted[0] - before[0]) < 0.01);
  // release: it falls back onto the island
  w.detach(Arm::kLeft);
  w.data()->ctrl[grip] = 0.04;
  w.step(1000);
  CHECK_FALSE(w.attached(Arm::kLeft));
  CHECK(w.object_pose(cup).position[2] == Approx(0.92).margin(0.01));
}

TEST_CASE("world: gravity compensation holds the arms in the park pose", "[world]") {
  World w(kb(), default_scene_spec());
  const int j = mj_name2id(w.model(), mjOBJ_JOINT, "l_shoulder_lift_joint");
  w.step(1000);
  CHECK(w.joint_position("l_shoulder_lift_joint") == Approx(park_pose(Arm::kLeft)[1]).margin(1e-3));
  CHECK(j >= 0);
  World sag(kb(), default_scene_spec(), [] {
    World::Options o;
    o.gravity_compensation = false;
    return o;
  }());
  sag.step(1000);
  CHECK(std::abs(sag.joint_position("l_shoulder_lift_joint") - park_pose(Arm::kLeft)[1]) > 2e-3);
}

TEST_CASE("world: containers open and close kinematically", "[world]") {
  World w(kb(), default_scene_spec());
  w.set_opening_degree("fridge", 1.0);
  CHECK(w.opening_degree("fridge") == Approx(1.0));
  CHECK(w.is_open("fridge"));
  w.set_opening_degree("fridge", 0.2);
  CHECK_FALSE(w.is_open("fridge"));
  CHECK_THROWS_AS(w.opening_degree("attic"), std::out_of_range);
  CHECK_THROWS_AS(w.object_pose("teapot_0"), std::out_of_range);
}

TEST_CASE("world: the fridge and cupboard doors pull themselves shut over the last of their swing",
          "[world]") {
  // Cam hinges (furniture.yaml `self-closing`): let go below the degree, the door closes; let
  // go beyond it, the door stays where it was left.
  World w(kb(), default_scene_spec(), no_sleep());
  for (const char* door : {"fridge", "cupboard"}) {
    const double below = kb().container(door).self_closing_degree;
    REQUIRE(below > 0.1);
    INFO(door);
    w.set_opening_degree(door, below - 0.05);
    w.step(static_cast<int>(1.5 / w.model()->opt.timestep));
    CHECK(w.opening_degree(door) < 0.01);
    w.set_opening_degree(door, below + 0.1);
    w.step(static_cast<int>(1.5 / w.model()->opt.timestep));
    CHECK(w.opening_degree(door) == Approx(below + 0.1).margin(0.01));
  }
}
