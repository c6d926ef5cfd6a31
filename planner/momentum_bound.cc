#include "naobox/planner/momentum_bound.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace naobox::planner {
namespace {

Eigen::Vector3d UnitDirection(const Eigen::Vector3d& d) {
  const double n = d.norm();
  if (!std::isfinite(n) || n == 0.0) throw std::invalid_argument("momentum bound: the direction must be non-zero and finite");
  return d / n;
}

// Uniform in [0, 1) from the generator's top 53 bits: the same on every
// standard library, so that a seed names one search everywhere.
double Uniform(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

struct Evaluation {
  bool ahead = false;
  double bound = 0.0;
  Eigen::Vector3d p_tip_B = Eigen::Vector3d::Zero();
};

Evaluation Evaluate(const robots::RobotModel& model, const robots::Limb& limb, const Eigen::Vector3d& d,
                    const Eigen::VectorXd& limits, const Eigen::VectorXd& q) {
  const robots::Kinematics kin = robots::ForwardKinematics(model, q);
  Evaluation e;
  e.p_tip_B = kin.X_WL[static_cast<size_t>(limb.tip_link)].translation();
  const Eigen::Vector3d p_first = kin.p_WJ[static_cast<size_t>(limb.dofs.front())];
  e.ahead = (e.p_tip_B - p_first).dot(d) > 0.0;
  if (e.ahead) e.bound = LimbMomentumBound(model, kin, limb.id, d, limits).bound_kg_m_s;
  return e;
}

}  // namespace

MomentumBound LimbMomentumBound(const robots::RobotModel& model, const robots::Kinematics& kin, robots::LimbId limb_id,
                                const Eigen::Vector3d& d_W, const Eigen::VectorXd& speed_limit_rad_s) {
  const Eigen::Vector3d d = UnitDirection(d_W);
  if (speed_limit_rad_s.size() != model.num_dofs()) {
    throw std::invalid_argument("momentum bound: one speed limit per dof expected");
  }
  const robots::Limb& limb = model.limb(limb_id);
  MomentumBound out;
  out.g = Eigen::VectorXd::Zero(model.num_dofs());
  out.qdot = Eigen::VectorXd::Zero(model.num_dofs());
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(model.num_dofs());
  for (int j : limb.dofs) {
    // Column j of G: the limb's momentum for a unit speed of joint j alone.
    unit[j] = 1.0;
    out.g[j] = d.dot(robots::LinearMomentum(model, kin, limb.links, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), unit));
    unit[j] = 0.0;
    out.qdot[j] = out.g[j] >= 0.0 ? speed_limit_rad_s[j] : -speed_limit_rad_s[j];
    out.bound_kg_m_s += speed_limit_rad_s[j] * std::abs(out.g[j]);
  }
  return out;
}

BoundSearchResult MaximizeLimbMomentumBound(const robots::RobotModel& model, robots::LimbId limb_id,
                                            const Eigen::Vector3d& d_B, const Eigen::VectorXd& speed_limit_rad_s,
                                            const Eigen::VectorXd& q_rest, const BoundSearchOptions& options) {
  const Eigen::Vector3d d = UnitDirection(d_B);
  if (q_rest.size() != model.num_dofs()) throw std::invalid_argument("momentum bound: q_rest must have one angle per dof");
  const robots::Limb& limb = model.limb(limb_id);
  BoundSearchResult best;
  auto consider = [&](const Eigen::VectorXd& q) {
    const Evaluation e = Evaluate(model, limb, d, speed_limit_rad_s, q);
    ++best.evaluated;
    if (!e.ahead || (best.found && e.bound <= best.bound_kg_m_s)) return false;
    best = {true, e.bound, q, e.p_tip_B, best.evaluated};
    return true;
  };
  std::mt19937_64 generator(options.seed);
  Eigen::VectorXd q = q_rest;
  for (int s = 0; s < options.samples; ++s) {
    for (int j : limb.dofs) {
      const robots::Joint& joint = model.dof_joint(j);
      q[j] = joint.lower_rad + Uniform(generator) * (joint.upper_rad - joint.lower_rad);
    }
    consider(q);
  }
  if (!best.found) return best;
  // Coordinate search: each joint a step either way, the step halved when none helps.
  for (double step = 0.1; step >= options.min_step_rad; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (int j : limb.dofs) {
        const robots::Joint& joint = model.dof_joint(j);
        for (double sign : {1.0, -1.0}) {
          Eigen::VectorXd trial = best.q;
          trial[j] = std::clamp(trial[j] + sign * step, joint.lower_rad, joint.upper_rad);
          if (trial[j] != best.q[j] && consider(trial)) improved = true;
        }
      }
    }
  }
  return best;
}

}  // namespace naobox::planner
