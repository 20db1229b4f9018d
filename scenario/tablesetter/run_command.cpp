// tablesetter run: settings from flags or the AUTOEXP_* environment, the checklist lines,
// the episode, and exit codes (0 when the episode ran to its end, whatever its outcome).
#include "scenario/tablesetter/run_command.h"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "scenario/knowledge/knowledge.h"
#include "scenario/plans/episode.h"
#include "scenario/world/frame_writer.h"

namespace autoexp::scenario::tablesetter {

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

[[noreturn]] void fail(const std::string& message, int code) {
  std::cerr << "tablesetter: " << message << "\n";
  throw CLI::RuntimeError(code);
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Args {
    std::string variance, day, meal, out, models, knowledge, seed, frames;
    std::string frames_camera = "top";
    double frames_period = 1.0;
    std::vector<std::string> attendants;
    bool exports = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "run",
      "run one table-setting episode and record it into DIR/episode.db (settings from "
      "the flags, else from AUTOEXP_SEED, AUTOEXP_VARIANCE, AUTOEXP_EPISODE_DIR, "
      "AUTOEXP_MODELS)");
  auto* variance = cmd->add_option("--variance", args->variance, "task variance (JSON object)");
  cmd->add_option("--attendants", args->attendants, "who attends (e.g. mary,tim)")
      ->delimiter(',')
      ->excludes(variance);
  cmd->add_option("--day", args->day, "day of the week (monday .. sunday)")->excludes(variance);
  cmd->add_option("--meal", args->meal, "breakfast, lunch or dinner")->excludes(variance);
  cmd->add_option("--seed", args->seed, "episode seed (64-bit; default AUTOEXP_SEED, else 1)");
  cmd->add_option("--models", args->models, "experience models directory (default AUTOEXP_MODELS)");
  cmd->add_option("--out", args->out, "episode directory (default AUTOEXP_EPISODE_DIR, else .)");
  cmd->add_option("--knowledge", args->knowledge, "knowledge directory");
  cmd->add_flag("--export", args->exports, "also write episode.owl/.dot/tf.json/designators");
  cmd->add_option("--frames", args->frames,
                  "write PNGs of --frames-camera every --frames-period into DIR (default "
                  "AUTOEXP_FRAMES_DIR, set by autoexp replay --frames); changes nothing recorded");
  cmd->add_option("--frames-camera", args->frames_camera,
                  "camera of --frames: top, overview, meal_table_view or head_camera (the "
                  "robot's)")
      ->capture_default_str();
  cmd->add_option("--frames-period", args->frames_period, "simulated seconds between --frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args] {
    plans::EpisodeOptions options;
    // Seed.
    const std::string seed_text = !args->seed.empty() ? args->seed : env("AUTOEXP_SEED");
    if (!seed_text.empty()) {
      std::size_t used = 0;
      try {
        options.seed = std::stoull(seed_text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != seed_text.size() || seed_text.front() == '-') {
        fail(fmt::format("--seed: '{}' is not an unsigned 64-bit integer", seed_text), 2);
      }
    }
    // Variance: --variance, else the flags, else AUTOEXP_VARIANCE.
    std::string variance_text = args->variance;
    const bool from_flags = !args->attendants.empty() || !args->day.empty() || !args->meal.empty();
    if (variance_text.empty() && !from_flags) variance_text = env("AUTOEXP_VARIANCE");
    if (!variance_text.empty()) {
      try {
        options.variance = nlohmann::json::parse(variance_text);
      } catch (const nlohmann::json::parse_error& e) {
        fail(std::string("--variance: not JSON: ") + e.what(), 2);
      }
      if (!options.variance.is_object()) fail("--variance: expected a JSON object", 2);
    }
    if (!args->attendants.empty()) options.variance["attendants"] = args->attendants;
    if (!args->day.empty()) options.variance["dayoftheweek"] = args->day;
    if (!args->meal.empty()) options.variance["mealtime"] = args->meal;
    options.models = !args->models.empty() ? args->models : env("AUTOEXP_MODELS");
    const std::string out = !args->out.empty() ? args->out : env("AUTOEXP_EPISODE_DIR");
    options.out = out.empty() ? std::filesystem::path(".") : std::filesystem::path(out);
    options.knowledge = args->knowledge;
    options.export_files = args->exports;
    options.progress = [](const std::string& line) {
      std::cout << "tablesetter: " << line << std::endl;
    };
    const std::string frames_dir = !args->frames.empty() ? args->frames : env("AUTOEXP_FRAMES_DIR");
    std::unique_ptr<FrameWriter> frames;
    if (!frames_dir.empty()) {
      frames = std::make_unique<FrameWriter>(frames_dir, args->frames_period, args->frames_camera);
      options.on_step = [&frames](World& world) { frames->on_step(world); };
    }
    plans::EpisodeResult result;
    try {
      result = plans::run_episode(options);
    } catch (const plans::EpisodeInputError& e) {
      fail(e.what(), 2);
    } catch (const KnowledgeError& e) {
      fail(e.problems().front(), 2);
    }
    std::string failures;
    for (const auto& [cls, n] : result.failures) failures += fmt::format(" {}={}", cls, n);
    std::cout << fmt::format(
                     "tablesetter: {}/{} tasks placed, {:.1f} s simulated, {:.1f} s wall,"
                     " failures:{}",
                     result.tasks_placed, result.tasks_total, result.simulated_time,
                     result.wall_time, failures.empty() ? " none" : failures)
              << std::endl;
    // Last line, only after episode.db is complete: the supervisor tears down right after.
    std::cout << "tablesetter: done " << result.outcome << std::endl;
  });
}

}  // namespace autoexp::scenario::tablesetter
