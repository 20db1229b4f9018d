// Tests of the plans' learned experience layer (scenario/plans/learned_experience.h): a model
// version learned from a recorder archive of table-setting memories answers the decision
// points — residence priors in order, base poses from the grasp costmaps, grasps ranked by
// the expectation model — and load_experience_models reads it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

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

/// The same memories, with the grasps' own distance recorded (what the expectation model
/// learns the grasp outcome from).
struct LearnedWithDistances {
  learners::test::ScratchDir dir;
  std::filesystem::path models;
  LearnedWithDistances() {
    learners::test::write_tablesetting_archive(dir / "archive.db", 80, 5, true);
    learners::LearnOptions o;
    o.archive = (dir / "archive.db").string();
    models = dir / "v1";
    o.out = models.string();
    learners::learn_models(o);
  }
};

/// The same memories, each fetched object then put down (kept only where placement-x < 0).
struct LearnedWithPlacing {
  learners::test::ScratchDir dir;
  std::filesystem::path models;
  LearnedWithPlacing() {
    learners::test::write_tablesetting_archive(dir / "archive.db", 80, 5, false, true);
    learners::LearnOptions o;
    o.archive = (dir / "archive.db").string();
    models = dir / "v1";
    o.out = models.string();
    learners::learn_models(o);
  }
};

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

TEST_CASE("a fetch's base poses come from the costmap of the object's location") {
  // The archive's cups were grasped from the front of the cupboard (direction 0) and of the
  // counter (direction -pi/2): the type's costmap mixes both, each location's has one.
  const auto models = LearnedExperience::load(learned().models);
  const autoexp::scenario::KnowledgeBase kb =
      autoexp::scenario::KnowledgeBase::load(autoexp::scenario::KnowledgeBase::default_dir());
  autoexp::Rng rng(7);
  DecisionSources decisions(kb, *models, rng);
  auto experience_angles = [&](const Designator& target) {
    std::vector<double> angles;
    Lazy<BasePoseCandidate> poses = decisions.base_poses(target, 0.0, 0.0, "grasp", {});
    while (poses.has_solutions()) {
      const BasePoseCandidate c = poses.next_solution();
      if (c.source == kFromExperience) angles.push_back(c.angle);
    }
    return angles;
  };
  const auto counter =
      experience_angles(Designator::object({{"type", "cup"}, {"location", "counter"}}));
  REQUIRE(counter.size() >= 4);
  for (double a : counter) CHECK(std::abs(a + M_PI / 2) < 1.3);
  const auto cupboard =
      experience_angles(Designator::object({{"type", "cup"}, {"location", "cupboard"}}));
  REQUIRE(cupboard.size() >= 4);
  for (double a : cupboard) CHECK(std::abs(a) < 1.3);
}

TEST_CASE("a learned base pose in the furniture steps back along its direction", "[step-back]") {
  // The object lies farther back than those the costmap was learned from (the back of a
  // fridge shelf): every pose nearer than 0.78 m puts the base into the furniture.
  const auto models = LearnedExperience::load(learned().models);
  const autoexp::scenario::KnowledgeBase kb =
      autoexp::scenario::KnowledgeBase::load(autoexp::scenario::KnowledgeBase::default_dir());
  autoexp::Rng rng(7);
  DecisionSources decisions(kb, *models, rng);
  decisions.set_base_check([](const BasePoseCandidate& c) { return std::hypot(c.x, c.y) >= 0.78; });
  Lazy<BasePoseCandidate> poses = decisions.base_poses(
      Designator::object({{"type", "cup"}, {"location", "counter"}}), 0.0, 0.0, "grasp", {});
  std::vector<BasePoseCandidate> learned_poses;
  while (poses.has_solutions()) {
    const BasePoseCandidate c = poses.next_solution();
    if (c.source == kFromExperience) learned_poses.push_back(c);
  }
  const auto stepped_back =
      std::count_if(learned_poses.begin(), learned_poses.end(), [&](const BasePoseCandidate& c) {
        return c.distance <= decisions.config().reach_max + 1e-9;
      });
  CHECK(stepped_back >= 2);  // (the costmap's samples beyond reach stay as they are)
  for (const auto& c : learned_poses) {
    CHECK(c.distance >= 0.78);
    CHECK(std::abs(c.angle + M_PI / 2) < 1.3);  // still the counter's learned direction
  }
  // No two alike: a pose that failed is not tried again.
  for (std::size_t i = 0; i < learned_poses.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      CHECK(std::hypot(learned_poses[i].x - learned_poses[j].x,
                       learned_poses[i].y - learned_poses[j].y) +
                std::abs(learned_poses[i].yaw - learned_poses[j].yaw) >
            0.03);
    }
  }
}

