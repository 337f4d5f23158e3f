#include "tracepick/plants/bullet/one_sided_joint_rows.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include "tracepick/plants/bullet/multibody_builder.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::bullet {
namespace {

// Bullet's motor with its row's bounds narrowed after the fact (how the plant's jaw drive was built
// before it used OneSidedJointMotor), and the one-sided motor narrowing them the same way.
class BulletBoundedMotor final : public btMultiBodyJointMotor {
 public:
  BulletBoundedMotor(btMultiBody* body, int link, double lower, double upper)
      : btMultiBodyJointMotor(body, link, 0.0, 0.0), lower_(lower), upper_(upper) {}
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const int first = rows.size();
    btMultiBodyJointMotor::createConstraintRows(rows, data, info);
    for (int r = first; r < rows.size(); ++r) {
      rows[r].m_lowerLimit = lower_;
      rows[r].m_upperLimit = upper_;
    }
  }

 private:
  double lower_, upper_;
};

class OneSidedBoundedMotor final : public OneSidedJointMotor {
 public:
  OneSidedBoundedMotor(btMultiBody* body, int link, double lower, double upper)
      : OneSidedJointMotor(body, link), lower_(lower), upper_(upper) {}

 private:
  void BoundRow(btMultiBodySolverConstraint& row) const override {
    row.m_lowerLimit = lower_;
    row.m_upperLimit = upper_;
  }
  double lower_, upper_;
};

// The UR10 with gripper as a free-standing multibody under gravity, a motor on every joint and a
// limit on some, built either from Bullet's classes or from the one-sided ones.
class ArmWorld {
 public:
  explicit ArmWorld(bool one_sided)
      : arm_(BuildMultiBody(motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf")), "ur10")),
        dispatcher_(&collision_config_),
        world_(&dispatcher_, &broadphase_, &solver_, &collision_config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    world_.getSolverInfo().m_numIterations = 10;
    world_.getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    btMultiBody& mb = *arm_.body;
    world_.addMultiBody(&mb);
    // Link colliders (no self collision, nothing else in the world): they give the constraints an island.
    for (int b = 0; b <= mb.getNumLinks(); ++b) {
      if (!arm_.link_shapes[b]) continue;
      auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, b - 1);
      collider->setCollisionShape(arm_.link_shapes[b].get());
      world_.addCollisionObject(collider.get());
      if (b == 0) {
        mb.setBaseCollider(collider.get());
      } else {
        mb.getLink(b - 1).m_collider = collider.get();
      }
      colliders_.push_back(std::move(collider));
    }
    mb.setJointPos(1, -1.2);  // shoulder lift: the arm reaches out, gravity loads it
    mb.setJointPos(2, 1.0);
    for (int i = 0; i < mb.getNumLinks(); ++i) {
      const bool finger = arm_.joints[i].type == motion::JointType::kPrismatic;
      std::unique_ptr<btMultiBodyJointMotor> motor;
      if (finger) {  // asymmetric bounds, as the jaw drive's
        motor = one_sided ? std::unique_ptr<btMultiBodyJointMotor>(std::make_unique<OneSidedBoundedMotor>(&mb, i, -0.02, 0.005))
                          : std::make_unique<BulletBoundedMotor>(&mb, i, -0.02, 0.005);
      } else {
        motor = one_sided ? std::unique_ptr<btMultiBodyJointMotor>(std::make_unique<OneSidedJointMotor>(&mb, i))
                          : std::make_unique<btMultiBodyJointMotor>(&mb, i, 0.0, 0.0);
      }
      motors_.push_back(motor.get());
      world_.addMultiBodyConstraint(motor.get());
      constraints_.push_back(std::move(motor));
      // Tight limits around the start on the shoulder lift (which the weak motor lets sag onto a
      // bound) and on the fingers (driven into their upper bound).
      if (i == 1 || finger) {
        const double q = mb.getJointPos(i);
        const double lower = finger ? 0.0 : q - 0.05, upper = finger ? 0.01 : q + 0.05;
        std::unique_ptr<btMultiBodyJointLimitConstraint> limit;
        if (one_sided) {
          limit = std::make_unique<OneSidedJointLimit>(&mb, i, lower, upper);
        } else {
          limit = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, i, lower, upper);
        }
        limit->setMaxAppliedImpulse(finger ? 0.05 : 1e6);
        limits_.push_back(limit.get());
        world_.addMultiBodyConstraint(limit.get());
        constraints_.push_back(std::move(limit));
      }
    }
  }

