// The planner's belief of the collision environment (thesis 6.4): its own copy of the world
// model in which only contacts that involve the robot (or objects attached to it) are
// generated, a registry of collision objects that plans add, remove, attach to a hand, detach
// and temporarily ignore, and the collision check used by IK, the arm and the base planners.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/mujoco_ptr.h"
#include "planner/pose.h"
#include "planner/robot_model.h"

namespace autoexp::planner {

/// Settings of a planning scene.
struct PlanningSceneConfig {
  double padding = 0.01;  ///< safety distance (m) between robot/attached geoms and the rest
  /// Robot links may overlap each other this deep (m) before it counts: the world's robot
  /// does not collide with itself physically, and its park pose rests the upper arms 1 cm
  /// into the torso's box; links passing through each other go far deeper.
  double self_tolerance = 0.02;
};

/// One offending contact, for diagnostics ("which link hit what").
struct Collision {
  std::string body1;      ///< robot or attached body
  std::string body2;      ///< what it touched
  double distance = 0.0;  ///< signed distance (m), negative = penetration
};

/// How the scene treats a registered collision object.
enum class ObjectState {
  kAbsent,    ///< not in the scene: never collides
  kPresent,   ///< at its stored pose
  kAttached,  ///< moves with a hand and is checked against everything but that hand
};

/// A planning copy of a world model. Single-threaded; copying the scene is not allowed (each
/// planner thread would get its own scene). Bodies of the world that are not registered are
/// present at the pose the last sync() gave them.
class PlanningScene {
 public:
  /// Copies `world` (the caller keeps ownership of it) and resolves the robot in the copy.
  PlanningScene(const mjModel* world, const RobotConfig& robot, PlanningSceneConfig config = {});
  PlanningScene(const PlanningScene&) = delete;
  PlanningScene& operator=(const PlanningScene&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const RobotModel& robot() const { return robot_; }
  const PlanningSceneConfig& config() const { return config_; }

  /// Mirrors the world's joint positions (robot, containers, objects) into the planning data,
  /// then applies the registry (absent objects vanish, present ones sit at their stored pose).
  void sync(const mjData* world);

  /// Declares body `name` a managed collision object (initially present at its synced pose).
  /// Throws std::invalid_argument for unknown or robot bodies.
  void register_object(const std::string& name);
  /// Puts a registered object (a body with a free joint) into the scene at `pose` (world).
  void add_object(const std::string& name, const Pose& pose);
  /// Puts a registered object into the scene at the pose it has in the planning data now.
  void add_object(const std::string& name);
  /// Takes a registered object out of the scene.
  void remove_object(const std::string& name);
  /// Takes every registered object out of the scene (thesis clear-collision-environment);
  /// add_object brings one back.
  void clear_objects();
  /// Attaches a registered object to arm `arm`'s hand at their current relative pose; it then
  /// moves with the hand in every check and may touch that hand.
  void attach_object(const std::string& name, int arm);
  /// Detaches an object; it stays present at the pose it had when it was detached.
  void detach_object(const std::string& name);
  /// True if `name` was registered.
  bool is_registered(const std::string& name) const { return objects_.count(name) > 0; }
  /// State of a registered object; throws std::invalid_argument if it is not registered.
  ObjectState object_state(const std::string& name) const;
  /// The arm an object is attached to, if any.
  std::optional<int> attached_arm(const std::string& name) const;
  /// Pose of the object relative to its hand (only for attached objects).
  Pose attached_offset(const std::string& name) const;

  /// RAII scope in which contacts with the named bodies do not count (force grasps, thesis
  /// "without-collision-object"). Scopes nest; leaving one restores the previous state.
  class IgnoreScope {
   public:
    IgnoreScope(PlanningScene& scene, std::vector<int> bodies);
    ~IgnoreScope();
    IgnoreScope(IgnoreScope&& other) noexcept;
    IgnoreScope(const IgnoreScope&) = delete;
    IgnoreScope& operator=(const IgnoreScope&) = delete;
    IgnoreScope& operator=(IgnoreScope&&) = delete;

   private:
    PlanningScene* scene_;
    std::vector<int> bodies_;
  };
  /// RAII scope that restores the planning data's joint positions when it ends: planners
  /// leave the scene as they found it.
  class StateScope {
   public:
    explicit StateScope(PlanningScene& scene);
    ~StateScope();
    StateScope(const StateScope&) = delete;
    StateScope& operator=(const StateScope&) = delete;

   private:
    PlanningScene& scene_;
    std::vector<mjtNum> qpos_;
  };

  /// Ignores the named bodies (any non-robot body) until the returned scope ends.
  [[nodiscard]] IgnoreScope without_objects(const std::vector<std::string>& names);

  /// Writes arm joint values / the base pose into the planning data (no check yet).
  void set_arm(int arm, const Eigen::VectorXd& q) { robot_.set_arm_positions(data(), arm, q); }
  void set_base(const BasePose& pose) { robot_.set_base_pose(data(), pose); }

  /// What moves in the coming checks. kAll: anything may (full MuJoCo collision pass).
  /// kArm: only one arm (and what it holds) moves, so only its links are kinematically
  /// updated and only pairs with them are tested. kRobot: the whole robot moves rigidly over
  /// the floor (base planning), so only robot-vs-environment pairs are tested.
  enum class Focus { kAll, kArm, kRobot };
  /// RAII scope of a focus; restores the previous one when it ends.
  class FocusScope {
   public:
    FocusScope(PlanningScene& scene, Focus focus, int arm);
    ~FocusScope();
    FocusScope(const FocusScope&) = delete;
    FocusScope& operator=(const FocusScope&) = delete;

   private:
    PlanningScene& scene_;
    Focus focus_;
    int arm_;
  };
  /// Checks until the scope ends move arm `arm` only.
  [[nodiscard]] FocusScope focus_arm(int arm) { return FocusScope(*this, Focus::kArm, arm); }
  /// Checks until the scope ends move the whole robot rigidly.
  [[nodiscard]] FocusScope focus_robot() { return FocusScope(*this, Focus::kRobot, -1); }

  /// Forward kinematics of the planning data (places attached objects too).
  void forward();
  /// True if the state in the planning data collides (runs forward() itself).
  bool in_collision();
  /// Every offending contact of the current state (runs forward() itself).
  std::vector<Collision> collisions();
  /// Number of in_collision() calls so far (for benchmarks).
  std::size_t check_count() const { return checks_; }

  /// Sets the padding (m) used from now on; returns the previous one.
  double set_padding(double padding);

  /// Body id of a named body, or throws std::invalid_argument.
  int body_id(const std::string& name) const;

 private:
  struct Managed {
    int body = -1;
    int free_qpos = -1;  ///< qpos address of its free joint, -1 if none
    ObjectState state = ObjectState::kPresent;
    bool pose_set = false;
    Pose pose = Pose::Identity();    ///< stored world pose (kPresent with pose_set)
    int arm = -1;                    ///< kAttached
    Pose offset = Pose::Identity();  ///< kAttached: hand → object
  };

  Managed& managed(const std::string& name);
  void set_focus(Focus focus, int arm);
  void build_pairs();
  bool scan(std::vector<Collision>* out);
  Collision describe(const mjContact& contact) const;
  const Managed& managed(const std::string& name) const;
  void apply_masks();
  void place_attached();
  bool counts(const mjContact& contact) const;

  ModelPtr model_;
  DataPtr data_;
  RobotModel robot_;
  PlanningSceneConfig config_;
  std::map<std::string, Managed> objects_;
  std::vector<int> original_contype_;
  std::vector<int> original_conaffinity_;
  std::vector<int> ignored_;        ///< per body: number of scopes ignoring it
  std::vector<int> attached_arm_;   ///< per body: arm it is attached to, -1
  std::vector<char> allowed_self_;  ///< nbody×nbody robot pairs touching at qpos0
  std::vector<char> floor_plane_;   ///< per geom: an upward-facing plane (ignored)
  std::size_t checks_ = 0;
  // Focused checking (see Focus).
  Focus focus_ = Focus::kAll;
  int focus_arm_ = -1;
  bool pairs_dirty_ = true;
  std::vector<std::pair<int, int>> pairs_;  ///< candidate geom pairs (moving, other)
  std::vector<int> focus_bodies_;           ///< arm subtree in tree order (kArm)
  Eigen::Vector3d focus_centre_ = Eigen::Vector3d::Zero();  ///< shoulder the pairs were built for
  std::vector<char> excluded_;  ///< nbody×nbody <contact><exclude> pairs
};

}  // namespace autoexp::planner
