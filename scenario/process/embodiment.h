// The process modules of thesis Table 4.1 on a MuJoCo world: navigate, reach (free arm
// motions), pre-grasp/grasp/enclose/lift/carry, pre-putdown/putdown/release/unhand/park,
// move-torso, look, and the bookkeeping that keeps the planning scene (thesis 6.4) in step
// with what the robot did. Every primitive returns an Outcome with the thesis's failure
// class. The container primitives live in articulation.h.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/arm_planner.h"
#include "planner/base_planner.h"
#include "planner/controller.h"
#include "planner/planning_scene.h"
#include "scenario/process/in_hand_monitor.h"
#include "scenario/process/outcome.h"

namespace autoexp::scenario {

/// Settings of the process modules (all lengths m, angles rad, times s of simulated time).
struct ProcessConfig {
  planner::ArmPlannerOptions arm_planning;    ///< seed is replaced per motion
  planner::BasePlannerOptions base_planning;  ///< seed is replaced per motion
  planner::IkOptions ik;
  planner::LinearMotionOptions linear;
  planner::TrackingOptions arm_tracking;
  planner::TrackingOptions base_tracking;
  planner::PlanningSceneConfig scene;
  double pregrasp_distance = 0.10;  ///< TCP stand-off before the linear approach
  /// Safety distance of the straight approach into a grasp (the fingers may pass this close to
  /// the object's neighbours, e.g. cutlery side by side in a drawer) and of the way back out
  /// of a put-down; elsewhere the scene's.
  double approach_padding = 0.003;
  double pregrasp_clearance = 0.015;   ///< finger opening beyond the object's half width
  int approach_attempts = 6;           ///< pre-grasp IK solutions tried for a free approach
  double lift_height = 0.06;           ///< linear lift after enclosing
  double putdown_clearance = 0.06;     ///< pre-putdown height above the put-down pose
  double unhand_distance = 0.10;       ///< linear retreat after releasing
  double carry_forward = 0.45;         ///< carry TCP: ahead of the base centre
  double carry_sideways = 0.22;        ///< carry TCP: towards the arm's side
  double carry_height = 0.0;           ///< carry TCP: above the shoulder
  double navigation_tolerance = 0.03;  ///< final base position error
  double navigation_yaw_tolerance = 0.05;
  double slip_distance = 0.02;  ///< in-hand displacement that counts as lost
  double slip_angle = 0.25;
  double placement_tolerance = 0.02;  ///< put-down pose error that still counts as placed
  /// Largest joint error (rad) of an arm that counts as parked: navigation does not re-park it,
  /// and a park motion that ends this close succeeds although it did not settle at the
  /// tracking tolerance (a hand resting against a door keeps it a degree off).
  double park_tolerance = 0.035;
  double head_speed = 1.0;    ///< rad/s
  double torso_speed = 0.05;  ///< m/s
  /// Things standing on the floor up to this mass (kg; a laundry basket, a cardboard box,
  /// something dropped) the base may push aside when no way around them exists; 0: none.
  double pushable_mass = 5.0;
  /// Speed of a drive that pushes something, as a share of the base's maximum.
  double push_speed = 0.3;
};

/// The robot's embodiment in one simulation. Owns the planning scene (its own model copy),
/// the planners and the controller; the world keeps the mjModel/mjData (it must outlive this).
class Embodiment {
 public:
  /// `seed` makes every motion query of this embodiment reproducible (episode stream).
  Embodiment(planner::Physics physics, const planner::RobotConfig& robot, std::uint64_t seed,
             ProcessConfig config = {});

  planner::Controller& controller() { return controller_; }
  planner::PlanningScene& scene() { return scene_; }
  const planner::RobotModel& robot() const { return controller_.robot(); }
  const ProcessConfig& config() const { return config_; }
  mjModel* model() { return controller_.model(); }
  mjData* data() { return controller_.data(); }
  /// Arm index by name ("left"/"right"); throws std::invalid_argument.
  int arm(const std::string& name) const { return planner::arm_index(robot().config(), name); }
  const std::string& arm_name(int arm) const;

  /// Mirrors the world into the planning scene (keeps the registry).
  void sync() { scene_.sync(data()); }

  // --- Navigation (Table 4.1 navigate) ---
  /// Moves the base to `goal` along a planned collision-free path; arms that hold nothing are
  /// parked first. location-not-reached when no path exists, the goal is blocked, or the
  /// base does not arrive; object-lost if a held object slips on the way.
  Outcome navigate(const planner::BasePose& goal);
  /// Raises or lowers the torso to `height` (m of lift).
  Outcome move_torso(double height);

