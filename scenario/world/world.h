// The simulated kitchen of one episode: the MuJoCo model and state built from a SceneSpec,
// the object registry, stepping (with the robot's gravity counterbalance and sleeping of
// resting objects), grasp fixation by weld equality, and access to containers and frames.
// Units: metres, radians, seconds of simulated time.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenario/knowledge/knowledge.h"
#include "scenario/world/internal/mujoco_ptr.h"
#include "scenario/world/scene.h"

namespace autoexp::scenario {

/// One of the robot's arms.
enum class Arm { kLeft, kRight };
/// "left" / "right".
const char* arm_name(Arm arm);
/// The MJCF name prefix of an arm: "l" / "r".
const char* arm_prefix(Arm arm);

/// A pose in the world frame: position and unit quaternion (w, x, y, z).
struct Pose {
  Vec3 position{};
  std::array<double, 4> quaternion{1, 0, 0, 0};
};

/// Joint values of one arm in chain order (shoulder pan, shoulder lift, upper arm roll, elbow
/// flex, forearm roll, wrist flex, wrist roll), radians.
using ArmJoints = std::array<double, 7>;
/// The park pose of an arm (scenario/models/README.md): folded in front of the torso.
ArmJoints park_pose(Arm arm);

/// The simulation of one episode's kitchen. Not copyable; the model and data are owned here.
class World {
 public:
  struct Options {
    /// Objects resting untouched for a while stop being simulated until something comes near
    /// (their contacts are skipped and their state is frozen); see step().
    bool sleep = true;
    /// Cancel gravity on the robot's torso, head and arm joints (the PR2's counterbalance).
    bool gravity_compensation = true;
    /// Run this long (s) with the robot holding its pose after loading, so objects settle;
    /// negative: the knowledge base's scene settle-time.
    double settle_time = -1;
    std::filesystem::path models_dir = default_models_dir();
  };

  /// Builds the scene's MJCF, loads it, puts the base at spec.robot_start with the arms in the
  /// park pose and lets the scene settle. Throws std::runtime_error when the model cannot be
  /// built or when objects start interpenetrating (more than 1 mm).
  World(const KnowledgeBase& kb, SceneSpec spec, Options options);
  World(const KnowledgeBase& kb, SceneSpec spec) : World(kb, std::move(spec), Options{}) {}
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjModel* model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }
  const KnowledgeBase& knowledge() const { return *kb_; }
  const SceneSpec& spec() const { return spec_; }
  /// Simulated time (s).
  double time() const { return data_->time; }

  /// Advances the simulation by `steps` steps of the model's timestep (6 ms). Per step:
  /// gravity compensation of the robot (qfrc_applied), waking objects something approaches,
  /// putting resting objects to sleep, mj_step. Between calls the model is unmodified (sleeping
  /// objects' contacts are switched off only inside the step), so copies of it are complete.
  /// Stepping with mj_step directly is safe (objects then simply never sleep): when the time
  /// moved since the last step(), every object is woken first.
  void step(int steps = 1);

  // --- objects ---
  const std::vector<ObjectInstance>& objects() const { return spec_.objects; }
  /// Index of the object named `name` in objects(), or -1.
  int object_index(const std::string& name) const;
  /// MJCF body id of an object. Throws std::out_of_range for unknown names.
  int object_body(const std::string& name) const;
  /// Current pose of an object's frame.
  Pose object_pose(const std::string& name) const;
  /// True when the object is currently asleep.
  bool asleep(const std::string& name) const;
  /// Wakes every object (e.g. after moving objects by hand).
  void wake_all();
  /// Number of objects currently asleep.
  int sleeping_count() const;

  // --- grasp fixation (the thesis's attache plugin) ---
  /// True when both finger pads of `arm` touch the object (contacts of the last step).
  bool fingers_touch(Arm arm, const std::string& object) const;
  /// Welds the object to the arm's palm at its current relative pose. Unless `force`, only
  /// when both fingers touch it. Returns false (and changes nothing) when not touching or
  /// when the arm already holds something.
  bool attach(Arm arm, const std::string& object, bool force = false);
  /// Releases whatever the arm holds (no-op when empty).
  void detach(Arm arm);
  /// The object the arm holds, if any.
  std::optional<std::string> attached(Arm arm) const;

  // --- containers and frames ---
  /// Current value of a joint (m or rad). Throws std::out_of_range for unknown joints.
  double joint_position(const std::string& joint) const;
  /// Normalised opening degree (0 closed .. 1 open) of a knowledge-base container.
  double opening_degree(const std::string& container) const;
  /// True when the container is open at least its open-degree.
  bool is_open(const std::string& container) const;
  /// Sets a container's opening kinematically (tests, scene set-up); a drawer carries the
  /// objects lying in it. Wakes all objects.
  void set_opening_degree(const std::string& container, double degree);
  /// World pose of a site (regions, seats, handles, TCPs). Throws std::out_of_range.
  Pose site_pose(const std::string& site) const;
  /// Half extents of a box site.
  Vec3 site_size(const std::string& site) const;
  /// The knowledge-base location whose region contains the point (the bottom centre of an
  /// object resting there, 3 cm tolerance), "floor" near the floor, or "" when none does.
  std::string location_at(const Vec3& point) const;

  // --- robot ---
  /// Base pose (x, y, yaw) of the footprint.
  Vec3 base_pose() const;
  /// Sets an arm's joints and position targets at once (kinematic; for set-up and tests).
  void set_arm(Arm arm, const ArmJoints& q);
  /// Sets the base pose kinematically (set-up and tests); velocities are zeroed.
  void set_base(const Vec3& pose);
  /// Turns the head kinematically (joints and position targets) so that the head camera looks
  /// at `target` (world); returns false when a joint limit kept it from getting there.
  bool point_head(const Vec3& target);

 private:
  struct ObjectState {
    int body = -1;
    Vec3 centre{};  // bounding sphere of the collision geoms, in the body frame
    double radius = 0;
    int qpos = -1, dof = -1;
    std::vector<int> geoms;  // collision geoms and their collision bits
    std::vector<int> contype, conaffinity;
    bool asleep = false;
    int still_steps = 0;
    std::array<double, 7> frozen_qpos{};
  };

  void set_initial_state();
  void check_interpenetration() const;
  void update_sleep();
  void update_robot_sphere();
  bool near_active_geometry(const ObjectState& o, double margin) const;
  int joint_id(const std::string& joint) const;
  int site_id(const std::string& site) const;

  const KnowledgeBase* kb_;
  SceneSpec spec_;
  Options options_;
  internal::ModelPtr model_;
  internal::DataPtr data_;
  std::vector<ObjectState> state_;
  std::vector<int> robot_dofs_;   // torso, head, arms (gravity compensation)
  std::vector<int> robot_geoms_;  // collision geoms of the robot
  Vec3 robot_centre_{};           // bounding sphere of the robot's geoms (world)
  double robot_radius_ = 0;
  std::vector<int> articulated_joints_;  // container joints (moving furniture wakes objects)
  struct SelfClosingHinge {
    int qpos = -1, dof = -1;
    double below = 0, torque = 0;  // joint value (rad) under which it pulls, N m
  };
  std::vector<SelfClosingHinge> self_closing_;  // doors on cam hinges (furniture.yaml)
  std::array<int, 2> grasp_eq_{-1, -1};
  std::array<int, 2> attached_{-1, -1};  // object index per arm
  double last_step_time_ = -1;           // d->time after the last step() (detects raw mj_step)
};

}  // namespace autoexp::scenario
