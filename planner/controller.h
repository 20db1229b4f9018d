// Execution of timed motions in MuJoCo physics (thesis 6.3.2 "control-failed"): position
// actuators follow a trajectory's positions, velocity actuators (the base) get the
// trajectory's velocity plus position feedback, the robot's joints get gravity compensation,
// and tracking error is monitored every step. The controller owns no MuJoCo state: it acts
// on the world's model and data through a Physics handle.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/motion_status.h"
#include "planner/robot_model.h"
#include "planner/trajectory.h"

namespace autoexp::planner {

/// The simulation the controller drives. `step` advances physics by one timestep (the world
/// may hook rendering, recording or perception into it); empty = mj_step(model, data).
struct Physics {
  Physics() = default;
  Physics(mjModel* m, mjData* d, std::function<void()> step_function = {})
      : model(m), data(d), step(std::move(step_function)) {}

  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::function<void()> step;
  /// Optional: the world's own grasp fixation (e.g. scenario::World::attach with force), so
  /// that its bookkeeping (attached(), sleeping objects) knows what a hand holds. Called after
  /// the fingers were seen touching `body`; returns false when the world does not manage that
  /// body (containers), and the embodiment then welds by itself.
  std::function<bool(int arm, const std::string& body)> attach;
  /// Optional counterpart of `attach` (e.g. World::detach); no-op when the arm holds nothing.
  std::function<void(int arm)> detach;
};

/// Tracking limits of one execution.
struct TrackingOptions {
  double max_error_angular = 0.25;  ///< rad a hinge may lag its reference before failing
  double max_error_linear = 0.12;   ///< m a slide may lag its reference before failing
  double settle_angular = 0.01;     ///< rad at the end
  double settle_linear = 0.01;      ///< m at the end
  double settle_speed = 0.05;       ///< rad/s or m/s at the end
  double settle_time = 2.0;         ///< s of simulated time allowed for settling
};

/// Returns a reason to stop the motion now (e.g. "object slipped"), or nothing.
using Monitor = std::function<std::optional<std::string>()>;

/// Outcome of an execution.
struct ExecutionResult {
  MotionStatus status = MotionStatus::kSuccess;
  bool aborted = false;    ///< a monitor stopped the motion (detail says why)
  double duration = 0.0;   ///< s of simulated time
  double max_error = 0.0;  ///< largest tracking error seen (rad or m)
  std::string detail;
};

/// Drives the robot in physics.
class Controller {
 public:
  /// Resolves `config` against physics.model and makes every actuator hold its joint's
  /// current position.
  Controller(Physics physics, const RobotConfig& config);

  const RobotModel& robot() const { return robot_; }
  mjModel* model() { return physics_.model; }
  const Physics& physics() const { return physics_; }
  mjData* data() { return physics_.data; }
  /// Simulated time, s.
  double time() const { return physics_.data->time; }

  /// One timestep: gravity compensation, base feedback, then physics.step.
  void step();
  /// Steps for `seconds` of simulated time holding the current targets; stops early when the
  /// monitor fires (returns its reason).
  std::optional<std::string> wait(double seconds, const Monitor& monitor = {});

  /// Follows `trajectory` with `joints` (same order as the trajectory's coordinates).
  ExecutionResult follow(const std::vector<JointRef>& joints, const Trajectory& trajectory,
                         const TrackingOptions& options = {}, const Monitor& monitor = {});
  /// Arm `arm`'s joints follow a joint trajectory.
  ExecutionResult follow_arm(int arm, const Trajectory& trajectory,
                             const TrackingOptions& options = {}, const Monitor& monitor = {});
  /// Base (x, y, yaw) follows a planar trajectory.
  ExecutionResult follow_base(const Trajectory& trajectory, const TrackingOptions& options = {},
                              const Monitor& monitor = {});

  /// Sets every finger's position target (m; 0 = closed).
  void set_gripper(int arm, double opening);
  /// Steps until the fingers stop moving (or `timeout` s); returns the finger positions.
  Eigen::VectorXd wait_gripper(int arm, double timeout = 1.0);
  /// Sets the torso/head position target of a joint with a position actuator.
  void set_target(const JointRef& joint, double value);
  /// Current base hold target.
  BasePose base_target() const {
    return BasePose{base_target_[0], base_target_[1], base_target_[2]};
  }
  /// Makes the base hold `pose` from now on.
  void hold_base(const BasePose& pose);

 private:
  enum class Drive { kPosition, kVelocity, kNone };
  Drive drive_of(const JointRef& joint) const;
  int base_index(const JointRef& joint) const;

  Physics physics_;
  RobotModel robot_;
  double base_target_[3] = {0, 0, 0};
  double base_feedforward_[3] = {0, 0, 0};
};

}  // namespace autoexp::planner
