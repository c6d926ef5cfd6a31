#include "naobox/planner/time_optimal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "naobox/robots/dynamics.h"
#include "naobox/robots/kinematics.h"

namespace naobox::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One linear constraint on (u, x): alpha u + beta x <= gamma.
struct HalfPlane {
  double alpha, beta, gamma;
};

// The path dynamics at one gridpoint: tau = m u + c x + g per joint, and the
// largest x the speed limits allow.
struct PathDynamics {
  Eigen::VectorXd m, c, g;
  double x_speed = kInf;
};

struct Interval {
  double lo = 0.0, hi = -1.0;
  bool empty() const { return hi < lo; }
};

std::vector<HalfPlane> Constraints(const PathDynamics& d, const Eigen::VectorXd& tau_max) {
  std::vector<HalfPlane> out;
  for (Eigen::Index j = 0; j < d.m.size(); ++j) {
    out.push_back({d.m[j], d.c[j], tau_max[j] - d.g[j]});
    out.push_back({-d.m[j], -d.c[j], tau_max[j] + d.g[j]});
  }
  out.push_back({0.0, 1.0, d.x_speed});
  out.push_back({0.0, -1.0, 0.0});
  return out;
}

// The range of x over the polygon {(u, x): every constraint} (bounded by the
// caller's constraints), by its vertices: a 2-variable linear programme with
// a dozen constraints, where enumerating the pairwise intersections is exact
// and cheap. Empty when no vertex is feasible.
Interval RangeOfX(const std::vector<HalfPlane>& constraints) {
  Interval range{kInf, -kInf};
  for (size_t i = 0; i < constraints.size(); ++i) {
    for (size_t k = i + 1; k < constraints.size(); ++k) {
      const HalfPlane& p = constraints[i];
      const HalfPlane& q = constraints[k];
      const double det = p.alpha * q.beta - p.beta * q.alpha;
      if (std::abs(det) < 1e-14) continue;
      const double u = (p.gamma * q.beta - p.beta * q.gamma) / det;
      const double x = (p.alpha * q.gamma - p.gamma * q.alpha) / det;
      bool feasible = true;
      for (const HalfPlane& h : constraints) {
        const double scale = 1.0 + std::abs(h.gamma) + std::abs(h.alpha * u) + std::abs(h.beta * x);
        if (h.alpha * u + h.beta * x > h.gamma + 1e-9 * scale) {
          feasible = false;
          break;
        }
      }
      if (feasible) {
        range.lo = std::min(range.lo, x);
        range.hi = std::max(range.hi, x);
      }
    }
  }
  if (range.lo > range.hi) return {};
  range.lo = std::max(range.lo, 0.0);
  return range;
}

// The u that the constraints allow at a fixed x, as an interval.
Interval RangeOfU(const std::vector<HalfPlane>& constraints, double x) {
  Interval range{-kInf, kInf};
  for (const HalfPlane& h : constraints) {
    const double rhs = h.gamma - h.beta * x;
    if (h.alpha > 0.0) {
      range.hi = std::min(range.hi, rhs / h.alpha);
    } else if (h.alpha < 0.0) {
      range.lo = std::max(range.lo, rhs / h.alpha);
    }
  }
  return range;
}

// One segment's TOPP-RA: x at each of its gridpoints, from x = 0 at s = 0,
// or nothing (with the gridpoint it failed at) when the limits cannot hold
// the path.
struct SegmentProfile {
  std::vector<double> x, u;
  int failed_at = -1;
};

