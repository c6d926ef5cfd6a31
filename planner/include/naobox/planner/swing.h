// The swing: a strike that carries the most momentum the joint-speed limits
// allow (planner/momentum_bound.h) into the target, and hits through it.
//
// At a contact posture q_c, the limb's momentum along d is g(q_c).qdot, and
// its largest value over |qdot_j| <= v_lim,j is at the box's vertex
// qdot_j = v_lim,j sign(g_j). The swing moves every joint of the limb at its
// own limit in that direction, on the joint-space line through q_c: from a
// wind-up q_w = q_c - T qdot (T: the run-up time; a joint whose limit cuts
// its wind-up short starts closer and runs on past q_c), to q_c + T_through
// qdot, beyond the contact (the servo still drives the limb when it lands).
// The planner predicts where the limb really is on the way: each joint
// accelerates from rest under its URDF effort less gravity, against its own
// inertia and gearbox armature.
// Along that line the joint speeds are all at their limits at once: no
// timing of this path is faster, and the one joint-space direction that
// attains the bound at q_c is the line's own.
//
// The contact posture is a choice (the 5-joint arm has two redundant degrees
// of freedom for a 3-D point): IK from seeded random starts puts the
// striking point on the target's centroid; each solution's swing is swept
// in time against the defender and the attacker's own body, and the one
// whose first touch is the target, with the most momentum predicted there,
// wins. The wind-up is reached from the start at the servo limit and held
// until the limb is still.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner {

struct SwingDef {
  double runup_s = 0.1;        // T: the time at the limit from the wind-up to the contact posture
  double through_s = 0.06;     // the swing goes on past the contact posture this long
  double settle_s = 0.1;       // held still at the wind-up before the swing
  int candidates = 200;         // IK solutions tried (seeded random starts, the start itself first)
  std::uint64_t seed = 1;      // the same seed, the same swing
  double clearance_m = 0.003;   // the swing keeps this far from every link but the target
  double check_step_s = 0.004; // the swing is checked at this resolution in time
  // A posture is scored by the momentum of the joints still driving this
  // long after the predicted touch (each joint's acceleration from rest is
  // modelled, its coupling to the others is not, so the physics lands a
  // little later): a joint that has reached its end by then no longer
  // pushes. 0.03 s measured best over seeds (docs/planner.md, "The swing").
  double drive_margin_s = 0.03;
};

struct PunchRequest;
struct PunchPlan;
struct OpponentGeometry;

// Fills `plan` (its links and target already set by PlanPunch) with a swing
// of request.limb at the target: status kReachedTarget with raw waypoints
// {start, wind-up, first touch}, the swing's end as its follow-through and
// the trajectory (to the wind-up at the servo limit, held, the swing, and
// back), or kIkStuck with a message when no candidate's first touch is
// the target.
void PlanSwing(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
               const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
               const PunchRequest& request, PunchPlan* plan);

}  // namespace naobox::planner
