// Registration and implementation of the tablesetter's sub-commands on top of the world and
// knowledge libraries.
#include "scenario/tablesetter/commands.h"

#include "scenario/tablesetter/run_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "learners/random.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/world/render.h"
#include "scenario/world/scene.h"
#include "scenario/world/scene_sampler.h"
#include "scenario/world/task_sampler.h"
#include "scenario/world/world.h"

namespace autoexp::scenario::tablesetter {
namespace {

/// Prints `message` as the command's one-line error and exits with `code`.
[[noreturn]] void fail(const std::string& message, int code = 2) {
  std::cerr << "tablesetter: " << message << "\n";
  throw CLI::RuntimeError(code);
}

KnowledgeBase load_knowledge(const std::string& dir) {
  try {
    return KnowledgeBase::load(dir.empty() ? KnowledgeBase::default_dir()
                                           : std::filesystem::path(dir));
  } catch (const KnowledgeError& e) {
    fail(e.problems().front() +
         (e.problems().size() > 1 ? fmt::format(" (and {} more)", e.problems().size() - 1) : ""));
  }
}

void add_objects_xml(CLI::App& app) {
  auto* cmd = app.add_subcommand("objects-xml",
                                 "write the default scene's objects as MJCF (objects_default.xml)");
  auto out = std::make_shared<std::string>();
  auto knowledge = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "output file (default: standard output)");
  cmd->add_option("--knowledge", *knowledge, "knowledge directory");
  cmd->callback([out, knowledge] {
    const KnowledgeBase kb = load_knowledge(*knowledge);
    const std::string xml = objects_xml(kb, default_scene_spec());
    if (out->empty()) {
      std::cout << xml;
      return;
    }
    std::ofstream file(*out);
    if (!(file << xml)) fail("cannot write " + *out, 1);
  });
}

void print_tasks(const Problem& problem, const std::vector<Task>& tasks) {
  std::string who;
  for (const auto& a : problem.attendants) who += (who.empty() ? "" : ",") + a;
  std::cout << fmt::format("# {} {} {} at {}: {} tasks\n", who, problem.day, problem.meal,
                           problem.table, tasks.size());
  for (const auto& t : tasks) {
    std::cout << to_string(t.object) << "\t" << to_string(t.destination) << "\n";
  }
}

void add_tasks(CLI::App& app) {
  auto* cmd = app.add_subcommand("tasks",
                                 "print the fetch-and-place tasks of a problem (thesis Table 7.1)");
  struct Args {
    std::vector<std::string> attendants;
    std::string day, meal, table, knowledge;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--attendants", args->attendants, "who attends (e.g. mary,tim)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--day", args->day, "day of the week (monday .. sunday)")->required();
  cmd->add_option("--meal", args->meal, "breakfast, lunch or dinner")->required();
  cmd->add_option("--table", args->table, "table to set (default: sampler.yaml table)");
  cmd->add_flag("--json", args->json, "print JSON instead of designators");
  cmd->add_option("--knowledge", args->knowledge, "knowledge directory");
  cmd->callback([args] {
    const KnowledgeBase kb = load_knowledge(args->knowledge);
    Problem problem;
    problem.day = args->day;
    problem.meal = args->meal;
    problem.table = args->table.empty() ? kb.sampler_rules().table : args->table;
    // in the order of the guests list
    for (const auto& g : kb.sampler_rules().guests) {
      if (std::find(args->attendants.begin(), args->attendants.end(), g) !=
          args->attendants.end()) {
        problem.attendants.push_back(g);
      }
    }
    for (const auto& a : args->attendants) {
      if (std::find(problem.attendants.begin(), problem.attendants.end(), a) ==
          problem.attendants.end()) {
        problem.attendants.push_back(a);  // unknown: validation reports it
      }
    }
    std::vector<Task> tasks;
    try {
      tasks = tasks_for(kb, problem);
    } catch (const ProblemError& e) {
      fail(e.what());
    }
    if (args->json) {
      std::cout << to_json(problem, tasks).dump(2) << "\n";
    } else {
      print_tasks(problem, tasks);
    }
  });
}

void add_sample_problems(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sample-problems",
      "sample table-setting problems (Algorithm 7.11 with the stated rules) and their tasks");
  struct Args {
    int count = 10;
    std::uint64_t seed = 0;
    bool json = false;
    std::string knowledge;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--count", args->count, "number of problems")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->seed,
                  "campaign seed; problem i uses the 'problem' stream of episode seed i");
  cmd->add_flag("--json", args->json, "print a JSON array");
  cmd->add_option("--knowledge", args->knowledge, "knowledge directory");
  cmd->callback([args] {
    const KnowledgeBase kb = load_knowledge(args->knowledge);
    nlohmann::json all = nlohmann::json::array();
    for (int i = 0; i < args->count; ++i) {
      const std::uint64_t seed = autoexp::episode_seed(args->seed, static_cast<std::uint64_t>(i));
      Rng rng(autoexp::stream_seed(seed, "problem"));
      const Problem problem = sample_problem(kb, rng);
      const std::vector<Task> tasks = tasks_for(kb, problem);
      if (args->json) {
        nlohmann::json entry = to_json(problem, tasks);
        entry["index"] = i;
        entry["seed"] = seed;
        all.push_back(entry);
      } else {
        std::string who;
        for (const auto& a : problem.attendants) who += (who.empty() ? "" : ",") + a;
        std::cout << fmt::format("{}\t{}\t{}\t{}\t{} tasks\n", i, who, problem.day, problem.meal,
                                 tasks.size());
      }
    }
    if (args->json) std::cout << all.dump(2) << "\n";
  });
}

void add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "render the kitchen scene to a PNG (headless)");
  struct Args {
    std::string out, camera = "overview", variance, knowledge, look_at;
    int width = 1280, height = 960;
    std::optional<std::uint64_t> seed;
    double time = 0.0;
    bool no_shadows = false, open = false, set_table = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--out", args->out, "PNG file to write")->required();
  CLI::Option* camera = cmd->add_option(
      "--camera", args->camera,
      "overview, top, meal_table_view or head_camera (default: overview; with --set-table at the "
      "meal table: meal_table_view)");
  cmd->add_option("--width", args->width, "pixels")->check(CLI::Range(16, 1280));
  cmd->add_option("--height", args->height, "pixels")->check(CLI::Range(16, 960));
  cmd->add_option("--seed", args->seed,
                  "sample the episode scene of this seed (default: the default scene)");
  cmd->add_option("--variance", args->variance, "task variance JSON for the sampled scene");
  cmd->add_option("--look-at", args->look_at, "point the head camera at x,y,z (m)");
  cmd->add_option("--time", args->time, "simulate this long (s) before rendering");
  cmd->add_flag("--no-shadows", args->no_shadows, "faster, flatter images");
  cmd->add_flag("--open", args->open, "open every drawer and door to show what is inside");
  cmd->add_flag("--set-table", args->set_table,
                "show the goal: the episode's tableware at its places on the table");
  cmd->add_option("--knowledge", args->knowledge, "knowledge directory");
  cmd->callback([args, camera] {
    const KnowledgeBase kb = load_knowledge(args->knowledge);
    SceneSpec spec = default_scene_spec();
    std::string table;  // the table being set (with --set-table)
    if (args->seed || !args->variance.empty()) {
      nlohmann::json variance = nlohmann::json::object();
      if (!args->variance.empty()) {
        try {
          variance = nlohmann::json::parse(args->variance);
        } catch (const nlohmann::json::parse_error& e) {
          fail(std::string("--variance is not valid JSON: ") + e.what());
        }
      }
      try {
        const KitchenLayout layout(kb);
        const EpisodeSetup e = sample_episode(kb, layout, variance, args->seed.value_or(0));
        spec = args->set_table ? goal_scene(kb, layout, e.tasks) : e.scene;
        table = e.problem.table;
      } catch (const ProblemError& e) {
        fail(e.what());
      }
    } else if (args->set_table) {
      const KitchenLayout layout(kb);
      const Problem both{{"mary", "tim"}, "sunday", "breakfast", kb.sampler_rules().table};
      spec = goal_scene(kb, layout, tasks_for(kb, both));
      table = both.table;
    }
    // the overview camera shows the meal table only at its edge: look at a set table directly
    if (args->set_table && camera->count() == 0 && table == "meal_table") {
      args->camera = "meal_table_view";
    }
    try {
      World world(kb, spec);
      if (args->open) {
        for (const auto& c : kb.containers()) world.set_opening_degree(c, 1.0);
      }
      if (!args->look_at.empty()) {
        Vec3 target{};
        if (std::sscanf(args->look_at.c_str(), "%lf,%lf,%lf", &target[0], &target[1], &target[2]) !=
            3) {
          fail("--look-at: expected x,y,z in metres, got '" + args->look_at + "'");
        }
        world.point_head(target);
      }
      world.step(static_cast<int>(args->time / world.model()->opt.timestep));
      Renderer renderer(world.model(), args->width, args->height);
      renderer.set_shadows(!args->no_shadows);
      write_png(
          renderer.render(world.data(), args->camera == "head" ? "head_camera" : args->camera),
          args->out);
    } catch (const std::out_of_range& e) {
      fail(e.what());
    } catch (const std::runtime_error& e) {
      fail(e.what(), 1);
    }
  });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_render(app);
  add_tasks(app);
  add_sample_problems(app);
  add_objects_xml(app);
  add_run_command(app);
}

}  // namespace autoexp::scenario::tablesetter
