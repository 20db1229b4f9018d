// planner-bench: IK solves/s, arm plans (median/max ms over 50 seeded queries), base plans
// (median/max ms), and validity checks/s, in the world's kitchen (scenario/models) with the
// PR2-like robot. Times are CPU time of this process (CLOCK_PROCESS_CPUTIME_ID), i.e. one
// core's worth even when the machine is shared; the queries themselves are seeded.
// Goals (issue 5): arm plan median <= 30 ms, base plan median <= 150 ms, >= 30k checks/s.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "autoexp/build_info.h"
#include "learners/random.h"
#include "planner/arm_planner.h"
#include "planner/base_planner.h"
#include "planner/mujoco_ptr.h"

using namespace autoexp;
using namespace autoexp::planner;
namespace {

// CPU time of this process in ms.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}
struct Clock {
  using time_point = double;
  static double now() { return cpu_ms(); }
};
double ms_since(double t0) { return cpu_ms() - t0; }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a;
  in >> a;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = kSourceDir;
  const std::string model_path = argc > 1 ? argv[1] : root + "/scenario/models/kitchen.xml";
  const std::string robot_path = argc > 2 ? argv[2] : root + "/scenario/process/pr2_robot.yaml";
  ModelPtr model = load_model(model_path);
  DataPtr data = make_data(model.get());
  const RobotConfig config = load_robot_config(robot_path);
  PlanningScene scene(model.get(), config);
  const RobotModel& robot = scene.robot();
  for (int a = 0; a < robot.arm_count(); ++a)
    robot.set_arm_positions(data.get(), a, robot.arm(a).park);
  // Robot in front of the sink counter (top 0.86 m, front y = 1.9), torso up 0.3 m.
  robot.set_base_pose(data.get(), BasePose{0.75, 1.38, M_PI / 2});
  data->qpos[robot.torso().qpos] = 0.3;
  mj_forward(model.get(), data.get());
  scene.sync(data.get());
  std::printf("planner-bench: %s, load average %s\n", model_path.c_str(), load_average().c_str());