  // A P servo on every joint towards a moving target; the shoulder lift's motor too weak for the
  // arm (it sags onto its limit), the others strong; both fingers pushed outwards.
  void Step(int k) {
    btMultiBody& mb = *arm_.body;
    for (int i = 0; i < mb.getNumLinks(); ++i) {
      const bool finger = arm_.joints[i].type == motion::JointType::kPrismatic;
      const double target = finger ? 0.02 : 0.3 * std::sin(0.01 * k + i);
      motors_[i]->setVelocityTarget(std::clamp(20.0 * (target - mb.getJointPos(i)), -1.0, 1.0));
      motors_[i]->setMaxAppliedImpulse(i == 1 ? 0.05 : 0.5);
    }
    world_.stepSimulation(1e-3, 0, 1e-3);
  }

  const btMultiBody& body() const { return *arm_.body; }
  const std::vector<btMultiBodyJointMotor*>& motors() const { return motors_; }
  const std::vector<btMultiBodyJointLimitConstraint*>& limits() const { return limits_; }

 private:
  MultiBodyModel arm_;
  btDefaultCollisionConfiguration collision_config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::vector<btMultiBodyJointMotor*> motors_;
  std::vector<btMultiBodyJointLimitConstraint*> limits_;
};

TEST(OneSidedJointRowsTest, TheArmMovesExactlyAsWithBulletsTwoSidedRows) {
  ArmWorld bullet(false), one_sided(true);
  const int n = bullet.body().getNumLinks();
  ASSERT_EQ(n, 8);
  bool motor_saturated = false, shoulder_stopped = false, finger_stopped = false;
  for (int k = 0; k < 600; ++k) {
    bullet.Step(k);
    one_sided.Step(k);
    for (int i = 0; i < n; ++i) {
      // Exactly equal, not nearly: the one-sided rows leave out terms that are exactly zero.
      ASSERT_EQ(bullet.body().getJointPos(i), one_sided.body().getJointPos(i)) << "joint " << i << " step " << k;
      ASSERT_EQ(bullet.body().getJointVel(i), one_sided.body().getJointVel(i)) << "joint " << i << " step " << k;
      ASSERT_EQ(bullet.motors()[i]->getAppliedImpulse(0), one_sided.motors()[i]->getAppliedImpulse(0)) << "motor " << i;
    }
    for (size_t l = 0; l < bullet.limits().size(); ++l) {
      for (int row = 0; row < 2; ++row) {
        ASSERT_EQ(bullet.limits()[l]->getAppliedImpulse(row), one_sided.limits()[l]->getAppliedImpulse(row)) << "limit " << l;
      }
    }
    motor_saturated |= std::abs(one_sided.motors()[1]->getAppliedImpulse(0)) == 0.05;
    shoulder_stopped |= one_sided.limits()[0]->getAppliedImpulse(0) + one_sided.limits()[0]->getAppliedImpulse(1) > 0.0;
    finger_stopped |= one_sided.limits()[1]->getAppliedImpulse(1) > 0.0;
  }
  // Every kind of row took part: a capped motor, a revolute and a prismatic joint at a bound.
  EXPECT_TRUE(motor_saturated);
  EXPECT_TRUE(shoulder_stopped);
  EXPECT_TRUE(finger_stopped);
  EXPECT_GT(std::abs(one_sided.body().getJointPos(0)), 0.05);  // the servo moved the arm
}

}  // namespace
}  // namespace tracepick::bullet
