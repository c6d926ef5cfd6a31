// Internal to arena: each joint's drive (the servo motor behind its gearbox)
// as one constraint row per dof of a btMultiBody, solved exactly inside
// Bullet's sequential-impulse iterations.
//
// A drive acts on its joint's speed v over a step dt with the impulse
//   lambda(v) = I_a (v0 - v) - dt b v            (the gearbox: rotor inertia, damping)
//             + dt tau_m sign(v* - v)            (the motor, towards its target v*)
//             - dt tau_f sign(v)                 (Coulomb friction)
// with each sign set-valued at 0: the motor holds v = v* with any torque
// within its limit tau_m, friction holds v = 0 within tau_f. v0 is the
// speed at the start of the step, I_a the armature (rotor inertia x gear
// ratio^2): the rotor's momentum, which a blow must also stop.
//
// Bullet's Featherstone multibody has no armature. Added to a link's inertia
// it would also load every ancestor joint and the floating base (for the
// Nao's 130:1-201:1 leg gears, a multiple of the torso's own rotational
// inertia); the exact model adds I_a to the joint's own diagonal of the
// joint-space mass matrix, as MuJoCo and Drake do, which is what lambda(v)
// does. Split into separate rows (a rigid motor row, a soft armature row, a
// friction row) the sequential-impulse solver converges badly where a light
// link is held by contacts (a planted foot below its ankle): the rows pass
// impulses back and forth, and at 10 iterations an ankle's armature row was
// left carrying 3 N m at rest. One row per joint, projected exactly onto
// lambda(v) at every visit (a monotone piecewise-linear curve), converges as
// the plain motor row does while tracking, and is exact at convergence.
#pragma once

#include <functional>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

namespace naobox::arena {

struct JointDriveParams {
  int dof = -1;                  // the joint's index in the model's configuration
  int link = -1;                 // btMultiBody link index of the joint's child
  double armature_kg_m2 = 0.0;   // rotor inertia x gear ratio^2
  double damping_n_m_s = 0.0;    // viscous, per rad/s
  double friction_n_m = 0.0;     // Coulomb
};

// The impulse lambda (N m s) that solves one drive row: the intersection of
// lambda(v) above with the solver's line v = v_free + w lambda (w: the row's
// inverse effective inertia, v_free: the joint speed without this row).
struct DriveRow {
  double k = 0.0;          // I_a + dt b
  double v_soft = 0.0;     // I_a v0 / k: where the gearbox term vanishes
  double motor = 0.0;      // dt tau_m
  double target = 0.0;     // v*
  double friction = 0.0;   // dt tau_f
  double Solve(double v_free, double w) const;
};

class JointDriveConstraint : public btMultiBodyConstraint {
 public:
  JointDriveConstraint(btMultiBody* body, std::vector<JointDriveParams> joints);

  // For the coming step, indexed by dof: the joint speeds at its start, and
  // each motor's velocity target (rad/s) and torque limit (N m).
  void SetStep(const double* qdot_by_dof, const double* target_rad_s, const double* torque_limit_n_m);
  // After the step (dt_s): each drive's torque on its joint (N m), by dof.
  void AppliedTorques(double dt_s, double* tau_by_dof);
  // The row a solver row stands for (its m_orgDofIndex), for this step.
  const DriveRow& row(int index) const { return rows_[static_cast<size_t>(index)]; }
  // The one non-zero entry of a row's Jacobian (6 + the joint's dof offset
  // in the btMultiBody's velocity vector): the row's speed is that entry.
  int column(int index) const { return columns_[static_cast<size_t>(index)]; }

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  std::vector<JointDriveParams> joints_;
  std::vector<double> v0_, target_, torque_limit_;
  std::vector<DriveRow> rows_;
  std::vector<int> columns_;
};

// Bullet's multibody solver, with the drive rows solved by DriveRow::Solve
// in every iteration (twice, after the joint limits and contacts). The rows
// are inert in the base solver's own sweep.
class DriveSolver : public btMultiBodyConstraintSolver {
 public:
  void AddDrive(const JointDriveConstraint* drive) { drives_.push_back(drive); }
  // Steps in which a blow lands get at least `iterations`: any contact
  // point that `is_blow` accepts and that is at most kFreshContactSteps old,
  // or any step while `impact_open` is set (the arena's hits in impact).
  void SetImpactIterations(int iterations, std::function<bool(const btPersistentManifold&)> is_blow) {
    impact_iterations_ = iterations;
    is_blow_ = std::move(is_blow);
  }
  void SetImpactOpen(bool open) { impact_open_ = open; }
  // The contact points of a blow count as new for this many steps.
  static constexpr int kFreshContactSteps = 2;

 protected:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                             btPersistentManifold** manifoldPtr, int numManifolds,
                                             btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& infoGlobal,
                                             btIDebugDraw* debugDrawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifoldPtr, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& infoGlobal, btIDebugDraw* debugDrawer) override;

 private:
  btScalar SweepDrives();
  void FindDriveRows();
  bool BlowLands(btPersistentManifold** manifolds, int count) const;
  std::vector<const JointDriveConstraint*> drives_;
  // This step's drive rows among the solver's non-contact rows, found once
  // after the setup (the rows do not change during the iterations).
  struct DriveRowRef {
    int solver_row;
    int column;
    const DriveRow* row;
  };
  std::vector<DriveRowRef> drive_rows_;
  int impact_iterations_ = 0;
  std::function<bool(const btPersistentManifold&)> is_blow_;
  bool impact_open_ = false;
};

}  // namespace naobox::arena
