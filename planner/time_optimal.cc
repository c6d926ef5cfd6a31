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

// One segment's TOPP-RA, backward: the controllable set (the x from which
// the segment's end can be reached within the limits, ending at most at
// x_end_max) at each gridpoint; empty sets mean the limits cannot hold the
// path there (`failed_at`, the gridpoint).
std::vector<Interval> Controllable(const std::vector<PathDynamics>& grid, const Eigen::VectorXd& tau_max,
                                   double x_end_max, int* failed_at) {
  const int n = static_cast<int>(grid.size()) - 1;
  const double ds = 1.0 / n;
  // A bound on |u| so that the last gridpoint's polygon, which no next set
  // bounds, is bounded (far beyond any acceleration the torques allow).
  constexpr double kUMax = 1e9;
  std::vector<Interval> controllable(static_cast<size_t>(n + 1));
  *failed_at = -1;
  std::vector<HalfPlane> h = Constraints(grid.back(), tau_max);
  h.push_back({1.0, 0.0, kUMax});
  h.push_back({-1.0, 0.0, kUMax});
  if (x_end_max < kInf) h.push_back({0.0, 1.0, x_end_max});
  controllable.back() = RangeOfX(h);
  if (controllable.back().empty()) *failed_at = n;
  for (int i = n - 1; i >= 0 && *failed_at < 0; --i) {
    const Interval& next = controllable[static_cast<size_t>(i + 1)];
    h = Constraints(grid[static_cast<size_t>(i)], tau_max);
    h.push_back({2.0 * ds, 1.0, next.hi});     // x + 2 ds u <= next.hi
    h.push_back({-2.0 * ds, -1.0, -next.lo});  // x + 2 ds u >= next.lo
    controllable[static_cast<size_t>(i)] = RangeOfX(h);
    if (controllable[static_cast<size_t>(i)].empty()) *failed_at = i;
  }
  return controllable;
}

// ... and forward from x_start (inside the first controllable set): the
// largest feasible u at each gridpoint.
struct SegmentProfile {
  std::vector<double> x, u;
};

