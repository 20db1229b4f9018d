// Building a model version from an archive.
#include "learners/learn.h"

#include <fmt/format.h>

#include "autoexp/build_info.h"
#include "learners/failure_strategies.h"
#include "learners/failure_taxonomy_learning.h"
#include "learners/generalized_task_tree.h"
#include "learners/model_version.h"
#include "learners/pddl_domain.h"
#include "learners/prototypical_experience.h"

namespace autoexp::learners {

namespace {

nlohmann::json optional_json(const std::optional<std::int64_t>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// Writes the costmaps and their index; returns the index.
nlohmann::json write_costmaps(ModelDirectoryWriter& out, const BasePoseCostmaps& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, count] : c.counts) {
    nlohmann::json entry = {{"key", key}, {"points", count}};
    auto it = c.costmaps.find(key);
    if (it != c.costmaps.end()) {
      const std::string file = "costmaps/" + file_slug(key) + ".json";
      out.write_model(file, it->second.model);
      entry["object_type"] = it->second.object_type;
      entry["location"] = it->second.location;
      entry["model"] = file;
      int k = 0;
      for (const auto& m : it->second.model.mixtures()) k += m.k;
      entry["gaussians"] = k;
    }
    list.push_back(std::move(entry));
  }
  const nlohmann::json index = {
      {"format", "autoexp-costmaps"},
      {"version", 1},
      {"grasp_task", c.options.grasp_task},
      {"pose_task", c.options.pose_task},
      {"dimensions",
       {c.options.distance_parameter, c.options.angle_parameter, c.options.yaw_parameter}},
      {"min_points", c.options.min_points},
      {"costmaps", list}};
  out.write_json("costmaps/index.json", index);
  return index;
}

}  // namespace

nlohmann::json learn_models(const LearnOptions& options) {
  const ExperienceSet set = load_experience(options.archive, options.selection);
  ModelDirectoryWriter out(options.out);

  // Residence priors.
  const ResidencePriors priors = learn_residence_priors(set, options.residence);
  out.write_json("residence_priors.json", priors.to_json());

  // Expectation models.
  const GeneralizedTaskTree tree = GeneralizedTaskTree::build(set);
  const auto models = train_expectation_models(tree, options.expectation);
  write_expectation_models(out, tree, models);

  // Base-pose costmaps.
  const BasePoseCostmaps costmaps = learn_base_pose_costmaps(set, options.costmaps);
  write_costmaps(out, costmaps);

  // Learned failure handling.
  const FailureStrategies strategies = learn_failure_strategies(set);
  out.write_json("failure_strategies.json", failure_strategies_json(strategies));
  // ... and mapped onto the failure taxonomy, which the plans load (scenario/plans/episode.cpp).
  const nlohmann::json taxonomy = learn_failure_taxonomy(set);
  out.write_json("failure_taxonomy.json", taxonomy);
  std::int64_t mapped = 0, escalations = 0;
  for (const auto& n : taxonomy.at("nodes")) {
    if (n.at("strategy").is_null()) continue;
    ++mapped;
    if (n.at("strategy") == "escalate") ++escalations;
  }

  // Prototypical experience with its ranked paths.
  const PrototypicalExperience pe = PrototypicalExperience::build(set);
  out.write_json("prototypical_experience.json", pe.to_json());

  // PDDL actions constructed from the primitives along the task tree.
  const PddlDomain domain = learn_pddl_domain(tree, PddlPrimitives::builtin());
  out.write_text("domain.pddl", domain.to_pddl());
  std::int64_t constructed = 0;
  for (const auto& a : domain.actions) constructed += a.primitive ? 0 : 1;

  // The manifest, last.
  nlohmann::json sources = nlohmann::json::array();
  std::int64_t control = 0;
  for (const auto& e : set.episodes) {
    sources.push_back({{"em_episode", e.em_episode_id},
                       {"episode_index", optional_json(e.episode_index)},
                       {"model_version", e.model_version}});
    if (e.is_control) ++control;
  }
  std::int64_t searches = 0;
  for (const auto& [type, v] : priors.tables.at("")) {
    for (const auto& p : v) searches += p.searches;
  }
  nlohmann::json manifest = {{"autoexp_version", kVersion},
                             {"selection",
                              {{"campaign", optional_json(options.selection.campaign)},
                               {"until_episode", optional_json(options.selection.until_episode)},
                               {"kinds", kinds_text(set.kinds)}}},
                             {"source_episodes", std::move(sources)},
                             {"counts",
                              {{"episodes", set.episodes.size()},
                               {"control_episodes", control},
                               {"skipped_episodes", set.skipped_episodes},
                               {"contexts", set.instances.size()},
                               {"task_types", tree.task_types().size()},
                               {"task_tree_nodes", tree.root().size()},
                               {"residence_searches", searches},
                               {"costmaps", costmaps.costmaps.size()},
                               {"strategy_keys", strategies.size()},
                               {"taxonomy_nodes", taxonomy.at("nodes").size()},
                               {"taxonomy_mapped_strategies", mapped},
                               {"taxonomy_escalations", escalations},
                               {"pe_optional_nodes", pe.optional_count()},
                               {"pe_paths", pe.paths().size()},
                               {"pddl_actions", domain.actions.size()},
                               {"pddl_constructed_actions", constructed}}},
                             {"expectation", expectation_summary(models)}};
  out.finish(manifest);
  return ModelDirectory::open(options.out).manifest();
}

std::string learn_report(const nlohmann::json& manifest, const std::string& out) {
  const auto& c = manifest.at("counts");
  std::string text = fmt::format(
      "{}: {} episodes ({} skipped), {} contexts, {} task types, {} tree nodes, {} searches, "
      "{} costmaps\n",
      out, c.at("episodes").get<long>(), c.at("skipped_episodes").get<long>(),
      c.at("contexts").get<long>(), c.at("task_types").get<long>(),
      c.at("task_tree_nodes").get<long>(), c.at("residence_searches").get<long>(),
      c.at("costmaps").get<long>());
  for (const auto& [type, e] : manifest.at("expectation").items()) {
    const auto& acc = e.at("outcome_accuracy");
    text +=
        fmt::format("  {:<40} n={:<6} J48 cv accuracy {} (baseline {:.1f}%)\n", type,
                    e.at("instances").get<long>(),
                    acc.is_number() ? fmt::format("{:.1f}%", acc.get<double>()) : std::string("-"),
                    e.at("outcome_baseline").get<double>());
  }
  return text;
}

}  // namespace autoexp::learners
