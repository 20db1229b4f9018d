// Where the plans' decisions come from (thesis 4.1.2, 6.1.3, 7.2): every decision point asks
// DecisionSources for a lazy sequence of candidates, assembled in the thesis's priority order
// — the task description, the context (with_context constraints), experience (learned models),
// the knowledge base, and a heuristic fallback. Candidates say which layer produced them.
// Batch 0 (no models) uses exactly DESIGN.md's heuristics: residence locations in knowledge-
// base order, base poses from a Gaussian around the object, and a random choice among the
// valid arms, grasps and placements. ExperienceModels is the plug-in point for learned
// residence priors, MMVG base-pose costmaps and expectation-model choices (issue 8); its
// default answers nothing.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learners/random.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/plans/designator.h"
#include "scenario/plans/lazy.h"

namespace autoexp::scenario::plans {

/// Layer names, in priority order.
inline constexpr const char* kFromTask = "task";
inline constexpr const char* kFromContext = "context";
inline constexpr const char* kFromExperience = "experience";
inline constexpr const char* kFromKnowledge = "knowledge";
inline constexpr const char* kFromHeuristic = "heuristic";

/// A place to search for an object.
struct ResidenceCandidate {
  std::string location;  ///< knowledge-base location
  double prior = 0;      ///< probability of finding the object there (as the source says)
  std::string source;
};

/// Where to stand to act on an object: relative to the object (polar, in the world frame) and
/// the resulting base pose. Metres, radians.
struct BasePoseCandidate {
  double distance = 0;           ///< robot-to-object distance in the ground plane
  double angle = 0;              ///< direction object -> robot (world yaw)
  double yaw_offset = 0;         ///< base yaw minus the yaw that faces the object
  double x = 0, y = 0, yaw = 0;  ///< base pose in the world
  std::string source;
};

/// Which arm and which of the object type's grasps (objects.yaml) to use.
struct GraspCandidate {
  std::string arm;
  std::string grasp;
  std::string source;
};

/// Where an object's centre goes in its destination frame (a seat frame: x away from the
/// person, y to the person's left), with its yaw relative to that frame. Metres, radians.
struct PlacementCandidate {
  double x = 0, y = 0, yaw = 0;
  std::string source;
};

/// The situation a decision is made in, as learned models see it (meal, day, attendants,
/// object type, location, ...; a JSON object).
using Situation = nlohmann::json;

/// Learned models the plans consult between the context and the knowledge base. Every
/// method may answer "nothing" (empty), and then the lower layers decide.
class ExperienceModels {
 public:
  virtual ~ExperienceModels() = default;
  /// Model version (recorded as episode metadata); "" when there are no models.
  virtual std::string version() const { return {}; }
  /// Learned residence priors: where objects of this type were found in this situation,
  /// most probable first.
  virtual std::vector<ResidenceCandidate> residence_locations(const std::string& object_type,
                                                              const Situation& situation) const;
  /// Learned base poses relative to the object (MMVG costmap samples), best first; `count`
  /// is how many the plan may try. Only distance/angle/yaw_offset need to be filled.
  virtual std::vector<BasePoseCandidate> base_poses(const std::string& object_type,
                                                    const std::string& purpose,
                                                    const Situation& situation, Rng& rng,
                                                    int count) const;
  /// Expectation-model choice: the given valid candidates reordered by predicted success
  /// (possibly dropping hopeless ones); empty = no opinion.
  virtual std::vector<GraspCandidate> rank_grasps(const std::string& object_type,
                                                  const std::vector<GraspCandidate>& valid,
                                                  const Situation& situation) const;
  /// Expectation-model choice among placement candidates; empty = no opinion.
  virtual std::vector<PlacementCandidate> rank_placements(
      const std::string& object_type, const std::vector<PlacementCandidate>& valid,
      const Situation& situation) const;
  /// Prototypical-experience strategy for an optional step (Algorithm 5.8, Table 5.3): true
  /// when leaving out the task at the end of `chain` (task types of the running plans,
  /// outermost first) ranks better, false when keeping it does; nullopt = no opinion.
  virtual std::optional<bool> skip_optional_step(const std::vector<std::string>& chain) const;
};

/// The models of directory `dir` (the supervisor's AUTOEXP_MODELS / --models): an empty
/// path gives the empty experience layer. Throws std::runtime_error naming the directory
/// when it does not exist. (Model readers arrive with the learning loop; until then a
/// present directory gives its name as the version and no answers.)
std::unique_ptr<ExperienceModels> load_experience_models(const std::filesystem::path& dir);

/// Settings of the heuristic layers (metres, radians).
struct HeuristicConfig {
  double base_sigma = 0.45;    ///< std. dev. of the Gaussian around the object
  double reach_min = 0.40;     ///< base poses nearer than this to the object are rejected
  double reach_max = 0.80;     ///< ... and farther than this (the arm's reach at counter height)
  double look_distance = 1.0;  ///< preferred distance when only looking at a place
  /// Base centre to an open drawer's handle when looking into it from above (m).
  double drawer_look_distance = 0.42;
  double look_sigma = 0.35;
  double look_min = 0.55, look_max = 1.5;
  int base_samples = 8;               ///< base poses a plan may try for one object
  int placement_samples = 24;         ///< placements drawn uniformly from the destination region
  double placement_grid_step = 0.01;  ///< spacing of the grid tried after the draws (m)
};

/// Where to stand to operate a container's handle with `arm` (the semantic map's knowledge
/// layer): behind the handle at `handle` (world; closed or current position) against the
/// gripper's approach, facing along it, `distance` back. Drawers: the handle in front of that
/// arm's shoulder (`shoulder` to the side). Doors: in front of the hinge side, so that the
/// swinging door passes by the robot instead of into it (the embodiment's base follows the
/// handle from there). Returns {"x", "y", "yaw"} (m, rad).
nlohmann::json handle_stand_pose(const Container& container, const Vec3& handle,
                                 const std::string& arm, double distance = 0.70,
                                 double shoulder = 0.19);

/// Where to stand to look into a container behind a door that stands open: `distance` in
/// front of the region centre `region`, `aside` towards the handle's edge (away from the
/// hinge, so that the open door is not in the line of sight). Returns {"x", "y"}: the base
/// faces the region.
nlohmann::json look_in_pose(const Container& container, const Vec3& region, double distance,
                            double aside = 0.3);

/// The arm on the handle's side of a door as seen from its stand pose ("left" or "right");
/// "" for drawers (either arm).
std::string handle_side_arm(const Container& container);

/// The decision interface of the plans.
class DecisionSources {
 public:
  /// `experience` and `kb` must outlive this; `rng` is the plans' decision stream.
  DecisionSources(const KnowledgeBase& kb, const ExperienceModels& experience, Rng& rng,
                  HeuristicConfig config = {});