SegmentProfile Forward(const std::vector<PathDynamics>& grid, const Eigen::VectorXd& tau_max,
                       const std::vector<Interval>& controllable, double x_start) {
  const int n = static_cast<int>(grid.size()) - 1;
  const double ds = 1.0 / n;
  SegmentProfile out;
  out.x.assign(static_cast<size_t>(n + 1), 0.0);
  out.u.assign(static_cast<size_t>(n + 1), 0.0);
  out.x[0] = x_start;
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

  // Each segment: its line, its path dynamics at the gridpoints, then its
  // profile (s' and u at the gridpoints) and the times.
  struct TimedSegment {
    Eigen::VectorXd a, dq;
    std::vector<PathDynamics> dyn;
    std::vector<Interval> controllable;
    std::vector<double> speed, u, t;  // per gridpoint; t from the segment's start
  };
  std::vector<TimedSegment> segments;
  const int grid = def.grid_per_segment;
  const double ds = 1.0 / grid;
  for (size_t seg = 0; seg + 1 < waypoints.size(); ++seg) {
    const Eigen::VectorXd& a = waypoints[seg];
    const Eigen::VectorXd dq = waypoints[seg + 1] - a;
    if (dq.cwiseAbs().maxCoeff() < 1e-12) continue;  // a repeated waypoint: nothing to time
    double x_speed = kInf;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (dq[j] != 0.0) x_speed = std::min(x_speed, std::pow(def.speed_limit_rad_s[j] / std::abs(dq[j]), 2));
    }
    TimedSegment timed{a, dq, std::vector<PathDynamics>(static_cast<size_t>(grid + 1)), {}, {}, {}, {0.0}};
    for (int i = 0; i <= grid; ++i) {
      const Eigen::VectorXd q_limb = a + dq * (static_cast<double>(i) / grid);
      for (Eigen::Index j = 0; j < n; ++j) q[limb.dofs[static_cast<size_t>(j)]] = q_limb[j];
      robots::ForwardKinematicsOfLinks(model, q, limb.links, &kin);
      PathDynamics& d = timed.dyn[static_cast<size_t>(i)];
      d.g = robots::LimbInverseDynamics(model, kin, limb, zero, zero);
      d.m = robots::LimbInverseDynamics(model, kin, limb, zero, dq) - d.g;
      d.c = robots::LimbInverseDynamics(model, kin, limb, dq, zero) - d.g;
      d.x_speed = x_speed;
    }
    segments.push_back(std::move(timed));
  }
  if (segments.empty()) return fail("the waypoints do not move");

  // The corners. Segment k + 1 starts at the joint-space speed segment k
  // ended with (s' scaled by |dq_k| / |dq_k+1|); the joint velocities then
  // change direction at once, which the servo spreads over one tick. So the
  // speed at a corner is at most what the drives can turn in one tick: with
  // w the velocity jump per unit s'_k, M w s'_k / tick + g within the torque
  // limits (quasi-static, M with the armature). Stopping at corners: 0.
  const size_t num_segments = segments.size();
  std::vector<double> corner_ratio(num_segments, 1.0), corner_x_max(num_segments, 0.0);
  for (size_t k = 0; k + 1 < num_segments; ++k) {
    const TimedSegment& before = segments[k];
    const TimedSegment& after = segments[k + 1];
    corner_ratio[k] = before.dq.norm() / after.dq.norm();
    if (def.stop_at_corners) continue;
    const Eigen::VectorXd jump = after.dq * corner_ratio[k] - before.dq;
    const Eigen::VectorXd q_corner = before.a + before.dq;
    for (Eigen::Index j = 0; j < n; ++j) q[limb.dofs[static_cast<size_t>(j)]] = q_corner[j];
    robots::ForwardKinematicsOfLinks(model, q, limb.links, &kin);
    const Eigen::VectorXd& g = before.dyn.back().g;
    const Eigen::VectorXd M_jump = robots::LimbInverseDynamics(model, kin, limb, zero, jump) - g;
    double speed = kInf;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double spare = def.torque_limit_n_m[j] - std::abs(g[j]);
      if (M_jump[j] != 0.0) speed = std::min(speed, std::max(0.0, spare) * def.tick_s / std::abs(M_jump[j]));
    }
    corner_x_max[k] = speed * speed;
  }
  // Backward over the segments: each ends where the next can start from.
  for (size_t k = num_segments; k-- > 0;) {
    double x_end_max = def.end_at_rest ? 0.0 : kInf;
    if (k + 1 < num_segments) {
      const double ratio2 = corner_ratio[k] * corner_ratio[k];
      x_end_max = std::min(corner_x_max[k], segments[k + 1].controllable.front().hi / ratio2);
    }
    int failed_at = -1;
    segments[k].controllable = Controllable(segments[k].dyn, def.torque_limit_n_m, x_end_max, &failed_at);
    if (failed_at >= 0) {
      std::ostringstream why;
      why << "the torque limits cannot move the limb along segment " << k + 1 << " of " << num_segments
          << " (at " << 100.0 * failed_at / grid
          << "% of it): holding it there against gravity needs more than the drives have";
      return fail(why.str());
    }
  }
  if (segments.front().controllable.front().lo > 1e-12) return fail("the path cannot start from rest");
  // Forward: each segment from the speed the last one ended with.
  double x_start = 0.0;
  for (size_t k = 0; k < num_segments; ++k) {
    TimedSegment& seg = segments[k];
    const Interval& first = seg.controllable.front();
    const SegmentProfile profile =
        Forward(seg.dyn, def.torque_limit_n_m, seg.controllable, std::clamp(x_start, first.lo, first.hi));
    seg.u = profile.u;
    for (int i = 0; i <= grid; ++i) {
      const size_t at = static_cast<size_t>(i);
      seg.speed.push_back(std::sqrt(profile.x[at]));
      if (i < grid) {
        const PathDynamics& d = seg.dyn[at];
        const Eigen::VectorXd tau = d.m * profile.u[at] + d.c * profile.x[at] + d.g;
        out.peak_torque_fraction = std::max(
            out.peak_torque_fraction, (tau.cwiseAbs().array() / def.torque_limit_n_m.array()).maxCoeff());
      }
      if (i > 0) {
        const double v0 = seg.speed[at - 1], v1 = seg.speed[at];
        if (!(v0 + v1 > 0.0)) return fail("the path stops inside segment " + std::to_string(k + 1));
        seg.t.push_back(seg.t.back() + 2.0 * ds / (v0 + v1));
      }
    }
    if (k + 1 < num_segments) x_start = profile.x.back() * corner_ratio[k] * corner_ratio[k];
    if (k + 1 == num_segments) out.end_velocity_rad_s = seg.dq * seg.speed.back();
  }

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
    while (seg_index + 1 < segments.size() && t - t_segment_start > segments[seg_index].t.back()) {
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
