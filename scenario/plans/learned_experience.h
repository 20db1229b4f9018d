// The experience layer of the plans' decisions (thesis 4.1.2, 6.1.3, 7.2) read from a model
// version that `autoexp learn` wrote: residence priors order the search, MMVG costmaps of
// successful grasps give base poses, and the expectation models rank arm/grasp and placement
// candidates by predicted success (Algorithm 5.6 over the task's subtree). Every part answers
// "nothing" when its model is missing or knows nothing, so the lower layers decide.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learners/base_pose_costmaps.h"
#include "learners/expectation_model.h"
#include "learners/mmvg.h"
#include "learners/residence_priors.h"
#include "scenario/plans/decision_sources.h"

namespace autoexp::scenario::plans {

/// Settings of the learned layer.
struct LearnedExperienceConfig {
  /// Residence priors: only locations where the type was found at least this often.
  std::int64_t min_found = 1;
  /// Base poses: samples drawn from the costmap per pose returned (the best by density win).
  int oversampling = 4;
  /// Ranking: candidates predicted to succeed with less than this are dropped (unless every
  /// candidate is; then the ranking is kept whole).
  double min_success = 0.05;
  /// Placements: a spot goes behind the heuristic's order only when its predicted success is
  /// at least this far below the best spot's. Spots of one seat region differ in prediction by
  /// a few thousandths (a split on a handful of instances deep in a tree); ordering by such
  /// differences put every cutlery spot in the same half of the region.
  double placement_margin = 0.1;
  /// Grasps: the same for arm and grasp type. A knife's grasps with either arm differ in
  /// prediction by 0.01-0.03 (campaign 26's v4: left/top 0.317, right/top 0.286); ordering by
  /// that had the learned robots take 73 % of their cutlery with the left arm, whose placings
  /// succeeded 0.59 of the time against the right arm's 0.68 (batch 0, at random: 0.66, 0.74).
  double grasp_margin = 0.05;
  /// Task types whose expectation models rank grasps and placements.
  std::string grasp_task = "PickingUpAnObject";
  std::string place_task = "PlacingAnObject";
};

/// ExperienceModels from a model directory.
class LearnedExperience : public ExperienceModels {
 public:
  /// Reads DIR (learners::ModelDirectory; throws learners::ModelFileError naming the file).
  static std::unique_ptr<LearnedExperience> load(const std::filesystem::path& dir,
                                                 LearnedExperienceConfig config = {});

  std::string version() const override { return version_; }
  std::vector<ResidenceCandidate> residence_locations(const std::string& object_type,
                                                      const Situation& situation) const override;
  std::vector<BasePoseCandidate> base_poses(const std::string& object_type,
                                            const std::string& purpose, const Situation& situation,
                                            Rng& rng, int count) const override;
  std::vector<GraspCandidate> rank_grasps(const std::string& object_type,
                                          const std::vector<GraspCandidate>& valid,
                                          const Situation& situation) const override;
  std::vector<PlacementCandidate> rank_placements(const std::string& object_type,
                                                  const std::vector<PlacementCandidate>& valid,
                                                  const Situation& situation) const override;
  std::optional<bool> skip_optional_step(const std::vector<std::string>& chain) const override;

  /// The predicted success of `task_type` with these parameters over every node of that
  /// type (weighted by instances); nullopt when the model does not know the task.
  std::optional<double> predicted_success(const std::string& task_type,
                                          const learners::ParameterValues& params) const;

 private:
  LearnedExperienceConfig config_;
  std::string version_;
  std::optional<learners::ResidencePriors> priors_;
  std::map<std::string, learners::Mmvg> costmaps_;  // by costmap key ("TYPE", "TYPE@LOC")
  std::optional<learners::ExpectationModel> expectation_;
  nlohmann::json prototypical_;  // prototypical_experience.json (null when absent)
};

}  // namespace autoexp::scenario::plans
