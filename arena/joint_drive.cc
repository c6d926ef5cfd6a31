#include "joint_drive.h"

#include <algorithm>
#include <cmath>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace naobox::arena {
namespace {

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Sweeps over the drive rows per solver iteration (see solveSingleIteration).
constexpr int kDriveSweeps = 2;

}  // namespace

double DriveRow::Solve(double v_free, double w) const {
  // g(v) = lambda(v) - (v - v_free) / w falls strictly with v, with jumps
  // down at v* (by 2 motor) and at 0 (by 2 friction): its root lies in one of
  // the open intervals between the breakpoints, or on a breakpoint.
  const double b0 = std::min(target, 0.0), b1 = std::max(target, 0.0);
  // lambda(v) for v inside an interval, where both signs are fixed.
  auto lambda_at = [&](double v, double s_motor, double s_friction) {
    return k * (v_soft - v) + motor * s_motor - friction * s_friction;
  };
  // The signs just left (side -1) or right (+1) of v.
  auto motor_sign = [&](double v, double side) { return v == target ? -side : Sign(target - v); };
  auto friction_sign = [&](double v, double side) { return v == 0.0 ? side : Sign(v); };
  const double slope = k + 1.0 / w;
  const double lo[3] = {-INFINITY, b0, b1};
  const double hi[3] = {b0, b1, INFINITY};
  for (int i = 0; i < 3; ++i) {
    if (!(lo[i] < hi[i])) continue;
    const double mid = std::isinf(lo[i]) ? hi[i] - 1.0 : (std::isinf(hi[i]) ? lo[i] + 1.0 : 0.5 * (lo[i] + hi[i]));
    const double s_m = Sign(target - mid), s_f = Sign(mid);
    const double v = (k * v_soft + motor * s_m - friction * s_f + v_free / w) / slope;
    if (v > lo[i] && v < hi[i]) return lambda_at(v, s_m, s_f);
  }
  // On a breakpoint: the line meets the curve's vertical segment there.
  for (double b : {b0, b1}) {
    const double on_line = (b - v_free) / w;
    const double left = lambda_at(b, motor_sign(b, -1.0), friction_sign(b, -1.0));
    const double right = lambda_at(b, motor_sign(b, +1.0), friction_sign(b, +1.0));
    if (left >= on_line && right <= on_line) return on_line;
  }
  return 0.0;  // not reached for w > 0
}

JointDriveConstraint::JointDriveConstraint(btMultiBody* body, std::vector<JointDriveParams> joints)
    : btMultiBodyConstraint(body, nullptr, -1, -1, static_cast<int>(joints.size()),
                            /*isUnilateral=*/false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      joints_(std::move(joints)),
      v0_(joints_.size(), 0.0),
      target_(joints_.size(), 0.0),
      torque_limit_(joints_.size(), 0.0),
      rows_(joints_.size()) {
  m_maxAppliedImpulse = SIMD_INFINITY;
}

void JointDriveConstraint::SetStep(const double* qdot_by_dof, const double* target_rad_s,
                                   const double* torque_limit_n_m) {
  for (size_t i = 0; i < joints_.size(); ++i) {
    const int d = joints_[i].dof;
    v0_[i] = qdot_by_dof[d];
    target_[i] = target_rad_s[d];
    torque_limit_[i] = torque_limit_n_m[d];
  }
}

void JointDriveConstraint::AppliedTorques(double dt_s, double* tau_by_dof) {
  for (size_t i = 0; i < joints_.size(); ++i) {
    tau_by_dof[joints_[i].dof] = getAppliedImpulse(static_cast<int>(i)) / dt_s;
  }
}

void JointDriveConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  columns_.assign(joints_.size(), 0);
  for (int row = 0; row < getNumRows(); ++row) {
    btScalar* jac = jacobianA(row);
    std::fill(jac, jac + m_jacSizeA, btScalar(0));
    columns_[static_cast<size_t>(row)] = 6 + m_bodyA->getLink(joints_[static_cast<size_t>(row)].link).m_dofOffset;
    jac[columns_[static_cast<size_t>(row)]] = 1;
  }
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointDriveConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* base = m_bodyA->getBaseCollider();
  if (base != nullptr) return base->getIslandTag();
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (m_bodyA->getLink(i).m_collider != nullptr) return m_bodyA->getLink(i).m_collider->getIslandTag();
  }
  return -1;
}

int JointDriveConstraint::getIslandIdB() const { return getIslandIdA(); }

void JointDriveConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const double dt = info.m_timeStep;
  const btVector3 zero(0, 0, 0);
  for (int row = 0; row < getNumRows(); ++row) {
    const size_t i = static_cast<size_t>(row);
    const JointDriveParams& j = joints_[i];
    DriveRow& r = rows_[i];
    r.k = j.armature_kg_m2 + dt * j.damping_n_m_s;
    r.v_soft = r.k > 0.0 ? j.armature_kg_m2 * v0_[i] / r.k : 0.0;
    r.motor = dt * torque_limit_[i];
    r.target = target_[i];
    r.friction = dt * j.friction_n_m;

    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_orgConstraint = this;
    c.m_orgDofIndex = row;
    c.m_solverBodyIdA = data.m_fixedBodyId;
    c.m_solverBodyIdB = data.m_fixedBodyId;
    c.m_contactNormal1.setZero();
    c.m_contactNormal2.setZero();
    c.m_relpos1CrossNormal.setZero();
    c.m_relpos2CrossNormal.setZero();
    c.m_angularComponentA.setZero();
    c.m_angularComponentB.setZero();
    // Fills the Jacobian, the tree's response to a unit impulse (its inverse
    // effective inertia in m_jacDiagABInv's reciprocal) and the joint speed
    // after this step's applied forces and gravity.
    const double v_pred = fillMultiBodyConstraint(c, data, jacobianA(row), nullptr, zero, zero, zero,
                                                  zero, 0, info, 0, 0);
    // Inert in the base solver's sweep (its bounds pin the impulse, which
    // DriveSolver moves); the predicted speed is kept in m_rhs for it.
    c.m_rhs = v_pred;
    c.m_rhsPenetration = 0;
    c.m_cfm = 0;
    c.m_appliedImpulse = 0;
    c.m_lowerLimit = 0;
    c.m_upperLimit = 0;
  }
}

btScalar DriveSolver::SweepDrives() {
  btScalar residual = 0;
  for (const DriveRowRef& ref : drive_rows_) {
    btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[ref.solver_row];
    if (!(c.m_jacDiagABInv > 0)) continue;
    const int ndof = c.m_multiBodyA->getNumDofs() + 6;
    // The joint's speed now: predicted, plus what every row applied so far
    // (the Jacobian is a unit vector, so its product is one entry).
    const double v = c.m_rhs + m_data.m_deltaVelocities[c.m_deltaVelAindex + ref.column];
    const double w = 1.0 / c.m_jacDiagABInv;
    const double lambda = c.m_appliedImpulse;
    const double solved = ref.row->Solve(v - w * lambda, w);
    const double delta = solved - lambda;
    c.m_appliedImpulse = solved;
    c.m_lowerLimit = solved;
    c.m_upperLimit = solved;
    if (delta != 0.0) {
      applyDeltaVee(&m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex], delta, c.m_deltaVelAindex, ndof);
      // The base solver also moves the bodies' velocities as it goes.
      c.m_multiBodyA->applyDeltaVeeMultiDof2(&m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex], delta);
    }
    residual = std::max(residual, btScalar(w * delta * w * delta));
  }
  return residual;
}

void DriveSolver::FindDriveRows() {
  drive_rows_.clear();
  const int rows = m_multiBodyNonContactConstraints.size();
  for (int j = 0; j < rows; ++j) {
    const btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[j];
    // The rows of other constraints (a joint-limit row, say) are the base
    // solver's: ours are found by address, before any cast.
    if (c.m_orgConstraint == nullptr) continue;
    const auto found = std::find_if(drives_.begin(), drives_.end(), [&](const JointDriveConstraint* d) {
      return static_cast<const btMultiBodyConstraint*>(d) == c.m_orgConstraint;
    });
    if (found == drives_.end()) continue;
    drive_rows_.push_back({j, (*found)->column(c.m_orgDofIndex), &(*found)->row(c.m_orgDofIndex)});
  }
}

bool DriveSolver::BlowLands(btPersistentManifold** manifolds, int count) const {
  if (impact_open_) return true;
  if (!is_blow_) return false;
  for (int m = 0; m < count; ++m) {
    const btPersistentManifold& manifold = *manifolds[m];
    bool fresh = false;
    for (int i = 0; i < manifold.getNumContacts() && !fresh; ++i) {
      fresh = manifold.getContactPoint(i).getLifeTime() <= kFreshContactSteps;
    }
    if (fresh && is_blow_(manifold)) return true;
  }
  return false;
}

btScalar DriveSolver::solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                                        btPersistentManifold** manifoldPtr, int numManifolds,
                                                        btTypedConstraint** constraints, int numConstraints,
                                                        const btContactSolverInfo& infoGlobal,
                                                        btIDebugDraw* debugDrawer) {
  FindDriveRows();
  btContactSolverInfo info = infoGlobal;
  if (impact_iterations_ > info.m_numIterations && BlowLands(manifoldPtr, numManifolds)) {
    info.m_numIterations = impact_iterations_;
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
      bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints, info, debugDrawer);
}

btScalar DriveSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                           btPersistentManifold** manifoldPtr, int numManifolds,
                                           btTypedConstraint** constraints, int numConstraints,
                                           const btContactSolverInfo& infoGlobal,
                                           btIDebugDraw* debugDrawer) {
  // Contacts and limits first, then the drives, twice. Solved the other way
  // round, a planted foot (light, below a heavily geared ankle) makes the
  // iterations converge so slowly that a weight shift at 10 iterations
  // tipped the robot over; with one sweep of the drives a kick's stance leg
  // still moved its foot 15% faster at 10 iterations than at 50; with two it
  // is within 1% (the drives' rows cost a fraction of the contacts').
  btScalar residual = btMultiBodyConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints,
      infoGlobal, debugDrawer);
  for (int sweep = 0; sweep < kDriveSweeps; ++sweep) residual = std::max(residual, SweepDrives());
  return residual;
}

}  // namespace naobox::arena
