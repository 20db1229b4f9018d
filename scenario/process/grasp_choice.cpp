// Knowledge-base grasps as grasp frames, and the choice of a symmetric variant.
#include "scenario/process/grasp_choice.h"

#include <cmath>
#include <limits>

namespace autoexp::scenario {
using planner::Pose;

std::vector<Pose> grasp_frames(const Grasp& g) {
  const Eigen::Vector3d x =
      Eigen::Vector3d(g.approach[0], g.approach[1], g.approach[2]).normalized();
  // The knowledge base checks orthogonality to 1e-3; the frame is made exactly orthonormal.
  const Eigen::Vector3d c(g.closing[0], g.closing[1], g.closing[2]);
  const Eigen::Vector3d y = (c - c.dot(x) * x).normalized();
  Pose base = Pose::Identity();
  base.linear().col(0) = x;
  base.linear().col(1) = y;
  base.linear().col(2) = x.cross(y);
  base.translation() = Eigen::Vector3d(g.position[0], g.position[1], g.position[2]);
  const int variants = g.symmetry <= 0 ? 8 : g.symmetry;
  std::vector<Pose> out;
  for (int k = 0; k < variants; ++k) {
    const Eigen::AngleAxisd turn(2.0 * M_PI * k / variants, Eigen::Vector3d::UnitZ());
    Pose frame = Pose::Identity();
    frame.linear() = turn.toRotationMatrix();
    out.push_back(frame * base);
  }
  return out;
}

Pose choose_grasp_frame(const Grasp& grasp, const Pose& object, const Eigen::Vector3d& from,
                        double tilt) {
  Eigen::Vector3d away = object.translation() - from;
  away.z() = 0.0;
  // Seen from straight above (or below) every variant scores alike: the first is taken.
  if (away.norm() > 1e-9) away.normalize();
  Pose best = Pose::Identity();
  double best_score = -std::numeric_limits<double>::infinity();
  for (const Pose& frame : grasp_frames(grasp)) {
    const Eigen::Vector3d approach = (object * frame).linear().col(0);
    const double score = approach.dot(away);
    if (score > best_score) {
      best_score = score;
      best = frame;
    }
  }
  if (tilt != 0.0) {
    // Tip the approach down about the closing axis, whichever sign points it downwards.
    Pose plus = best;
    plus.linear() =
        best.linear() * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Pose minus = best;
    minus.linear() =
        best.linear() * Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    best =
        (object * plus).linear().col(0).z() <= (object * minus).linear().col(0).z() ? plus : minus;
  }
  return best;
}

}  // namespace autoexp::scenario
