// Damped-least-squares IK with seeded restarts.
#include "planner/ik.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>

#include "learners/random.h"

namespace autoexp::planner {

Pose IkSolver::forward(int arm, const Eigen::VectorXd& q) {
  scene_.set_arm(arm, q);
  mj_kinematics(scene_.model(), scene_.data());
  return site_pose(scene_.data(), scene_.robot().arm(arm).tcp_site);
}

bool IkSolver::descend(int arm, const Pose& target, Eigen::VectorXd& q, const IkOptions& options,
                       double& position_error, double& orientation_error) {
  const mjModel* m = scene_.model();
  const ArmModel& a = scene_.robot().arm(arm);
  // The chain hangs on the scene's current torso and base (kinematics of the whole scene
  // once, then the arm's chain alone per iteration).
  ArmChain& chain = chain_of(arm);
  mj_kinematics(m, scene_.data());
  chain.set_root(scene_.data());
  const auto n = static_cast<Eigen::Index>(a.joints.size());
  Eigen::MatrixXd jacobian(6, n);
  const double w = options.orientation_weight;
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    const Pose tcp = chain.forward(q);
    Eigen::Matrix<double, 6, 1> error = pose_error(tcp, target);
    position_error = error.head<3>().norm();
    orientation_error = error.tail<3>().norm();
    if (position_error <= options.position_tolerance &&
        orientation_error <= options.orientation_tolerance)
      return true;
    if (iteration == options.max_iterations) break;
    // Jacobian columns from the joint axes: hinge → [a × (p - anchor); a], slide → [a; 0].
    const Eigen::Vector3d p = tcp.translation();
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const int jid = a.joints[k].joint;
      const Eigen::Vector3d& axis = chain.axis(k);
      if (m->jnt_type[jid] == mjJNT_HINGE) {
        jacobian.block<3, 1>(0, j) = axis.cross(p - chain.anchor(k));
        jacobian.block<3, 1>(3, j) = axis * w;
      } else {
        jacobian.block<3, 1>(0, j) = axis;
        jacobian.block<3, 1>(3, j).setZero();
      }
    }
    error.tail<3>() *= w;
    const double lambda2 = options.damping * options.damping;
    const Eigen::Matrix<double, 6, 6> jjt =
        jacobian * jacobian.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd step = jacobian.transpose() * jjt.ldlt().solve(error);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) step *= options.max_step / largest;
    q = scene_.robot().clamp_to_limits(arm, q + step);
  }
  return false;
}

ArmChain& IkSolver::chain_of(int arm) {
  const auto k = static_cast<std::size_t>(arm);
  if (chains_.size() <= k) chains_.resize(k + 1);
  if (!chains_[k]) chains_[k] = std::make_unique<ArmChain>(scene_.model(), scene_.robot().arm(arm));
  return *chains_[k];
}

IkResult IkSolver::solve_local(int arm, const Pose& tcp_target, const Eigen::VectorXd& start,
                               const IkOptions& options) {
  const Eigen::VectorXd saved = scene_.robot().arm_positions(scene_.data(), arm);
  IkResult result;
  result.attempts = 1;
  Eigen::VectorXd q = scene_.robot().clamp_to_limits(arm, start);
  result.success =
      descend(arm, tcp_target, q, options, result.position_error, result.orientation_error);
  if (result.success)
    result.q = q;
  else
    result.detail = fmt::format("unreachable: {:.4f} m / {:.4f} rad from the target",
                                result.position_error, result.orientation_error);
  scene_.set_arm(arm, saved);
  return result;
}

IkResult IkSolver::solve(int arm, const Pose& tcp_target, const Eigen::VectorXd& seed_q,
                         const IkOptions& options) {
  const RobotModel& robot = scene_.robot();
  const ArmModel& a = robot.arm(arm);
  const Eigen::VectorXd saved = robot.arm_positions(scene_.data(), arm);
  Rng rng(stream_seed(options.seed, "ik"));

  IkResult result;
  result.position_error = 1e9;
  std::string collision_detail;
  const int total = 2 + options.random_restarts;
  for (int attempt = 0; attempt < total; ++attempt) {
    // Seeds: the caller's (or current), the park pose, then uniform samples within limits.
    Eigen::VectorXd q;
    if (attempt == 0)
      q = seed_q.size() > 0 ? seed_q : saved;
    else if (attempt == 1)
      q = a.park;
    else {
      q.resize(static_cast<Eigen::Index>(a.joints.size()));
      for (std::size_t j = 0; j < a.joints.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = rng.uniform(a.joints[j].lower, a.joints[j].upper);
    }
    q = robot.clamp_to_limits(arm, q);
    ++result.attempts;
    double position_error = 0.0;
    double orientation_error = 0.0;
    const bool converged = descend(arm, tcp_target, q, options, position_error, orientation_error);
    if (position_error < result.position_error) {
      result.position_error = position_error;
      result.orientation_error = orientation_error;
    }
    if (!converged) continue;
    if (options.check_collisions) {
      scene_.set_arm(arm, q);
      scene_.forward();
      auto focus = scene_.focus_arm(arm);
      if (scene_.in_collision()) {
        const auto hits = scene_.collisions();
        if (!hits.empty())
          collision_detail =
              fmt::format("in collision: {} touches {}", hits[0].body1, hits[0].body2);
        continue;
      }
    }
    if (options.accept && !options.accept(q)) {
      collision_detail = "rejected: no solution passed the acceptance test";
      continue;
    }
    result.success = true;
    result.q = q;
    result.position_error = position_error;
    result.orientation_error = orientation_error;
    break;
  }
  if (!result.success)
    result.detail = !collision_detail.empty()
                        ? collision_detail
                        : fmt::format("unreachable: best {:.4f} m / {:.4f} rad from the target",
                                      result.position_error, result.orientation_error);
  scene_.set_arm(arm, saved);
  scene_.forward();
  return result;
}

}  // namespace autoexp::planner
