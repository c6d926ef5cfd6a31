#include "naobox/planner/timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace naobox::planner {
namespace {

// Bernstein form of one coordinate of the cubic with end values 0 and 1.
double Cubic(double c1, double c2, double u) {
  const double v = 1.0 - u;
  return 3.0 * v * v * u * c1 + 3.0 * v * u * u * c2 + u * u * u;
}

bool InUnit(double c) { return c >= 0.0 && c <= 1.0; }

// The 50 halvings of [0, 1] that BezierCurve's bisections take on "f(mid) <
// target" (true: the lower end moves up), into [*lo, *hi].
template <typename F>
void PlainBisect(const F& f, double target, double* lo, double* hi) {
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (*lo + *hi);
    (f(mid) < target ? *lo : *hi) = mid;
  }
}

// |Cubic as computed - Cubic exactly| for u, c1, c2 in [0, 1]: the three
// terms are at most 4/9, 4/9 and 1, each off by at most 6 roundings of
// 2^-53 relative, plus two additions: below 1.2e-15; with room.
constexpr double kCubicError = 1e-14;

// The same halvings, the same bits, with f evaluated only where its outcome
// is not already known. f must be monotone up to 2 kCubicError (f(m) <=
// f(m') + 2 kCubicError for m <= m'): a Cubic with c1, c2 in [0, 1] is
// monotone and evaluated within kCubicError; the bisection's u(t) is
// monotone in t, so a BezierCurve's progress is too. Then one evaluation
// below the guess, f(a) < target - 2 kCubicError, settles every mid <= a,
// and one above settles every mid >= b: only the halvings between a and b
// (the last ten or so) evaluate f. A poor guess costs time, never bits.
template <typename F>
void BisectKnowing(const F& f, double target, double guess, double* lo, double* hi) {
  constexpr double kSlack = 2.0 * kCubicError;
  double below = -1.0, above = 2.0;  // mids <= below are true, >= above false
  for (double d : {4e-13, 1e-10, 1e-7}) {
    if (guess - d <= 0.0) break;
    if (f(guess - d) < target - kSlack) {
      below = guess - d;
      break;
    }
  }
  for (double d : {4e-13, 1e-10, 1e-7}) {
    if (guess + d >= 1.0) break;
    if (f(guess + d) >= target + kSlack) {
      above = guess + d;
      break;
    }
  }
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (*lo + *hi);
    const bool lower = mid <= below ? true : mid >= above ? false : f(mid) < target;
    (lower ? *lo : *hi) = mid;
  }
}

// Newton's iterations for Cubic(c1, c2, u) = value from u0, in [0, 1]: a
// guess for BisectKnowing.
double NewtonGuess(double c1, double c2, double value, double u0) {
  double u = u0;
  for (int i = 0; i < 8; ++i) {
    const double v = 1.0 - u;
    const double slope = 3.0 * (v * v * c1 + 2.0 * v * u * (c2 - c1) + u * u * (1.0 - c2));
    if (!(slope > 1e-12)) break;
    const double next = std::clamp(u - (Cubic(c1, c2, u) - value) / slope, 0.0, 1.0);
    if (next == u) break;
    u = next;
  }
  return u;
}

// Largest |b - a| over the joints (0 for empty vectors).
double LargestChange(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
  return largest;
}

// Slack on "more than the limit" so that a move of exactly the limit, summed
// from rounded parts, is not split into an extra tick.
constexpr double kStepSlack = 1e-9;

// Appends b (and linear intermediates when needed) after the last sample.
void AppendLimited(const Eigen::VectorXd& b, const TimingDef& def, std::vector<Eigen::VectorXd>* out) {
  const Eigen::VectorXd a = out->back();
  const int pieces = std::max(1, static_cast<int>(std::ceil(StepFraction(a, b, def) - kStepSlack)));
  for (int k = 1; k <= pieces; ++k) {
    out->push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
}

}  // namespace

double BezierCurve::operator()(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  // The time coordinate is monotone in u: bisection finds u(t) to 1e-12.
  const auto x = [this](double u) { return Cubic(p1.x(), p2.x(), u); };
  double lo = 0.0, hi = 1.0;
  if (InUnit(p1.x()) && InUnit(p2.x())) {
    BisectKnowing(x, t, NewtonGuess(p1.x(), p2.x(), t, t), &lo, &hi);
  } else {
    PlainBisect(x, t, &lo, &hi);
  }
  return Cubic(p1.y(), p2.y(), 0.5 * (lo + hi));
}

std::string_view CurveTypeName(CurveType type) { return type == CurveType::kA ? "A" : "B"; }

const BezierCurve& Curve(CurveType type) { return type == CurveType::kA ? kCurveA : kCurveB; }

