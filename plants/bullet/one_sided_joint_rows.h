#pragma once
// Bullet's joint motor and joint limit, with their constraint rows built on one body.
//
// Bullet (3.24) builds every row of btMultiBodyJointMotor and btMultiBodyJointLimitConstraint as a
// row between body A and body B, where both are the same multibody and one of the two Jacobians is
// all zeros. Each row then pays a second inverse-inertia pass (calcAccelerationDeltasMultiDof) and
// doubles its work in every solver iteration for a term that is exactly zero: for the servoed arm
// (eight joint motors and the jaw's locks) that was the largest single cost of a physics step.
// These subclasses build the same rows on body A alone with the joint's whole Jacobian. The impulses
// and velocities they produce are the same numbers (x + 0 = x): the plant's trajectories, scenes and
// trial outcomes are bit-identical with either (one_sided_joint_rows_test.cc compares them step by
// step; 24 pick trials and a full trial trace were identical too).
//
// Internal to the Bullet plant (includes Bullet headers).

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

namespace tracepick::bullet {

/// btMultiBodyJointMotor (a velocity target with an impulse cap per step) on a revolute or
/// prismatic joint, one-sided. Subclasses may narrow a row's impulse bounds in BoundRow().
class OneSidedJointMotor : public btMultiBodyJointMotor {
 public:
  OneSidedJointMotor(btMultiBody* body, int link) : btMultiBodyJointMotor(body, link, 0.0, 0.0) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 protected:
  /// Called for each new row after it is filled (bounds ±getMaxAppliedImpulse()).
  virtual void BoundRow(btMultiBodySolverConstraint& /*row*/) const {}
};

/// btMultiBodyJointLimitConstraint (unilateral rows at the lower and upper bound, each added only
/// once the joint reaches it), one-sided.
class OneSidedJointLimit final : public btMultiBodyJointLimitConstraint {
 public:
  OneSidedJointLimit(btMultiBody* body, int link, double lower, double upper)
      : btMultiBodyJointLimitConstraint(body, link, lower, upper) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  // Per row, the joint's whole Jacobian (Bullet's A and B parts summed): fixed once finalized.
  btAlignedObjectArray<btScalar> jacobians_[2];
};

}  // namespace tracepick::bullet
