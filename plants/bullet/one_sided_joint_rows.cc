#include "tracepick/plants/bullet/one_sided_joint_rows.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace tracepick::bullet {
namespace {

// Fills `row` as a joint-space row on `body` alone: Jacobian `jacobian` (getNumDofs() + 6 entries,
// base first), target velocity `target` along it, impulse bounds [lower, upper]. The same fields
// and arithmetic as Bullet's two-body fill with the zero side left out: the solver skips a row's
// side B when it has neither a multibody nor a solver body. Returns the row's velocity J·v.
double FillRow(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, btMultiBody* body, int link,
               const btScalar* jacobian, double target, double lower, double upper) {
  row.m_multiBodyA = body;
  row.m_multiBodyB = nullptr;
  row.m_linkA = link;
  row.m_linkB = -1;
  row.m_solverBodyIdA = -1;
  row.m_solverBodyIdB = -1;
  row.m_deltaVelBindex = -1;
  row.m_jacBindex = -1;
  const int n = body->getNumDofs() + 6;

  // The body's slot in the solver's velocity-change vector, shared by all its rows.
  row.m_deltaVelAindex = body->getCompanionId();
  if (row.m_deltaVelAindex < 0) {
    row.m_deltaVelAindex = data.m_deltaVelocities.size();
    body->setCompanionId(row.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + n);
  }
  row.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + n);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + n);
  btScalar* jac = &data.m_jacobians[row.m_jacAindex];
  btScalar* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
  for (int i = 0; i < n; ++i) jac[i] = jacobian[i];
  body->calcAccelerationDeltasMultiDof(jac, response, data.scratch_r, data.scratch_v);  // M⁻¹ Jᵀ

  btScalar denominator = 0.0;  // J M⁻¹ Jᵀ
  for (int i = 0; i < n; ++i) denominator += jac[i] * response[i];
  row.m_jacDiagABInv = denominator > SIMD_EPSILON ? btScalar(1.0) / denominator : btScalar(0.0);

  btScalar velocity = 0.0;
  const btScalar* v = body->getVelocityVector();
  for (int i = 0; i < n; ++i) velocity += v[i] * jac[i];

  row.m_friction = 0.0;
  row.m_appliedImpulse = 0.0;
  row.m_appliedPushImpulse = 0.0;
  row.m_rhs = (target - velocity) * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0.0;
  row.m_cfm = 0.0;
  row.m_lowerLimit = lower;
  row.m_upperLimit = upper;
  return velocity;
}

// The joint's axis in world coordinates, signed: the force/torque directions the solver reports
// the row's impulse along (constraint forces, not used by the dynamics).
void SetReportedDirections(btMultiBodySolverConstraint& row, const btMultiBody& body, int link, double sign) {
  const btMultibodyLink& l = body.getLink(link);
  const btQuaternion rotation = l.m_cachedWorldTransform.getRotation();
  if (l.m_jointType == btMultibodyLink::ePrismatic) {
    const btVector3 axis = sign * quatRotate(rotation, l.m_axes[0].m_bottomVec);
    row.m_contactNormal1 = axis;
    row.m_contactNormal2 = -axis;
    row.m_relpos1CrossNormal.setZero();
    row.m_relpos2CrossNormal.setZero();
  } else {
    const btVector3 axis = sign * quatRotate(rotation, l.m_axes[0].m_topVec);
    row.m_contactNormal1.setZero();
    row.m_contactNormal2.setZero();
    row.m_relpos1CrossNormal = axis;
    row.m_relpos2CrossNormal = -axis;
  }
}

}  // namespace

void OneSidedJointMotor::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                              const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_numDofsFinalized != m_jacSizeBoth || m_maxAppliedImpulse == 0.0) return;  // as Bullet: no row
  for (int r = 0; r < getNumRows(); ++r) {
    // The motor's target velocity: Bullet's PD form (velocity gain m_kd, position gain m_kp).
    const btScalar q = m_bodyA->getJointPosMultiDof(m_linkA)[0];
    const btScalar qd = m_bodyA->getJointVelMultiDof(m_linkA)[0];
    const btScalar position_term = m_erp * (m_desiredPosition - q) / info.m_timeStep;
    btScalar target = m_kp * position_term + qd + m_kd * (m_desiredVelocity - qd);
    target = btMin(btMax(target, -m_rhsClamp), m_rhsClamp);

    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    FillRow(row, data, m_bodyA, m_linkA, jacobianA(r), target, -m_maxAppliedImpulse, m_maxAppliedImpulse);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = r;
    SetReportedDirections(row, *m_bodyA, m_linkA, 1.0);
    BoundRow(row);
  }
}

void OneSidedJointLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                              const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar q = m_bodyA->getJointPos(m_linkA);
  setPosition(0, q - m_lowerBound);
  setPosition(1, m_upperBound - q);
  const int n = m_bodyA->getNumDofs() + 6;
  for (int r = 0; r < getNumRows(); ++r) {
    const btScalar penetration = getPosition(r);
    if (penetration > 0) continue;  // not at this bound: no row (as Bullet)
    // Row 0 is +1 on the joint in Bullet's A Jacobian, row 1 is -1 in its B Jacobian: one side here.
    btAlignedObjectArray<btScalar>& jacobian = jacobians_[r];
    if (jacobian.size() != n) {
      jacobian.resize(n);
      for (int i = 0; i < n; ++i) jacobian[i] = jacobianA(r)[i] + jacobianB(r)[i];
    }

    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_orgConstraint = this;
    row.m_orgDofIndex = r;
    const btScalar velocity = FillRow(row, data, m_bodyA, m_linkA, &jacobian[0], 0.0, 0.0, m_maxAppliedImpulse);
    SetReportedDirections(row, *m_bodyA, m_linkA, r == 0 ? 1.0 : -1.0);

    // Push back out of the bound (Baumgarte, erp) and stop the approach; split impulse as Bullet.
    const bool combined = !info.m_splitImpulse || penetration > info.m_splitImpulsePenetrationThreshold;
    const btScalar erp = combined ? info.m_erp : info.m_erp2;
    const btScalar position_impulse = (-penetration * erp / info.m_timeStep) * row.m_jacDiagABInv;
    const btScalar velocity_impulse = -velocity * row.m_jacDiagABInv;
    if (combined) {
      row.m_rhs = position_impulse + velocity_impulse;
      row.m_rhsPenetration = 0.0;
    } else {
      row.m_rhs = velocity_impulse;
      row.m_rhsPenetration = position_impulse;
    }
  }
}

}  // namespace tracepick::bullet