TEST_CASE("learned base poses are the costmap's samples predicted to succeed most") {
  static const LearnedWithDistances learned_distances;
  LearnedExperienceConfig config;
  config.oversampling = 12;
  const auto models = LearnedExperience::load(learned_distances.models, config);
  // Grasps succeeded between 0.5 and 0.8 m: the model predicts that.
  auto success = [&](double distance) {
    return models
        ->predicted_success(
            "PickingUpAnObject",
            {{"object-type", "cup"}, {"location", "cupboard"}, {"robot-object-distance", distance}})
        .value_or(-1);
  };
  CHECK(success(0.65) > success(0.88) + 0.3);
  autoexp::Rng rng(11);
  const auto poses = models->base_poses("cup", "grasp", {{"location", "cupboard"}}, rng, 6);
  REQUIRE(poses.size() == 6);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CHECK(success(poses[i].distance) >= success(0.65) - 1e-9);
    if (i > 0) CHECK(success(poses[i - 1].distance) >= success(poses[i].distance) - 1e-9);
  }
}

TEST_CASE("learned base poses prefer where grasps succeed to where most of them succeeded",
          "[costmap-ranking]") {
  // Most grasps stood 0.74-0.80 m away, where 3 in 10 succeed; a few 0.50-0.56 m away, where
  // all do. The costmap of the successful grasps is densest between the two (its samples
  // there are classified with the far ones); the expectation model puts near samples first.
  learners::test::ScratchDir dir;
  learners::test::write_tablesetting_archive(dir / "archive.db", 120, 7, true, false, true);
  learners::LearnOptions o;
  o.archive = (dir / "archive.db").string();
  o.out = (dir / "v1").string();
  learners::learn_models(o);
  LearnedExperienceConfig config;
  config.oversampling = 12;
  const auto models = LearnedExperience::load(dir / "v1", config);
  const auto near = models->predicted_success(
      "PickingUpAnObject",
      {{"object-type", "cup"}, {"location", "cupboard"}, {"robot-object-distance", 0.53}});
  const auto far = models->predicted_success(
      "PickingUpAnObject",
      {{"object-type", "cup"}, {"location", "cupboard"}, {"robot-object-distance", 0.77}});
  REQUIRE(near.has_value());
  REQUIRE(far.has_value());
  REQUIRE(*near > *far + 0.3);
  autoexp::Rng rng(11);
  const auto poses = models->base_poses("cup", "grasp", {{"location", "cupboard"}}, rng, 4);
  REQUIRE(poses.size() == 4);
  for (const auto& p : poses) {
    INFO("distance " << p.distance);
    CHECK(p.distance < 0.6);
  }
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

TEST_CASE("grasps the model hardly tells apart keep the heuristic's order", "[grasping]") {
  // The memories draw the arm at random and it does not matter: the two arms' side grasps of
  // a plate are predicted alike and keep the (random) order they came in, ahead of the top
  // grasps (which always fail); with nothing but such grasps the ranking has nothing to say.
  const auto models = LearnedExperience::load(learned().models);
  auto predicted = [&](const std::string& arm, const std::string& grasp) {
    return *models->predicted_success(
        "PickingUpAnObject", {{"object-type", "plate"}, {"arm", arm}, {"grasp-type", grasp}});
  };
  INFO("left/side " << predicted("left", "side") << ", right/side " << predicted("right", "side"));
  REQUIRE(std::abs(predicted("left", "side") - predicted("right", "side")) < 0.05);
  for (const std::string first : {"left", "right"}) {
    const std::string second = first == "left" ? "right" : "left";
    const std::vector<GraspCandidate> drawn = {{first, "top", kFromKnowledge},
                                               {first, "side", kFromKnowledge},
                                               {second, "top", kFromKnowledge},
                                               {second, "side", kFromKnowledge}};
    const auto ranked = models->rank_grasps("plate", drawn, {});
    REQUIRE(ranked.size() >= 2);
    CHECK(ranked[0].arm == first);
    CHECK(ranked[0].grasp == "side");
    CHECK(ranked[1].arm == second);
    CHECK(ranked[1].grasp == "side");
    CHECK(models->rank_grasps("plate", {drawn[1], drawn[3]}, {}).empty());
  }
}

TEST_CASE("placements predicted to fail come last and are not dropped", "[placing]") {
  // The plan filters the ranked spots by free space afterwards: a spot the model gives up on
  // may be the only free one (the search space is never closed for good).
  const LearnedWithPlacing placing;
  const auto models = LearnedExperience::load(placing.models);
  const auto hopeless = models->predicted_success(
      "PlacingAnObject", {{"object-type", "cup"}, {"placement-x", 0.15}, {"placement-y", 0.0}});
  REQUIRE(hopeless.has_value());
  REQUIRE(*hopeless < 0.05);
  const std::vector<PlacementCandidate> drawn = {{0.15, 0.0, 0.0, kFromHeuristic},
                                                 {-0.15, 0.1, 0.0, kFromHeuristic},
                                                 {-0.12, -0.1, 0.0, kFromHeuristic},
                                                 {-0.1, 0.05, 0.0, kFromHeuristic}};
  const auto ranked = models->rank_placements("cup", drawn, {});
  REQUIRE(ranked.size() == drawn.size());
  // The promising ones in the order they came in, the hopeless one last.
  CHECK(ranked[0].y == drawn[1].y);
  CHECK(ranked[1].y == drawn[2].y);
  CHECK(ranked[2].y == drawn[3].y);
  CHECK(ranked[3].x == drawn[0].x);
}

TEST_CASE("placements the model hardly tells apart keep the heuristic's order", "[placing]") {
  // Within the region the model trusts, predictions differ by less than the margin: the
  // ranking has nothing to say, and the random draws keep their order (and source).
  const LearnedWithPlacing placing;
  const auto models = LearnedExperience::load(placing.models);
  std::vector<PlacementCandidate> drawn;
  std::vector<double> predicted;
  for (const double x : {-0.15, -0.12, -0.1}) {
    for (const double y : {-0.1, 0.0, 0.1}) {
      drawn.push_back({x, y, 0.0, kFromHeuristic});
      predicted.push_back(*models->predicted_success(
          "PlacingAnObject", {{"object-type", "cup"}, {"placement-x", x}, {"placement-y", y}}));
    }
  }
  const auto [lo, hi] = std::minmax_element(predicted.begin(), predicted.end());
  INFO("predicted success " << *lo << " .. " << *hi);
  REQUIRE(*hi - *lo < 0.1);
  CHECK(models->rank_placements("cup", drawn, {}).empty());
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
  // Two episodes in which looking again at the sink never found the cup (8 tries each, each
  // ending with the failure leaving the construct: 16 in all, enough to escalate).
  FailureTaxonomy recorded;
  const nlohmann::json details{{"location", "sink_area"}, {"object-type", "cup"}};
  const int leaf =
      recorded.observe("InspectingLocation", "PerceivingObjects", "ObjectNotFound", details);
  for (int i = 0; i < 8; ++i) {
    recorded.record_try(leaf, "look-again");
    recorded.record_repeat(leaf, "look-again");
    recorded.record_escalation(leaf, "look-again");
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
  CHECK(learned.node(node).strategies.at("look-again").tried == 16);
  // Elsewhere the plan's own handlers decide.
  CHECK_FALSE(learned.strategy_for(learned.find("InspectingLocation", "PerceivingObjects")));
}