  // --- Head (Table 4.1 look) ---
  /// Points the head camera at a world point.
  Outcome look_at(const Eigen::Vector3d& point);

  // --- Arm motions (Table 4.1 reach) ---
  /// Free (collision-avoiding) motion of the TCP to `tcp` (world).
  /// `object` names what the motion is for in the outcome (default: the held object).
  Outcome reach(int arm, const planner::Pose& tcp, const std::string& primitive = "reach",
                const std::string& object = "");
  /// Free motion to joint values. Loose objects the robot touches when it starts (a dropped
  /// plate lying against the elbow, say) do not block it: the arm pushes them aside.
  Outcome reach_joints(int arm, const Eigen::VectorXd& q, const std::string& primitive);
  /// Straight-line TCP motion; `check` = collision checks on the way (objects in
  /// `ignore` never count).
  Outcome move_linear(int arm, const planner::Pose& tcp, const std::string& primitive, bool check,
                      const std::vector<std::string>& ignore = {}, const std::string& object = "");
  /// Park pose of the arm (thesis "park").
  Outcome park(int arm);
  /// Out of contact, then parked: a short unchecked straight TCP motion (the hand may touch
  /// what it worked on, the upper arm the torso) back along the approach axis, else forward,
  /// up or outwards to the arm's side; the first after which the arm parks wins.
  Outcome retract(int arm);
  /// Carry pose: ahead of the base at shoulder height on the arm's side; a held object keeps
  /// its current (upright) orientation, an empty hand points ahead. Where that is blocked the
  /// base backs out, then the object is carried nearer the middle (half, then none of
  /// `carry_sideways`).
  Outcome carry(int arm);
  /// The carry TCP pose for the arm at the current base pose (the held object's centre — its
  /// body frame — is at the carry point), `sideways` towards the arm's side.
  planner::Pose carry_pose(int arm);
  planner::Pose carry_pose(int arm, double sideways);

  // --- Grasping (Figure 4.8a) ---
  /// TCP pose that grasps `object` with the handle/grasp frame `object_to_grasp` (T_O^H in
  /// the object's body frame; x = approach direction) offset by `tcp_to_grasp` (T_T^H).
  planner::Pose grasp_tcp(const std::string& object, const planner::Pose& object_to_grasp,
                          const planner::Pose& tcp_to_grasp = planner::Pose::Identity());
  /// Free motion to a pre-pose `pre` chosen so that the straight line from it to `at` is free
  /// (objects in `ignore` do not count): IK solutions are tried until one's linear approach
  /// works (thesis 4.3.3), then the arm plans to it.
  Outcome reach_for_approach(int arm, const planner::Pose& pre, const planner::Pose& at,
                             const std::vector<std::string>& ignore, const std::string& primitive,
                             const std::string& object);
  /// Opens the gripper and moves to the pre-grasp pose (pregrasp_distance before the grasp).
  /// With the grasp's object `width` (> 0) the fingers open only pregrasp_clearance wider on
  /// each side, so they pass between neighbours (cutlery side by side in a drawer).
  Outcome pregrasp(int arm, const std::string& object, const planner::Pose& object_to_grasp,
                   double width = 0.0);
  /// Linear approach into the grasp pose, the object ignored (force grasp).
  Outcome grasp(int arm, const std::string& object, const planner::Pose& object_to_grasp);
  /// Closes the gripper; the weld engages only if both fingers touch the object, then the
  /// object is attached in the planning scene. manipulation-failed otherwise.
  Outcome enclose(int arm, const std::string& object);
  /// Linear lift of the held object by lift_height.
  Outcome lift(int arm);
  /// pregrasp → grasp → enclose → lift → carry; stops at the first failure.
  Outcome pick(int arm, const std::string& object, const planner::Pose& object_to_grasp);

  // --- Putting down (Figure 4.8b) ---
  /// Moves the held object above `object_pose` (world pose of the object's body frame).
  Outcome pre_putdown(int arm, const planner::Pose& object_pose);
  /// Linear motion that puts the held object at `object_pose` (collisions ignored).
  Outcome putdown(int arm, const planner::Pose& object_pose);
  /// Opens the hand: weld off, fingers open, object detached in the planning scene.
  Outcome release(int arm);
  /// Linear retreat of the TCP by unhand_distance, the released object ignored.
  Outcome unhand(int arm, const std::string& object);
  /// pre-putdown → putdown → release → unhand → park, then checks the object's pose.
  Outcome put_down(int arm, const planner::Pose& object_pose);