  const KnowledgeBase& knowledge() const { return *kb_; }
  const ExperienceModels& experience() const { return *experience_; }
  const HeuristicConfig& config() const { return config_; }
  /// The static occupancy the costmaps avoid: returns true when the base fits at (x, y).
  /// Without one every pose of the Gaussian is a candidate.
  void set_free_space(std::function<bool(double, double)> free_space) {
    free_space_ = std::move(free_space);
  }
  /// The robot's own check of a sampled base pose against what it currently knows of the
  /// scene (floor obstacles it has seen, doors left open): experience and heuristic samples
  /// that fail it are skipped. Poses given by the task, the context or the knowledge base are
  /// always tried (and may fail at navigation).
  void set_base_check(std::function<bool(const BasePoseCandidate&)> check) {
    base_check_ = std::move(check);
  }

  /// Places to search an object (4.3.5 possible-residence-locations): the designator's "at"
  /// (task), the "search-locations" constraint (context; when present only these places are
  /// searched), learned priors (experience), the type's usual locations in knowledge-base
  /// order (knowledge), then every other location it fits in (heuristic). Each location once.
  Lazy<ResidenceCandidate> residence_locations(const Designator& object,
                                               const Situation& situation);

  /// Base poses to act on something at world point (x, y): the designator's "base-pose"
  /// (task: {x, y, yaw}), the "base-pose" constraint (context), learned relative poses
  /// (experience; one that fails the base check steps back along its direction, within the
  /// reach ring, until it passes), the designator's "knowledge-base-pose" (knowledge), then the
  /// heuristic Gaussian around the point (rejected outside the reach ring and inside the static
  /// map's furniture), each facing the point. `purpose` is "grasp", "place" or "look".
  Lazy<BasePoseCandidate> base_poses(const Designator& target, double x, double y,
                                     const std::string& purpose, const Situation& situation);

  /// Arm and grasp choices for an object type: the designator's "arm"/"grasp" (task), the
  /// "valid-arms" constraint (context, a filter on every layer), the expectation model's
  /// order (experience), otherwise a random order of every grasp of the type (knowledge)
  /// with every valid arm.
  Lazy<GraspCandidate> grasps(const Designator& action, const std::string& object_type,
                              const std::vector<std::string>& robot_arms,
                              const Situation& situation);

  /// Placements inside a destination region box (seat frame intervals): the designator's
  /// "placement" (task: {x, y, yaw}), the expectation model's order (experience: asked about
  /// each spot with the designator's "held-yaw", the object's yaw in the seat frame), otherwise
  /// uniform random points of the region (knowledge gives the region, chance the point); then
  /// every point of a grid over the region, nearest its centre first (the room the draws
  /// missed where the region is mostly covered).
  Lazy<PlacementCandidate> placements(const Designator& destination, const std::string& object_type,
                                      const Interval& x_range, const Interval& y_range,
                                      const Situation& situation);

  /// The arms allowed by the "valid-arms" constraint (all of `robot_arms` without one).
  static std::vector<std::string> valid_arms(const std::vector<std::string>& robot_arms);

  /// Whether the running plan leaves out its optional step `task_type`: the context
  /// constraint `required` (true: the step is always done) comes first, then the
  /// prototypical experience's strategy (experience); without either the step is done.
  bool leave_out_step(const std::string& task_type, const std::string& required) const;

 private:
  BasePoseCandidate at_relative(double x, double y, double distance, double angle,
                                double yaw_offset, const std::string& source) const;
  const KnowledgeBase* kb_;
  const ExperienceModels* experience_;
  Rng* rng_;
  HeuristicConfig config_;
  std::function<bool(double, double)> free_space_;
  std::function<bool(const BasePoseCandidate&)> base_check_;
};

}  // namespace autoexp::scenario::plans
