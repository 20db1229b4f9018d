// Forward kinematics of one arm's chain alone — the bodies from the arm's first joint down to
// its TCP site — from the pose of the body it hangs on. IK evaluates the TCP hundreds of times
// per query; mj_kinematics would recompute every body of the kitchen each time. Uses MuJoCo's
// own quaternion and matrix routines in mj_kinematics's order, so the results equal a full
// mj_kinematics bit for bit (tests/planner/arm_chain_test.cpp).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "planner/pose.h"
#include "planner/robot_model.h"

namespace autoexp::planner {

class ArmChain {
 public:
  /// The chain of `arm` in model `m` (which must outlive this).
  ArmChain(const mjModel* m, const ArmModel& arm);

  /// Takes the root's pose and the values of chain joints that are not arm joints from `d`
  /// (its kinematics must be current).
  void set_root(const mjData* d);
  /// TCP pose for arm joint values `q`; also the arm joints' world axes and anchors.
  Pose forward(const Eigen::VectorXd& q);
  const Eigen::Vector3d& axis(std::size_t joint) const { return axes_[joint]; }
  const Eigen::Vector3d& anchor(std::size_t joint) const { return anchors_[joint]; }

 private:
  struct Joint {
    int id = -1;
    int arm_index = -1;        ///< index into the arm's joints, -1 for another joint of the chain
    mjtNum fixed_value = 0.0;  ///< qpos of a non-arm joint (from set_root)
  };
  struct Body {
    int id = -1;
    std::vector<Joint> joints;
  };
  const mjModel* m_;
  int root_ = -1;
  int site_ = -1;
  std::vector<Body> bodies_;  ///< top down
  std::array<mjtNum, 3> root_pos_{};
  std::array<mjtNum, 4> root_quat_{1, 0, 0, 0};
  std::array<mjtNum, 9> root_mat_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<Eigen::Vector3d> axes_;
  std::vector<Eigen::Vector3d> anchors_;
};

}  // namespace autoexp::planner