  /// Every primitive's outcome so far, in the order they ended (composites such as pick
  /// and put_down log their parts, then themselves).
  const std::vector<Outcome>& log() const { return log_; }

  /// The object an arm holds, or empty.
  const std::string& held_object(int arm) const;
  /// World pose of a body (ground truth of the simulation).
  planner::Pose true_pose(const std::string& body);
  /// Loose objects (free bodies, not held) that lie on or in body `body` now (by their poses):
  /// what rides along when that drawer moves.
  std::vector<std::string> objects_resting_on(const std::string& body);
  /// The arm planner (IK, free and linear motions) on the planning scene.
  planner::ArmPlanner& arm_planner() { return arm_planner_; }
  /// True when the robot could stand at `goal` as navigate would arrive there (empty arms
  /// parked, held objects carried), and with every arm parked once they are put down, without
  /// touching anything its planning scene knows of.
  bool base_pose_free(const planner::BasePose& goal);
  /// Moves the base a few centimetres straight out of contact with whatever it touches (no
  /// collision checks on the way); true when it stands free afterwards.
  bool escape_contact();
  /// Where arm `arm`'s park pose would go through furniture (an open drawer beside the robot),
  /// drives the base a short step to where both the arm as it is and parked are free. True if
  /// the base moved.
  bool step_away_to_park(int arm);
  /// Drives the base a short step back (straight or diagonally) to where arm `arm` as it is
  /// (holding what it holds) touches nothing, on the way and there. True if the base moved.
  bool back_out(int arm);
  /// A fresh seed for the next motion query (deterministic sequence per embodiment).
  std::uint64_t next_seed();
  /// Starts / ends (and logs) the outcome of a primitive built outside this class.
  Outcome begin(const std::string& primitive, int arm, const std::string& object) const;
  Outcome& finish(Outcome& outcome);

  /// Monitor of the held objects' in-hand poses during motions (all arms).
  planner::Monitor transport_monitor();
  /// Largest in-hand displacement (m) of the object `arm` holds since it was grasped.
  double in_hand_displacement(int arm) const;

 private:
  struct Held {
    std::string object;
    int body = -1;
    std::unique_ptr<InHandMonitor> monitor;
  };
  Outcome execute_arm(Outcome outcome, const planner::ArmPlanResult& plan,
                      const planner::TrackingOptions& tracking);
  Outcome execute_arm(Outcome outcome, const planner::ArmPlanResult& plan) {
    return execute_arm(std::move(outcome), plan, config_.arm_tracking);
  }
  /// When the base stands where its last drive ended: that drive backwards (checked free
  /// again) followed by a plan from where it began to `goal`; none when that does not exist.
  std::optional<planner::BasePlanResult> retrace_last_drive(
      const planner::BasePose& start, const planner::BasePose& goal,
      const planner::BasePlannerOptions& options);
  /// A short straight base move at half speed, without planning (escapes and side steps).
  void drive_straight(const planner::BasePose& from, const planner::BasePose& to);
  /// reach_joints, tracked with `tracking`.
  Outcome move_to_joints(int arm, const Eigen::VectorXd& q, const std::string& primitive,
                         const planner::TrackingOptions& tracking);
  /// Registered objects, not held, that the robot touches in the simulation now or that lie
  /// over its base (dropped onto it: they ride along and would block every park pose).
  std::vector<std::string> loose_objects_on_robot();
  /// Free bodies (not the robot's, not held) resting on the floor that weigh at most
  /// config().pushable_mass.
  std::vector<std::string> pushable_floor_objects();
  /// Registered objects, not held, that arm `arm` at `q` collides with in the planning scene.
  std::vector<std::string> registered_objects_colliding(int arm, const Eigen::VectorXd& q);

  ProcessConfig config_;
  planner::Controller controller_;
  planner::PlanningScene scene_;
  planner::ArmPlanner arm_planner_;
  std::unique_ptr<planner::BasePlanner> base_planner_;
  std::vector<Held> held_;
  std::vector<planner::BasePose> last_drive_;  ///< path of the last planned drive
  std::vector<Outcome> log_;
  std::uint64_t seed_;
  std::uint64_t queries_ = 0;
};

}  // namespace autoexp::scenario
