// Tests of the plans' learned experience layer (scenario/plans/learned_experience.h): a model
// version learned from a recorder archive of table-setting memories answers the decision
// points — residence priors in order, base poses from the grasp costmaps, grasps ranked by
// the expectation model — and load_experience_models reads it.
#include <catch2/catch.hpp>

#include "learners/failure_taxonomy_learning.h"
#include "learners/learn.h"
#include "learners/model_file.h"
#include "scenario/plans/decision_sources.h"
#include "scenario/plans/failure_taxonomy.h"
#include "scenario/plans/learned_experience.h"
#include "tests/learners/experience/experience_archives.h"

using namespace autoexp::scenario::plans;
namespace learners = autoexp::learners;

namespace {

struct Learned {
  learners::test::ScratchDir dir;
  std::filesystem::path models;
  Learned() {
    learners::test::write_tablesetting_archive(dir / "archive.db", 80, 5);
    learners::LearnOptions o;
    o.archive = (dir / "archive.db").string();
    models = dir / "v3";
    o.out = models.string();
    learners::learn_models(o);
  }
};

const Learned& learned() {
  static const Learned l;
  return l;
}

}  // namespace

TEST_CASE("learned residence priors order the search") {
  const auto models = LearnedExperience::load(learned().models);
  CHECK(models->version() == "v3");
  const auto cup = models->residence_locations("cup", {{"meal", "lunch"}});
  REQUIRE_FALSE(cup.empty());
  CHECK(cup[0].location == "cupboard");
  CHECK(cup[0].source == kFromExperience);
  for (std::size_t i = 1; i < cup.size(); ++i) CHECK(cup[i - 1].prior >= cup[i].prior);
  CHECK(models->residence_locations("plate", {})[0].location == "drawer");
  CHECK(models->residence_locations("spoon", {}).empty());
}

TEST_CASE("learned base poses come from the successful grasps' costmap") {
  const auto models = LearnedExperience::load(learned().models);
  autoexp::Rng rng(4);
  const auto poses = models->base_poses("cup", "grasp", {}, rng, 6);
  REQUIRE(poses.size() == 6);
  for (const auto& p : poses) {
    CHECK(p.distance > 0.4);
    CHECK(p.distance < 0.9);
    CHECK(p.source == kFromExperience);
  }
  CHECK(models->base_poses("cup", "look", {}, rng, 6).empty());
  CHECK(models->base_poses("spoon", "grasp", {}, rng, 6).empty());
}

TEST_CASE("the expectation model ranks grasps by predicted success") {
  const auto models = LearnedExperience::load(learned().models);
  const std::vector<GraspCandidate> valid = {{"left", "top", kFromKnowledge},
                                             {"left", "side", kFromKnowledge},
                                             {"right", "top", kFromKnowledge},
                                             {"right", "side", kFromKnowledge}};
  const auto plate = models->rank_grasps("plate", valid, {});
  REQUIRE(plate.size() >= 2);
  CHECK(plate[0].grasp == "side");
  CHECK(plate[1].grasp == "side");
  const auto top = models->predicted_success(
      "PickingUpAnObject", {{"object-type", "plate"}, {"arm", "left"}, {"grasp-type", "top"}});
  const auto side = models->predicted_success(
      "PickingUpAnObject", {{"object-type", "plate"}, {"arm", "left"}, {"grasp-type", "side"}});
  REQUIRE(top.has_value());
  REQUIRE(side.has_value());
  CHECK(*side > *top);
  CHECK_FALSE(models->predicted_success("Dancing", {}).has_value());
}

TEST_CASE("load_experience_models reads a model version and reports bad ones") {
  CHECK(load_experience_models("")->version().empty());
  const auto models = load_experience_models(learned().models);
  CHECK(models->version() == "v3");
  CHECK_FALSE(models->residence_locations("cup", {}).empty());
  learners::test::ScratchDir empty;
  std::filesystem::create_directories(empty / "v0");
  CHECK_THROWS_WITH(load_experience_models(empty / "v0"), Catch::Contains("manifest.json"));
  CHECK_THROWS_AS(load_experience_models(empty / "missing"), std::runtime_error);
}

TEST_CASE("the learned failure taxonomy loads into the plans and maps its strategies") {
  // Two episodes in which looking again at the sink never found the cup (7 tries).
  FailureTaxonomy recorded;
  const nlohmann::json details{{"location", "sink_area"}, {"object-type", "cup"}};
  const int leaf =
      recorded.observe("InspectingLocation", "PerceivingObjects", "ObjectNotFound", details);
  for (int i = 0; i < 7; ++i) {
    recorded.record_try(leaf, "look-again");
    recorded.record_repeat(leaf, "look-again");
  }
  learners::ExperienceSet set;
  for (int e = 1; e <= 2; ++e) {
    set.episodes.push_back({});
    set.episodes.back().em_episode_id = e;
    autoexp::recorder::EpisodeData m;
    m.metadata.emplace_back("failure-taxonomy", recorded.to_json().dump());
    set.memories.push_back(std::move(m));
  }
  const FailureTaxonomy learned = FailureTaxonomy::from_json(learners::learn_failure_taxonomy(set));
  const int node =
      learned.find("InspectingLocation", "PerceivingObjects", "ObjectNotFound", details);
  REQUIRE(node > 0);
  CHECK(learned.strategy_for(node) == "escalate");
  CHECK(learned.node(node).strategies.at("look-again").tried == 14);
  // Elsewhere the plan's own handlers decide.
  CHECK_FALSE(learned.strategy_for(learned.find("InspectingLocation", "PerceivingObjects")));
}