SegmentProfile TimeSegment(const std::vector<PathDynamics>& grid, const Eigen::VectorXd& tau_max,
                           bool end_at_rest) {
  const int n = static_cast<int>(grid.size()) - 1;
  const double ds = 1.0 / n;
  // A bound on |u| so that the last gridpoint's polygon, which no next set
  // bounds, is bounded (far beyond any acceleration the torques allow).
  constexpr double kUMax = 1e9;
  SegmentProfile out;
  std::vector<Interval> controllable(static_cast<size_t>(n + 1));
  {
    std::vector<HalfPlane> h = Constraints(grid.back(), tau_max);
    h.push_back({1.0, 0.0, kUMax});
    h.push_back({-1.0, 0.0, kUMax});
    if (end_at_rest) h.push_back({0.0, 1.0, 0.0});
    controllable.back() = RangeOfX(h);
    if (controllable.back().empty()) {
      out.failed_at = n;
      return out;
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    const Interval& next = controllable[static_cast<size_t>(i + 1)];
    std::vector<HalfPlane> h = Constraints(grid[static_cast<size_t>(i)], tau_max);
    h.push_back({2.0 * ds, 1.0, next.hi});     // x + 2 ds u <= next.hi
    h.push_back({-2.0 * ds, -1.0, -next.lo});  // x + 2 ds u >= next.lo
    controllable[static_cast<size_t>(i)] = RangeOfX(h);
    if (controllable[static_cast<size_t>(i)].empty()) {
      out.failed_at = i;
      return out;
    }
  }
  if (controllable.front().lo > 1e-12) {
    out.failed_at = 0;  // the start at rest cannot reach the end
    return out;
  }
  out.x.assign(static_cast<size_t>(n + 1), 0.0);
  out.u.assign(static_cast<size_t>(n + 1), 0.0);
  for (int i = 0; i < n; ++i) {
    const double x = out.x[static_cast<size_t>(i)];
    const Interval& next = controllable[static_cast<size_t>(i + 1)];
    Interval u = RangeOfU(Constraints(grid[static_cast<size_t>(i)], tau_max), x);
    u.lo = std::max(u.lo, (next.lo - x) / (2.0 * ds));
    u.hi = std::min(u.hi, (next.hi - x) / (2.0 * ds));
    // The controllable sets guarantee a feasible u; rounding can leave the
    // interval a hair empty, where its upper end is the one to keep.
    const double chosen = u.hi;
    out.u[static_cast<size_t>(i)] = chosen;
    out.x[static_cast<size_t>(i + 1)] = std::max(0.0, x + 2.0 * ds * chosen);
  }
  return out;
}

}  // namespace

Eigen::VectorXd AvailableTorque(const robots::RobotModel& model, robots::LimbId limb_id,
                                const Eigen::VectorXd& torque_limit_n_m,
                                const Eigen::VectorXd& speed_limit_rad_s) {
  const robots::Limb& limb = model.limb(limb_id);
  Eigen::VectorXd out(static_cast<Eigen::Index>(limb.dofs.size()));
  for (size_t k = 0; k < limb.dofs.size(); ++k) {
    const int dof = limb.dofs[k];
    const robots::Joint& joint = model.dof_joint(dof);
    const double motor = torque_limit_n_m.size() == model.num_dofs() ? torque_limit_n_m[dof] : joint.effort_n_m;
    const double speed = speed_limit_rad_s.size() == model.num_dofs() ? speed_limit_rad_s[dof] : joint.velocity_rad_s;
    out[static_cast<Eigen::Index>(k)] = motor - joint.friction_n_m - joint.damping_n_m_s * speed;
  }
  return out;
}