double BezierCurve::Inverse(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const auto progress = [this](double t) { return (*this)(t); };
  double lo = 0.0, hi = 1.0;
  if (InUnit(p1.x()) && InUnit(p2.x()) && InUnit(p1.y()) && InUnit(p2.y())) {
    // Progress s is reached where the curve's parameter solves y(u) = s.
    const double u = NewtonGuess(p1.y(), p2.y(), s, s);
    BisectKnowing(progress, s, Cubic(p1.x(), p2.x(), u), &lo, &hi);
  } else {
    PlainBisect(progress, s, &lo, &hi);
  }
  return hi;
}

std::vector<Eigen::VectorXd> TimeSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                         const BezierCurve& curve, const TimingDef& def) {
  std::vector<Eigen::VectorXd> out;
  const double fraction = StepFraction(a, b, def);  // ticks the move takes at the limit
  if (fraction == 0.0) return out;
  const int ticks = std::max(
      1, static_cast<int>(std::ceil(def.bezier_duration_scale * fraction - kStepSlack)));
  const double dt = 1.0 / ticks;          // curve time per tick
  const double ds_max = 1.0 / fraction;   // progress per tick at the limit
  // Each tick advances the curve's time by dt from where the progress is;
  // where that would pass the limit the progress advances linearly at the
  // limit instead (and the curve resumes from there).
  std::vector<double> steps;
  double s = 0.0;
  while (s < 1.0) {
    const double t_next = curve.Inverse(s) + dt;
    const double s_curve = t_next >= 1.0 ? 1.0 : curve(t_next);
    const double next = 1.0 - std::min({s_curve, s + ds_max, 1.0}) < 1e-12 ? 1.0 : std::min(s_curve, s + ds_max);
    steps.push_back(next - s);
    s = next;
  }
  // A run at the limit that reaches the end would finish on a short
  // remainder; it goes first in the run instead, so that the segment ends at
  // the limit (the run is one straight line, only its timing changes).
  auto at_limit = [&](double step) { return step >= ds_max * (1.0 - 1e-9); };
  if (steps.size() >= 2 && !at_limit(steps.back()) && at_limit(steps[steps.size() - 2])) {
    size_t first = steps.size() - 2;
    while (first > 0 && at_limit(steps[first - 1])) --first;
    std::rotate(steps.begin() + static_cast<std::ptrdiff_t>(first), steps.end() - 1, steps.end());
  }
  s = 0.0;
  for (size_t i = 0; i < steps.size(); ++i) {
    s = i + 1 == steps.size() ? 1.0 : s + steps[i];
    out.push_back(a + s * (b - a));
  }
  return out;
}

std::vector<Eigen::VectorXd> BezierSamples(const std::vector<Eigen::VectorXd>& waypoints,
                                           const std::vector<CurveType>& curve_of,
                                           const TimingDef& def) {
  std::vector<Eigen::VectorXd> out;
  if (waypoints.empty()) return out;
  out.push_back(waypoints.front());
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const CurveType type = i < curve_of.size() ? curve_of[i] : CurveType::kB;
    for (Eigen::VectorXd& q : TimeSegment(waypoints[i], waypoints[i + 1], Curve(type), def)) {
      out.push_back(std::move(q));
    }
  }
  return out;
}

std::vector<Eigen::VectorXd> WaypointSamples(const std::vector<Eigen::VectorXd>& waypoints,
                                             const TimingDef& def) {
  std::vector<Eigen::VectorXd> out;
  if (waypoints.empty()) return out;
  out.push_back(waypoints.front());
  for (size_t i = 1; i < waypoints.size(); ++i) AppendLimited(waypoints[i], def, &out);
  return out;
}

double StepFraction(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const TimingDef& def) {
  if (def.joint_max_step_rad.size() == 0) return LargestChange(a, b) / def.max_step_rad;
  double fraction = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    fraction = std::max(fraction, std::abs(b[i] - a[i]) / def.joint_max_step_rad[i]);
  }
  return fraction;
}

double LargestStepFraction(const std::vector<Eigen::VectorXd>& samples, const TimingDef& def) {
  double largest = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) largest = std::max(largest, StepFraction(samples[i - 1], samples[i], def));
  return largest;
}

Eigen::VectorXd StepLimits(const robots::RobotModel& model, double tick_s, double max_step_deg,
                           const Eigen::VectorXd& speed_limit_rad_s, const std::vector<int>& dofs) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(dofs.size()));
  for (size_t i = 0; i < dofs.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = speed_limit_rad_s.size() == model.num_dofs()
                                            ? speed_limit_rad_s[dofs[i]] * tick_s
                                            : max_step_deg * std::numbers::pi / 180.0;
  }
  return out;
}

double LargestStep(const std::vector<Eigen::VectorXd>& samples) {
  double largest = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) {
    largest = std::max(largest, LargestChange(samples[i - 1], samples[i]));
  }
  return largest;
}

}  // namespace naobox::planner
