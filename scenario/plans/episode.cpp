// run_episode: setting up the episode's world, robot and recorder, running set-table and
// evaluating the table.
#include "scenario/plans/episode.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "autoexp/build_info.h"
#include "learners/random.h"
#include "planner/robot_config.h"
#include "planner/robot_model.h"
#include "recorder/episode_data.h"
#include "recorder/export.h"
#include "recorder/recorder.h"
#include "scenario/plans/failure_handling.h"
#include "scenario/plans/internal/static_map.h"
#include "scenario/plans/table_setting.h"
#include "scenario/world/task_sampler.h"

#if __has_include("scenario/world/scene_sampler.h")
#include "scenario/world/scene_sampler.h"
#define AUTOEXP_HAS_SCENE_SAMPLER 1
#else
#define AUTOEXP_HAS_SCENE_SAMPLER 0
#endif

namespace autoexp::scenario::plans {

namespace {

struct Setup {
  Problem problem;
  std::vector<Task> tasks;
  SceneSpec scene;
};

/// The robot base (frame "base_footprint") and every object in the map frame, for the
/// recorder's throttled tf log (it keeps a sample only when the frame moved, plus keep-alives),
/// so the memory holds the robot's travel path and where objects went.
void record_frames(const World& world, recorder::Recorder& recorder) {
  const Vec3 base = world.base_pose();
  recorder.record_transform("base_footprint",
                            recorder::Pose{"map", base[0], base[1], 0, 0, 0, std::sin(base[2] / 2),
                                           std::cos(base[2] / 2)});
  for (const auto& o : world.objects()) {
    const Pose p = world.object_pose(o.name);
    recorder.record_transform(
        o.name, recorder::Pose{"map", p.position[0], p.position[1], p.position[2], p.quaternion[1],
                               p.quaternion[2], p.quaternion[3], p.quaternion[0]});
  }
}

/// Problem, tasks and kitchen of the seed and variance.
Setup make_setup(const KnowledgeBase& kb, const nlohmann::json& variance, std::uint64_t seed) {
  Setup s;
#if AUTOEXP_HAS_SCENE_SAMPLER
  const KitchenLayout layout(kb);
  EpisodeSetup e = sample_episode(kb, layout, variance, seed);
  s.problem = std::move(e.problem);
  s.tasks = std::move(e.tasks);
  s.scene = std::move(e.scene);
#else
  // Until the world's scene sampler lands: the default kitchen (one object of each type at
  // a usual place).
  Rng rng(stream_seed(seed, "problem"));
  s.problem = problem_from_variance(kb, variance, rng);
  s.tasks = tasks_for(kb, s.problem);
  s.scene = default_scene_spec();
#endif
  // meal-seat-amount: how many of the attendants' seats are set (in attendant order).
  if (variance.contains("meal-seat-amount")) {
    const auto& v = variance.at("meal-seat-amount");
    if (!v.is_number()) {
      throw EpisodeInputError("variance.meal-seat-amount: expected a number, got " + v.dump());
    }
    const long seats = std::lround(v.get<double>());
    if (seats < 1) throw EpisodeInputError("variance.meal-seat-amount: expected at least 1");
    std::vector<std::string> seated;
    for (const auto& t : s.tasks) {
      if (std::find(seated.begin(), seated.end(), t.destination.seat) == seated.end()) {
        seated.push_back(t.destination.seat);
      }
    }
    if (static_cast<long>(seated.size()) > seats) {
      seated.resize(static_cast<std::size_t>(seats));
      std::vector<Task> kept;
      for (const auto& t : s.tasks) {
        if (std::find(seated.begin(), seated.end(), t.destination.seat) != seated.end()) {
          kept.push_back(t);
        }
      }
      s.tasks = std::move(kept);
    }
  }
  return s;
}

std::vector<std::string> allowed_arms(const nlohmann::json& variance) {
  if (!variance.contains("allowed-arms")) return {};
  const auto& v = variance.at("allowed-arms");
  std::vector<std::string> out;
  if (!v.is_array()) throw EpisodeInputError("variance.allowed-arms: expected a list of arms");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string() || (v[i] != "left" && v[i] != "right")) {
      throw EpisodeInputError(fmt::format(
          "variance.allowed-arms[{}]: expected \"left\" or \"right\", got {}", i, v[i].dump()));
    }
    out.push_back(v[i].get<std::string>());
  }
  if (out.empty()) throw EpisodeInputError("variance.allowed-arms: expected at least one arm");
  return out;
}

/// The kitchen's objects (name, type, role, start location) and the robot start, as metadata.
nlohmann::json scene_json(const SceneSpec& scene) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects) {
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"role", o.role},
                       {"location", o.location},
                       {"usual", o.usual},
                       {"position", {o.position[0], o.position[1], o.position[2]}},
                       {"yaw", o.yaw}});
  }
  return {{"objects", objects},
          {"robot-start", {scene.robot_start[0], scene.robot_start[1], scene.robot_start[2]}}};
}

