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
  cmd->callback([f, campaign, until] {
    LearnOptions o;
    o.archive = f->archive;
    o.out = f->out;
    if (campaign->count() > 0) o.selection.campaign = f->campaign;
    if (until->count() > 0) o.selection.until_episode = f->until;
    o.expectation.cv_folds = f->folds;
    o.expectation.cv_seed = static_cast<std::int64_t>(f->seed);
    o.costmaps.mmvg.seed = f->seed;
    try {
      const auto manifest = learn_models(o);
      const std::string text = learn_report(manifest, o.out);
      std::fwrite(text.data(), 1, text.size(), stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "autoexp learn: error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace autoexp::learners::internal
