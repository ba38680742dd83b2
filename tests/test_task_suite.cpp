// The generated task suite, the true-scene verdict and the simulator's settling.
#include "execute/task_suite.hpp"
#include "execute/task_verdict.hpp"
#include "model/tableware.hpp"
#include "sim/physics.hpp"

#include <gtest/gtest.h>

using namespace srp;

namespace {

Pose upright_at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

}  // namespace

TEST(Physics, ACanReleasedAboveAPlateOrABoxRestsUprightOnIt) {
  // A flat-bottomed can released a few millimetres above a flat support stands on it; with plain
  // GJK contacts on its 64-sided hull it rocks and falls off (the reason for polyhedral_contacts).
  const Catalog catalog = make_tableware();
  sim::PhysicsOptions physics;
  physics.polyhedral_contacts = true;
  for (const auto& [support, top] : {std::pair<int, double>{2, 0.005}, {7, 0.06}})
    for (double gap : {0.0005, 0.002, 0.005}) {
      const std::vector<sim::PhysicsBody> bodies{{catalog.find(support), upright_at(0, 0, 0), false, false},
                                                 {catalog.find(6), upright_at(0.004, -0.003, top + gap), true, false}};
      const sim::SettleResult r = sim::settle(bodies, physics);
      EXPECT_TRUE(r.at_rest) << "support " << support << ", gap " << gap;
      EXPECT_GT(r.table_from_object[1].linear()(2, 2), 0.999) << "support " << support << ", gap " << gap;
      EXPECT_NEAR(r.table_from_object[1].translation().z(), top, 0.001) << "support " << support << ", gap " << gap;
    }
  // The same on a plate standing in the tray.
  const std::vector<sim::PhysicsBody> bodies{{catalog.find(1), upright_at(0.0, 0.05, 0.0), false, false},
                                       {catalog.find(2), upright_at(0.0102, 0.0460, 0.0065), false, false},
                                       {catalog.find(6), upright_at(0.0071, 0.0449, 0.0164), true, false}};
  const sim::SettleResult r = sim::settle(bodies, physics);
  EXPECT_GT(r.table_from_object[2].linear()(2, 2), 0.999);
  EXPECT_NEAR(r.table_from_object[2].translation().z(), 0.0115, 0.001);
}