  // Validity checks: random arm configurations (arm planning, arm focus) and base poses
  // (navigation, whole-robot focus); the unfocused full MuJoCo pass for comparison.
  {
    Rng rng(1);
    const ArmModel& arm = robot.arm(0);
    const int n = 20000;
    std::vector<Eigen::VectorXd> configurations;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(arm.joints.size()));
      for (std::size_t j = 0; j < arm.joints.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = rng.uniform(arm.joints[j].lower, arm.joints[j].upper);
      configurations.push_back(q);
    }
    auto arm_rate = [&](bool focused, int& colliding) {
      colliding = 0;
      scene.sync(data.get());
      std::optional<PlanningScene::FocusScope> focus;
      if (focused) focus.emplace(scene, PlanningScene::Focus::kArm, 0);
      const double t0 = cpu_ms();
      for (const auto& q : configurations) {
        scene.set_arm(0, q);
        colliding += scene.in_collision() ? 1 : 0;
      }
      return n / (ms_since(t0) / 1000.0);
    };
    int colliding_full = 0;
    int colliding_focused = 0;
    const double full = arm_rate(false, colliding_full);
    const double focused = arm_rate(true, colliding_focused);
    scene.sync(data.get());
    std::vector<BasePose> poses;
    for (int i = 0; i < n; ++i)
      poses.push_back(
          BasePose{rng.uniform(-3, 3), rng.uniform(-2.5, 2.5), rng.uniform(-M_PI, M_PI)});
    int blocked = 0;
    double base_rate = 0.0;
    {
      auto focus = scene.focus_robot();
      const double t0 = cpu_ms();
      for (const auto& p : poses) {
        scene.set_base(p);
        blocked += scene.in_collision() ? 1 : 0;
      }
      base_rate = n / (ms_since(t0) / 1000.0);
    }
    std::printf(
        "validity checks: arm %.0f/s with arm focus (full MuJoCo pass %.0f/s; colliding states %d "
        "focused, %d full)\n",
        focused, full, colliding_focused, colliding_full);
    std::printf(
        "validity checks: whole robot on the base %.0f/s with robot focus (%d%% colliding)\n",
        base_rate, 100 * blocked / n);
    scene.sync(data.get());
  }

  // IK: reachable targets from forward kinematics of random collision-free configurations.
  {
    Rng rng(2);
    IkSolver ik(scene);
    std::vector<Pose> targets;
    const ArmModel& arm = robot.arm(0);
    while (targets.size() < 200) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(arm.joints.size()));
      for (std::size_t j = 0; j < arm.joints.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = rng.uniform(arm.joints[j].lower, arm.joints[j].upper);
      scene.set_arm(0, q);
      if (scene.in_collision()) continue;
      targets.push_back(ik.forward(0, q));
    }
    scene.sync(data.get());
    int solved = 0;
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < targets.size(); ++i) {
      IkOptions options;
      options.seed = i + 1;
      solved += ik.solve(0, targets[i], arm.park, options).success ? 1 : 0;
    }
    const double rate = static_cast<double>(targets.size()) / (ms_since(t0) / 1000.0);
    std::printf(
        "IK: %.0f solves/s from the park pose, %d/%zu reachable targets solved "
        "(collision-checked)\n",
        rate, solved, targets.size());
  }

  // Arm plans: 50 seeded queries, park → pre-grasp poses over the counter (side grasps tilted
  // 0.5 rad down), once as used (straight line first) and once forcing RRTConnect.
  {
    ArmPlanner planner(scene);
    Rng rng(3);
    std::vector<Pose> goals;
    IkSolver& ik = planner.ik();
    while (goals.size() < 50) {
      const Pose goal = make_pose_rpy(
          Eigen::Vector3d(rng.uniform(0.35, 1.0), rng.uniform(1.85, 2.1), rng.uniform(0.95, 1.15)),
          0.0, 0.5, M_PI / 2);
      if (ik.solve(0, goal, robot.arm(0).park).success) goals.push_back(goal);
    }
    for (bool straight : {true, false}) {
      std::vector<double> times;
      int ok = 0;
      int lines = 0;
      std::size_t checks = 0;
      int recheck_failures = 0;
      for (std::size_t i = 0; i < goals.size(); ++i) {
        ArmPlannerOptions options;
        options.seed = 100 + i;
        options.try_straight_line = straight;
        const auto t0 = Clock::now();
        const ArmPlanResult r = planner.plan_to_pose(0, robot.arm(0).park, goals[i], options);
        times.push_back(ms_since(t0));
        ok += r.status == MotionStatus::kSuccess ? 1 : 0;
        lines += r.straight_line ? 1 : 0;
        checks += r.checks;
        if (r.status == MotionStatus::kSuccess) {
          // Re-check at 10x the planner's resolution with no padding: does it touch anything?
          double extent = 0.0;
          for (const auto& j : robot.arm(0).joints)
            extent += (j.upper - j.lower) * (j.upper - j.lower);
          const double saved = scene.set_padding(0.0);
          recheck_failures +=
              planner.first_invalid_segment(r.path, 0.0001 * std::sqrt(extent)) >= 0 ? 1 : 0;
          scene.set_padding(saved);
        }
      }
      double all = 0.0;
      for (double t : times) all += t;
      std::printf(
          "arm plans (%s): median %.1f ms, p90 %.1f ms, max %.1f ms over %zu queries; %d solved, "
          "%d straight lines, %.0f checks/query, %.0f checks/s inside planning\n",
          straight ? "straight line first" : "RRTConnect forced", percentile(times, 0.5),
          percentile(times, 0.9), percentile(times, 1.0), goals.size(), ok, lines,
          static_cast<double>(checks) / static_cast<double>(goals.size()),
          static_cast<double>(checks) / (all / 1000.0));
      std::printf(
          "  re-checked at 10x finer resolution without padding: %d of %d paths touch anything\n",
          recheck_failures, ok);
    }
  }

  // Base plans: seeded start/goal pairs in the free floor (around the island and table).
  {
    for (int a = 0; a < robot.arm_count(); ++a)
      robot.set_arm_positions(data.get(), a, robot.arm(a).park);
    data->qpos[robot.torso().qpos] = 0.0;
    robot.set_base_pose(data.get(), BasePose{0, 0, 0});
    mj_forward(model.get(), data.get());
    scene.sync(data.get());
    BasePlanner planner(scene);
    Rng rng(4);
    std::vector<BasePose> free_poses;
    while (free_poses.size() < 60) {
      const BasePose p{rng.uniform(-2.6, 2.6), rng.uniform(-2.1, 1.5), rng.uniform(-M_PI, M_PI)};
      if (!planner.blocked(p, 0.03)) free_poses.push_back(p);
    }
    std::vector<double> times;
    int ok = 0;
    int lines = 0;
    for (std::size_t i = 0; i + 1 < free_poses.size(); i += 2) {
      BasePlannerOptions options;
      options.seed = 200 + i;
      const auto t0 = Clock::now();
      const BasePlanResult r = planner.plan(free_poses[i], free_poses[i + 1], options);
      times.push_back(ms_since(t0));
      ok += r.status == MotionStatus::kSuccess ? 1 : 0;
      lines += r.straight_line ? 1 : 0;
    }
    std::printf(
        "base plans: median %.1f ms, p90 %.1f ms, max %.1f ms over %zu queries; %d solved, %d "
        "straight lines\n",
        percentile(times, 0.5), percentile(times, 0.9), percentile(times, 1.0), times.size(), ok,
        lines);
  }
  return 0;
}
