// Tests of planner/arm_chain.h: the chain's forward kinematics equals MuJoCo's.
#include "planner/arm_chain.h"

#include <catch2/catch.hpp>

#include "fixture.h"
#include "learners/random.h"

using namespace autoexp::planner;

TEST_CASE("planner: an arm chain's kinematics equals mj_kinematics bit for bit", "[ik]") {
  testing::Kitchen k;
  k.place_base(0.4, -1.2, 0.7, 0.2);
  const mjModel* m = k.scene.model();
  mjData* d = k.scene.data();
  const RobotModel& robot = k.scene.robot();
  autoexp::Rng rng(7);
  for (int arm = 0; arm < robot.arm_count(); ++arm) {
    const ArmModel& a = robot.arm(arm);
    ArmChain chain(m, a);
    mj_kinematics(m, d);
    chain.set_root(d);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(a.joints.size()));
      for (std::size_t j = 0; j < a.joints.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = rng.uniform(a.joints[j].lower, a.joints[j].upper);
      const Pose fast = chain.forward(q);
      robot.set_arm_positions(d, arm, q);
      mj_kinematics(m, d);
      const Pose full = site_pose(d, a.tcp_site);
      CHECK(fast.matrix() == full.matrix());
      for (std::size_t j = 0; j < a.joints.size(); ++j) {
        const int id = a.joints[j].joint;
        CHECK(chain.axis(j) ==
              Eigen::Vector3d(d->xaxis[3 * id], d->xaxis[3 * id + 1], d->xaxis[3 * id + 2]));
        CHECK(chain.anchor(j) ==
              Eigen::Vector3d(d->xanchor[3 * id], d->xanchor[3 * id + 1], d->xanchor[3 * id + 2]));
      }
    }
  }
}
