// Benchmark: simulation steps per second of the full kitchen (robot, furniture, objects) at
// the model's timestep (6 ms) while the robot drives, turns, lifts its torso and swings both
// arms. Prints one line per configuration: steps/s, real-time factor, contacts, sleeping
// objects. Goal (issue 4): >= 10,000 steps/s on one core.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <string>

#include "scenario/knowledge/knowledge.h"
#include "scenario/world/scene.h"
#include "scenario/world/world.h"

using namespace autoexp::scenario;

namespace {

struct Result {
  double steps_per_second = 0;      // wall clock
  double steps_per_cpu_second = 0;  // this process's CPU time (less sensitive to other load)
  double mean_contacts = 0;
  double mean_sleeping = 0;
};

/// Runs `steps` steps with the robot moving and returns the figures (wall time).
Result run(const KnowledgeBase& kb, const SceneSpec& spec, bool sleep, int steps) {
  World::Options options;
  options.sleep = sleep;
  World w(kb, spec, options);
  mjModel* m = w.model();
  mjData* d = w.data();
  const int vx = mj_name2id(m, mjOBJ_ACTUATOR, "base_x_joint");
  const int vy = mj_name2id(m, mjOBJ_ACTUATOR, "base_y_joint");
  const int vyaw = mj_name2id(m, mjOBJ_ACTUATOR, "base_yaw_joint");
  const int torso = mj_name2id(m, mjOBJ_ACTUATOR, "torso_lift_joint");
  const char* names[7] = {"shoulder_pan", "shoulder_lift", "upper_arm_roll", "elbow_flex",
                          "forearm_roll", "wrist_flex",    "wrist_roll"};
  int arm[2][7];
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 7; ++k) {
      arm[s][k] = mj_name2id(m, mjOBJ_ACTUATOR,
                             fmt::format("{}_{}_joint", s ? "r" : "l", names[k]).c_str());
    }
  }
  const ArmJoints park = park_pose(Arm::kLeft);
  double contacts = 0, sleeping = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int i = 0; i < steps; ++i) {
    const double t = d->time;
    d->ctrl[vx] = 0.3 * std::cos(1.5 * t);
    d->ctrl[vy] = 0.3 * std::sin(1.5 * t);
    d->ctrl[vyaw] = 0.5 * std::sin(0.7 * t);
    d->ctrl[torso] = 0.1 + 0.08 * std::sin(0.5 * t);
    for (int s = 0; s < 2; ++s) {
      for (int k = 0; k < 7; ++k) {
        d->ctrl[arm[s][k]] = park[k] + 0.25 * std::sin(1.3 * t + k + 2 * s);
      }
    }
    w.step();
    contacts += d->ncon;
    sleeping += w.sleeping_count();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return {steps / seconds, steps / cpu, contacts / steps, sleeping / steps};
}

/// The default scene plus `extra` more objects at usual places (a big episode).
SceneSpec crowded(const KnowledgeBase& kb, int extra) {
  SceneSpec spec = default_scene_spec();
  const std::pair<const char*, Vec3> more[] = {
      {"cup", {-2.0, 2.25, 0.47}},      {"cup", {-2.25, 2.0, 0.47}},
      {"plate", {-0.42, 2.2, 0.40}},    {"bowl", {-0.15, 2.2, 0.40}},
      {"spoon", {-1.3, 2.1, 0.697}},    {"butter_knife", {-1.1, -0.7, 0.717}},
      {"cup", {0.5, 2.1, 0.86}},        {"glass", {0.8, 2.2, 0.86}},
      {"milk_box", {-2.55, 0.6, 0.78}}, {"muesli_box", {-2.1, 2.2, 0.86}},
      {"vase", {2.4, -1.9, 0.74}},      {"newspaper", {1.9, -1.95, 0.74}}};
  for (int i = 0; i < extra && i < static_cast<int>(std::size(more)); ++i) {
    const std::string type = more[i].first;
    const std::string name = fmt::format("{}_{}", type, 10 + i);
    const double yaw = type == "spoon" || type == "butter_knife" ? 1.5708 : 0.0;
    spec.objects.push_back({name, type, "", more[i].second, yaw, true, "extra"});
  }
  (void)kb;
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  // usage: bench_world_step [STEPS [CONFIGURATION]] (configuration 0..3, default all)
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const double dt = 0.002;
  fmt::print("mj_step benchmark, timestep {} s, {} steps per configuration, robot moving\n", dt,
             steps);
  struct Config {
    const char* name;
    SceneSpec spec;
    bool sleep;
  };
  const Config configs[] = {
      {"default scene (8 objects), sleeping on ", default_scene_spec(), true},
      {"default scene (8 objects), sleeping off", default_scene_spec(), false},
      {"crowded scene (20 objects), sleeping on ", crowded(kb, 12), true},
      {"crowded scene (20 objects), sleeping off", crowded(kb, 12), false},
  };
  for (int i = 0; i < static_cast<int>(std::size(configs)); ++i) {
    if (only >= 0 && i != only) continue;
    const Config& c = configs[i];
    const Result r = run(kb, c.spec, c.sleep, steps);
    fmt::print(
        "{}: {:8.0f} steps/s wall ({:5.1f}x real time), {:8.0f} steps per CPU second, "
        "contacts {:5.1f}, asleep {:4.1f}\n",
        c.name, r.steps_per_second, r.steps_per_second * dt, r.steps_per_cpu_second,
        r.mean_contacts, r.mean_sleeping);
  }
  return 0;
}