nlohmann::json task_json(const Task& t, const nlohmann::json& object_properties) {
  nlohmann::json destination = {{"table", t.destination.table},
                                {"seat", t.destination.seat},
                                {"person", t.destination.person},
                                {"regions", t.destination.regions},
                                {"anywhere", t.destination.anywhere}};
  nlohmann::json object = {{"type", t.object.type}, {"label", t.object.label}};
  if (object_properties.contains(t.object.type)) {
    for (const auto& [key, value] : object_properties.at(t.object.type).items()) {
      object[key] = value;
    }
  }
  return {{"object", Designator::object(object).to_json()},
          {"destination", Designator::location(destination).to_json()}};
}

double yaw_of(const Pose& p) {
  const auto& q = p.quaternion;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

/// Ground truth: the object rests upright inside its destination region.
bool in_region(const World& world, const KnowledgeBase& kb, const Task& t,
               const std::string& object) {
  if (object.empty() || world.object_index(object) < 0) return false;
  const Pose p = world.object_pose(object);
  const auto& q = p.quaternion;
  const double up = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);  // z axis . world z
  if (up < std::cos(0.25)) return false;
  if (t.destination.anywhere) {
    return world.location_at(p.position) == kb.table(t.destination.table).locations.front();
  }
  const Pose seat = world.site_pose(t.destination.seat);
  const double yaw = yaw_of(seat);
  const double dx = p.position[0] - seat.position[0], dy = p.position[1] - seat.position[1];
  const double lx = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double ly = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  const auto [bx, by] = kb.seat_region_box(t.destination.regions);
  constexpr double kTolerance = 0.03;
  return lx >= bx.first - kTolerance && lx <= bx.second + kTolerance &&
         ly >= by.first - kTolerance && ly <= by.second + kTolerance &&
         std::abs(p.position[2] - seat.position[2]) < 0.05;
}

}  // namespace

