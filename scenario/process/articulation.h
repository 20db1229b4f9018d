// Opening and closing containers (thesis 4.3.1 c/d, 4.3.2, Figure 4.9, 7.2
// "create-opening-trajectory"): from a joint's type, axis, limits and handle pose, the pose
// of the handle for every opening degree 0..1 is sampled, each TCP pose is checked by IK, the
// base moves along when the arm alone cannot follow (long drawers) or when the opening door
// would hit the robot (revolute doors are evaded), and the whole-body trajectory is executed
// with the hand welded to the handle.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "planner/pose.h"
#include "planner/robot_model.h"
#include "scenario/knowledge/knowledge.h"
#include "scenario/process/embodiment.h"
#include "scenario/process/outcome.h"

namespace autoexp::scenario {

/// What the knowledge base says about one articulated container (until scenario/knowledge
/// provides it, build it with articulation_from_model).
struct ContainerJoint {
  enum class Type { kPrismatic, kRevolute };
  std::string container;  ///< name used in outcomes ("drawer_sink_top", "fridge")
  std::string joint;      ///< MuJoCo joint that opens it (its value gives the degree)
  std::string body;       ///< moving body (drawer, door) the hand holds
  Type type = Type::kPrismatic;
  planner::Pose axis_frame = planner::Pose::Identity();  ///< M: joint frame in the world; z = axis
  planner::Pose handle = planner::Pose::Identity();      ///< H: handle in the joint frame at q = 0
  double lower = 0.0;                                    ///< joint value at degree 0 (m or rad)
  double upper = 0.0;                                    ///< joint value at degree 1
  /// Handle frame → TCP grasp frame (T_H^G); the TCP's x axis is the approach direction.
  planner::Pose grasp = planner::Pose::Identity();
  /// Below this opening degree the door pulls itself shut (cam hinges; 0: it does not).
  double self_closing_degree = 0.0;
};

/// Reads type, axis, limits and the handle pose of `joint` from the model (current state of
/// `d`), with the handle at site `handle_site`; `grasp` as in ContainerJoint.
ContainerJoint articulation_from_model(const mjModel* m, const mjData* d, const std::string& joint,
                                       const std::string& handle_site, const planner::Pose& grasp,
                                       const std::string& container = "");

/// The knowledge base's description of a container (scenario/knowledge furniture.yaml:
/// kind, joint, axis, anchor, range, handle grasp frame in the closed state) as a
/// ContainerJoint; the handle frame is the TCP grasp frame (x = approach, y = closing).
ContainerJoint container_joint(const Container& container);

/// Joint value for an opening degree (0 = lower limit, 1 = upper limit).
double joint_value(const ContainerJoint& c, double degree);
/// Opening degree of a joint value.
double opening_degree(const ContainerJoint& c, double q);
/// World pose of the handle when the joint is at value q.
planner::Pose handle_pose(const ContainerJoint& c, double q);

/// Settings of articulation.
struct ArticulationOptions {
  double step = 0.02;  ///< m of handle travel between trajectory samples
  double degree_tolerance = 0.05;
  double max_base_shift = 3.0;  ///< m the base may move away from its start while articulating
  int base_candidates = 24;     ///< base offsets tried per sample when the arm alone fails
  double standoff = 0.7;        ///< m from the base centre to the handle when re-approaching
  /// When the trajectory cannot be followed to the end but at least this much of it can, the
  /// container is moved that far before the failure is reported (a re-grasp can go on).
  double min_partial_degree = 0.05;
};

/// Opens (or closes, degree 0) a container with arm `arm` to `degree` in [0, 1]:
/// pre-grasp → grasp the handle → enclose → sampled opening trajectory (IK-checked, base
/// following/evading) → release → unhand → park. Outcome failure classes:
/// manipulation-pose-unreachable when some sample has no IK solution even with base motion
/// (the container then stays where it was, or is moved as far as the trajectory could be
/// followed when that is at least min_partial_degree),
/// manipulation-failed when the handle is not enclosed or the degree is not reached,
/// control-failed when the execution does not follow. Closing a self-closing door that the
/// trajectory brought below its self-closing degree succeeds once the door has shut itself.
Outcome articulate(Embodiment& body, int arm, const ContainerJoint& container, double degree,
                   const ArticulationOptions& options = {});

/// articulate(..., 1.0) and articulate(..., 0.0) under the thesis's names.
inline Outcome open_container(Embodiment& body, int arm, const ContainerJoint& c,
                              double degree = 1.0, const ArticulationOptions& options = {}) {
  return articulate(body, arm, c, degree, options);
}
inline Outcome close_container(Embodiment& body, int arm, const ContainerJoint& c,
                               const ArticulationOptions& options = {}) {
  return articulate(body, arm, c, 0.0, options);
}

}  // namespace autoexp::scenario
