// Populating an episode's kitchen from its task variance (thesis 7.1, issue 4): how many
// instances of each needed object exist (object-availability-factor), where they start (usual
// places with noise, sometimes unusual ones), distractors, clutter on tables (possibly inside
// seat areas), floor obstacles and chair positions. Parameters: scene.yaml.
// Units: metres, radians; world frame.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "learners/random.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/world/scene.h"
#include "scenario/world/task_sampler.h"

namespace autoexp::scenario {

/// The scene-relevant values of an episode's task variance (all optional).
struct SceneVariance {
  /// "object-availability-factor": instances per needed instance (0 .. 10).
  std::optional<double> availability_factor;
  /// "floor-obstacles": number of obstacles on the floor (0 .. 10).
  std::optional<int> floor_obstacles;

  /// Reads the keys above from a variance JSON object (other keys are ignored). Throws
  /// ProblemError naming the field for values of the wrong type or out of range.
  static SceneVariance from_json(const nlohmann::json& variance);
};

/// The empty kitchen's geometry the sampler places things in: region and seat frames and
/// the chairs' default poses, read once from the model.
class KitchenLayout {
 public:
  /// A box site: centre (on the supporting surface), yaw of its x axis, half extents.
  struct Frame {
    Vec3 pos{};
    double yaw = 0;
    Vec3 half{};
  };

  /// Loads kitchen.xml without objects from `models_dir`. Throws std::runtime_error.
  explicit KitchenLayout(const KnowledgeBase& kb,
                         const std::filesystem::path& models_dir = default_models_dir());
  /// The region of a knowledge-base location (containers closed).
  const Frame& region(const std::string& location) const;
  /// A seat site's frame (x away from the person, y to the person's left).
  const Frame& seat(const std::string& seat) const;
  /// Default pose of chair_i.
  const std::vector<ChairPose>& chairs() const { return chairs_; }

 private:
  std::map<std::string, Frame> regions_;
  std::map<std::string, Frame> seats_;
  std::vector<ChairPose> chairs_;
};

/// Samples the kitchen of an episode whose tasks are `tasks` on `problem`'s table. Every
/// random choice comes from `rng`. Objects that find no free spot after many tries are left
/// out (counted in `unplaced` when given).
SceneSpec sample_scene(const KnowledgeBase& kb, const KitchenLayout& layout, const Problem& problem,
                       const std::vector<Task>& tasks, const SceneVariance& variance, Rng& rng,
                       int* unplaced = nullptr);

/// Where an object is put: world position of its frame (bottom centre) and yaw (rad).
struct Placement {
  Vec3 position{};
  double yaw = 0;
};

/// The centre of a task's destination: its seat region's centre on the table, the object
/// turned with the seat (x away from the person); for "anywhere" objects the `anywhere_index`-th
/// spot beyond the seat area. Throws std::out_of_range for unknown seats.
Placement destination_pose(const KnowledgeBase& kb, const KitchenLayout& layout, const Task& task,
                           int anywhere_index);

/// The set table (thesis Figure 7.2): every task's object at its destination, nothing else.
SceneSpec goal_scene(const KnowledgeBase& kb, const KitchenLayout& layout,
                     const std::vector<Task>& tasks);

/// Everything an episode starts from: the problem, its tasks and the kitchen.
struct EpisodeSetup {
  Problem problem;
  std::vector<Task> tasks;
  SceneSpec scene;
  int unplaced = 0;  ///< objects that found no free spot
};

/// The setup of the episode with seed `seed` and task variance `variance` (a JSON object,
/// possibly empty): the problem from the variance (stream "problem" of the seed), the tasks,
/// and the scene (stream "scene"). Throws ProblemError for bad variance values.
EpisodeSetup sample_episode(const KnowledgeBase& kb, const KitchenLayout& layout,
                            const nlohmann::json& variance, std::uint64_t seed);

}  // namespace autoexp::scenario