TimeOptimalTiming TimeOptimalSamples(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                                     const Eigen::VectorXd& q_rest, robots::LimbId limb_id,
                                     const std::vector<Eigen::VectorXd>& waypoints,
                                     const TimeOptimalDef& def) {
  TimeOptimalTiming out;
  const robots::Limb& limb = model.limb(limb_id);
  const auto n = static_cast<Eigen::Index>(limb.dofs.size());
  auto fail = [&](const std::string& why) {
    out.ok = false;
    out.message = "time-optimal timing: " + why;
    out.samples.clear();
    return out;
  };
  if (waypoints.size() < 2) return fail("needs at least two waypoints");
  if (def.speed_limit_rad_s.size() != n || def.torque_limit_n_m.size() != n) {
    return fail("needs one speed and one torque limit per limb dof");
  }
  if (!(def.speed_limit_rad_s.array() > 0.0).all() || !(def.torque_limit_n_m.array() > 0.0).all()) {
    return fail("every speed and torque limit must be positive (the torque left after friction and damping)");
  }
  if (!(def.tick_s > 0.0) || def.grid_per_segment < 2) return fail("needs a positive tick and at least 2 gridpoints");

  Eigen::VectorXd q = q_rest;
  robots::Kinematics kin;
  robots::ForwardKinematics(model, X_WB, q, &kin);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);

  // Each segment's profile: s' and u at its gridpoints, and the times.
  struct TimedSegment {
    Eigen::VectorXd a, dq;
    std::vector<double> speed, u, t;  // per gridpoint; t from the segment's start
  };
  std::vector<TimedSegment> segments;
  const int grid = def.grid_per_segment;
  const double ds = 1.0 / grid;
  for (size_t seg = 0; seg + 1 < waypoints.size(); ++seg) {
    const Eigen::VectorXd& a = waypoints[seg];
    const Eigen::VectorXd dq = waypoints[seg + 1] - a;
    const bool last = seg + 2 == waypoints.size();
    if (dq.cwiseAbs().maxCoeff() < 1e-12) continue;  // a repeated waypoint: nothing to time
    double x_speed = kInf;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (dq[j] != 0.0) x_speed = std::min(x_speed, std::pow(def.speed_limit_rad_s[j] / std::abs(dq[j]), 2));
    }
    std::vector<PathDynamics> dyn(static_cast<size_t>(grid + 1));
    for (int i = 0; i <= grid; ++i) {
      const Eigen::VectorXd q_limb = a + dq * (static_cast<double>(i) / grid);
      for (Eigen::Index j = 0; j < n; ++j) q[limb.dofs[static_cast<size_t>(j)]] = q_limb[j];
      robots::ForwardKinematicsOfLinks(model, q, limb.links, &kin);
      PathDynamics& d = dyn[static_cast<size_t>(i)];
      d.g = robots::LimbInverseDynamics(model, kin, limb, zero, zero);
      d.m = robots::LimbInverseDynamics(model, kin, limb, zero, dq) - d.g;
      d.c = robots::LimbInverseDynamics(model, kin, limb, dq, zero) - d.g;
      d.x_speed = x_speed;
    }
    const SegmentProfile profile = TimeSegment(dyn, def.torque_limit_n_m, !last || def.end_at_rest);
    if (profile.failed_at >= 0) {
      std::ostringstream why;
      why << "the torque limits cannot move the limb along segment " << seg + 1 << " of "
          << waypoints.size() - 1 << " (at " << 100.0 * profile.failed_at / grid
          << "% of it): holding it there against gravity needs more than the drives have";
      return fail(why.str());
    }
    TimedSegment timed{a, dq, {}, profile.u, {0.0}};
    for (int i = 0; i <= grid; ++i) {
      const size_t k = static_cast<size_t>(i);
      timed.speed.push_back(std::sqrt(profile.x[k]));
      if (i < grid) {
        const Eigen::VectorXd tau = dyn[k].m * profile.u[k] + dyn[k].c * profile.x[k] + dyn[k].g;
        out.peak_torque_fraction = std::max(
            out.peak_torque_fraction, (tau.cwiseAbs().array() / def.torque_limit_n_m.array()).maxCoeff());
      }
      if (i > 0) {
        const double v0 = timed.speed[k - 1], v1 = timed.speed[k];
        if (!(v0 + v1 > 0.0)) return fail("the path stops inside segment " + std::to_string(seg + 1));
        timed.t.push_back(timed.t.back() + 2.0 * ds / (v0 + v1));
      }
    }
    if (last) out.end_velocity_rad_s = dq * timed.speed.back();
    segments.push_back(std::move(timed));
  }
  if (segments.empty()) return fail("the waypoints do not move");

  // Samples at ticks: within a grid interval u is constant, so s = s_i +
  // s'_i tau + u tau^2 / 2.
  for (const TimedSegment& seg : segments) out.duration_s += seg.t.back();
  out.samples.push_back(waypoints.front());
  double t_segment_start = 0.0;
  size_t seg_index = 0;
  for (int tick = 1;; ++tick) {
    const double t = tick * def.tick_s;
    if (t >= out.duration_s) {
      out.samples.push_back(waypoints.back());
      break;
    }
    while (t - t_segment_start > segments[seg_index].t.back()) {
      t_segment_start += segments[seg_index].t.back();
      ++seg_index;
    }
    const TimedSegment& seg = segments[seg_index];
    const double local = t - t_segment_start;
    const auto it = std::upper_bound(seg.t.begin(), seg.t.end(), local);
    const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - seg.t.begin()) - 1));
    const double tau = local - seg.t[i];
    const double s = std::clamp(i * ds + seg.speed[i] * tau + 0.5 * seg.u[i] * tau * tau, 0.0, 1.0);
    out.samples.push_back(seg.a + seg.dq * s);
  }
  out.ok = true;
  return out;
}

}  // namespace naobox::planner
