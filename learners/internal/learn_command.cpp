// The `autoexp learn` sub-command: flags → LearnOptions → learn_models, one-line errors.
#include "learners/internal/learn_command.h"

#include <cstdio>
#include <exception>
#include <memory>

#include "learners/learn.h"

namespace autoexp::learners::internal {

void add_learn_command(CLI::App& app) {
  struct Flags {
    std::string archive, out;
    std::int64_t campaign = 0, until = 0;
    std::uint64_t seed = 1;
    int folds = 10;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = app.add_subcommand(
      "learn",
      "Build a model version from an archive: residence priors, expectation models (J48 + "
      "REPTree per task type), MMVG base-pose costmaps, failure strategies, manifest.json");
  cmd->add_option("--archive", f->archive, "Campaign archive or episode.db")->required();
  cmd->add_option("--out", f->out, "Model-version directory to write")->required();
  auto* campaign = cmd->add_option("--campaign", f->campaign, "Only this campaign's episodes");
  auto* until = cmd->add_option("--until-episode", f->until,
                                "Only episodes with index below this (needs --campaign)");
  cmd->add_option("--folds", f->folds, "Cross-validation folds")->capture_default_str();
  cmd->add_option("--seed", f->seed, "Seed of cross-validation and K-means")->capture_default_str();
  // Which contexts and parameters the structural models read (defaults: the tablesetter).
  auto o = std::make_shared<LearnOptions>();
  cmd->add_option("--search-task", o->residence.search_task,
                  "Task type of one search at one place (residence priors)")
      ->capture_default_str();
  cmd->add_option("--grasp-task", o->costmaps.grasp_task, "Task type of a grasp (costmaps)")
      ->capture_default_str();
  cmd->add_option("--pose-task", o->costmaps.pose_task,
                  "Ancestor task type whose base-pose RTPs count (\"\" = the grasp's own)")
      ->capture_default_str();
  cmd->add_option("--type-parameter", o->residence.type_parameter, "RTP naming the object type")
      ->capture_default_str();
  cmd->add_option("--location-parameter", o->residence.location_parameter, "RTP naming the place")
      ->capture_default_str();
  cmd->add_option("--situation-parameter", o->residence.situation_parameters,
                  "RTPs that make a situation for residence priors (repeatable)")
      ->capture_default_str();
  cmd->add_option("--distance-parameter", o->costmaps.distance_parameter,
                  "RTP: robot-object distance (m)")
      ->capture_default_str();
  cmd->add_option("--angle-parameter", o->costmaps.angle_parameter,
                  "RTP: direction object to robot (rad)")
      ->capture_default_str();
  cmd->add_option("--yaw-parameter", o->costmaps.yaw_parameter,
                  "RTP: base yaw offset (rad); \"\" = 2-D costmaps")
      ->capture_default_str();
  cmd->callback([f, o, campaign, until] {
    LearnOptions options = *o;
    options.archive = f->archive;
    options.out = f->out;
    if (campaign->count() > 0) options.selection.campaign = f->campaign;
    if (until->count() > 0) options.selection.until_episode = f->until;
    options.expectation.cv_folds = f->folds;
    options.expectation.cv_seed = static_cast<std::int64_t>(f->seed);
    options.costmaps.mmvg.seed = f->seed;
    options.costmaps.type_parameter = options.residence.type_parameter;
    options.costmaps.location_parameter = options.residence.location_parameter;
    try {
      const auto manifest = learn_models(options);
      const std::string text = learn_report(manifest, options.out);
      std::fwrite(text.data(), 1, text.size(), stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "autoexp learn: error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace autoexp::learners::internal