EpisodeResult run_episode(const EpisodeOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  if (!options.variance.is_object()) {
    throw EpisodeInputError("variance: expected a JSON object, got " + options.variance.dump());
  }
  const KnowledgeBase kb = KnowledgeBase::load(
      options.knowledge.empty() ? KnowledgeBase::default_dir() : options.knowledge);
  Setup setup;
  try {
    setup = make_setup(kb, options.variance, options.seed);
  } catch (const ProblemError& e) {
    throw EpisodeInputError(e.what());
  }
  if (options.scene) setup.scene = *options.scene;
  if (options.tasks) setup.tasks = *options.tasks;
  const std::vector<std::string> arms = allowed_arms(options.variance);
  std::unique_ptr<ExperienceModels> experience;
  try {
    experience = load_experience_models(options.models);
  } catch (const std::runtime_error& e) {
    throw EpisodeInputError(std::string("--models: ") + e.what());
  }
  FailureTaxonomy taxonomy;
  const auto taxonomy_file = options.models / "failure_taxonomy.json";
  if (!options.models.empty() && std::filesystem::exists(taxonomy_file)) {
    try {
      taxonomy = FailureTaxonomy::load(taxonomy_file);
      taxonomy.clear_counts();  // the learned mappings; the counts are the archive's
    } catch (const TaxonomyError& e) {
      throw EpisodeInputError(e.what());
    }
  }

  // The world and the robot.
  World world(kb, setup.scene);
  const planner::RobotConfig robot_config = planner::load_robot_config(
      std::filesystem::path(kSourceDir) / "scenario" / "process" / "pr2_robot.yaml");
  // The embodiment's park pose (pr2_robot.yaml) differs from the world's initial one, which the
  // planning scene finds touching the torso: start from the embodiment's.
  {
    const planner::RobotModel r(world.model(), robot_config);
    for (int a = 0; a < r.arm_count(); ++a) r.set_arm_positions(world.data(), a, r.arm(a).park);
    mj_forward(world.model(), world.data());
  }
  // Frames are logged every 10th physics step (50 Hz) once the recorder exists.
  recorder::Recorder* frame_log = nullptr;
  long steps = 0;
  planner::Physics physics{world.model(), world.data(), [&world, &options, &frame_log, &steps] {
                             world.step();
                             if (frame_log && ++steps % 10 == 0) record_frames(world, *frame_log);
                             if (options.on_step) options.on_step(world);
                           }};
  // The world's grasp bookkeeping (attached(), sleeping objects) follows the hands.
  auto arm_of = [](int a) { return a == 0 ? Arm::kLeft : Arm::kRight; };
  physics.attach = [&world, arm_of](int a, const std::string& o) {
    return world.object_index(o) >= 0 && world.attach(arm_of(a), o, true);
  };
  physics.detach = [&world, arm_of](int a) { world.detach(arm_of(a)); };
  Embodiment body(physics, robot_config, stream_seed(options.seed, "motion"), options.process);
  Perception perception(world, stream_seed(options.seed, "perception"));
  Rng decision_rng(stream_seed(options.seed, "decisions"));
  DecisionSources decisions(kb, *experience, decision_rng);
  // The location costmaps avoid the semantic map's furniture and closed containers (a disc
  // of the base's inscribed radius); the base check below then tests the real footprint,
  // arms and held objects against what the robot knows of the scene.
  const internal::StaticMap static_map(world.model(), world.data());
  decisions.set_free_space(
      [&static_map](double x, double y) { return static_map.free(x, y, 0.34); });
  decisions.set_base_check([&body](const BasePoseCandidate& c) {
    return body.base_pose_free({c.x, c.y, c.yaw});
  });
  Situation situation = {{"attendants", setup.problem.attendants},
                         {"day", setup.problem.day},
                         {"meal", setup.problem.meal},
                         {"table", setup.problem.table}};
  Robot robot(world, body, perception, decisions, situation, options.plan);
  say("world ready");

  // The recorder.
  std::filesystem::create_directories(options.out);
  recorder::RecorderOptions ro;
  ro.episode_db = options.out / "episode.db";
  if (std::filesystem::exists(ro.episode_db)) std::filesystem::remove(ro.episode_db);
  ro.clock = [&world] { return world.time(); };
  ro.metadata = {
      {"seed", std::to_string(options.seed)},    {"variance", options.variance.dump()},
      {"models", experience->version()},         {"problem", to_json(setup.problem).dump()},
      {"scene", scene_json(setup.scene).dump()}, {"worker", "tablesetter"}};
  recorder::Recorder recorder(std::move(ro));
  frame_log = &recorder;
  record_frames(world, recorder);

  EpisodeResult result;
  result.problem = to_json(setup.problem);
  result.tasks_total = static_cast<int>(setup.tasks.size());
  {
    PlanRuntime runtime(&recorder);
    runtime.taxonomy() = taxonomy;
    PlanRuntime::Activation active(runtime);
    RobotScope scope(robot);
    say("running");
    nlohmann::json action = {{"to", "set-table"}, {"tasks", nlohmann::json::array()}};
    for (const auto& t : setup.tasks) {
      action["tasks"].push_back(task_json(t, options.object_properties));
    }
    if (!arms.empty()) action["allowed-arms"] = arms;
    if (!options.context.empty()) action["context"] = options.context;
    nlohmann::json outcomes;
    try {
      outcomes = set_table(Designator::action(action));
    } catch (const PlanFailure& f) {
      outcomes = nlohmann::json::array();  // set_table gives tasks up; reached only on bugs
      recorder.set_metadata("set-table-failure", f.failure_class());
    }
    // Evaluation by ground truth.
    std::string first_failure;
    for (std::size_t i = 0; i < setup.tasks.size(); ++i) {
      nlohmann::json r = i < outcomes.size() ? outcomes[i] : nlohmann::json::object();
      const std::string name = r.value("object", std::string());
      const bool ok = in_region(world, kb, setup.tasks[i], name);
      r["in-region"] = ok;
      r["seat"] = setup.tasks[i].destination.seat;
      result.tasks_placed += ok;
      if (!ok && first_failure.empty()) {
        first_failure = r.value("failure", std::string());
        if (first_failure.empty()) first_failure = "NotInRegion";
      }
      result.tasks.push_back(r);
    }
    result.outcome = first_failure.empty() ? "success" : "failed: " + first_failure;
    for (const auto& c : kb.containers()) {
      if (world.is_open(c)) result.open_containers.push_back(c);
    }
    recorder.set_metadata("containers-open", nlohmann::json(result.open_containers).dump());
    recorder.set_metadata("tasks", result.tasks.dump());
    recorder.set_metadata("tasks-placed",
                          fmt::format("{}/{}", result.tasks_placed, result.tasks_total));
    recorder.set_metadata("failure-taxonomy", runtime.taxonomy().to_json().dump());
    recorder.set_outcome(result.outcome);
    runtime.taxonomy().save(options.out / "failure_taxonomy.json");
  }
  frame_log = nullptr;
  if (options.export_files) recorder.export_files(options.out);
  recorder.finish();
  result.simulated_time = world.time();
  result.episode_db = options.out / "episode.db";

  // Failures by class, read back from the finished file.
  sqlite3* raw = nullptr;
  const std::string file = result.episode_db.string();
  if (sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    std::unique_ptr<sqlite3, int (*)(sqlite3*)> db(raw, sqlite3_close);
    const auto episodes = recorder::list_episodes(db.get());
    if (!episodes.empty()) {
      const recorder::EpisodeData data = recorder::load_episode(db.get(), episodes.back().id);
      for (const auto& f : data.failures) result.failures[f.failure_class]++;
    }
  } else {
    sqlite3_close(raw);
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace autoexp::scenario::plans
