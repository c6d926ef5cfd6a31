#include "naobox/planner/timing.h"

#include <algorithm>
#include <cmath>

namespace naobox::planner {
namespace {

// Bernstein form of one coordinate of the cubic with end values 0 and 1.
double Cubic(double c1, double c2, double u) {
  const double v = 1.0 - u;
  return 3.0 * v * v * u * c1 + 3.0 * v * u * u * c2 + u * u * u;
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
void AppendLimited(const Eigen::VectorXd& b, double max_step_rad,
                   std::vector<Eigen::VectorXd>* out) {
  const Eigen::VectorXd a = out->back();
  const double largest = LargestChange(a, b);
  const int pieces = std::max(1, static_cast<int>(std::ceil(largest / max_step_rad - kStepSlack)));
  for (int k = 1; k <= pieces; ++k) {
    out->push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
}

}  // namespace

double BezierCurve::operator()(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  // The time coordinate is monotone in u: bisection finds u(t) to 1e-12.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Cubic(p1.x(), p2.x(), mid) < t ? lo : hi) = mid;
  }
  return Cubic(p1.y(), p2.y(), 0.5 * (lo + hi));
}

std::string_view CurveTypeName(CurveType type) { return type == CurveType::kA ? "A" : "B"; }

const BezierCurve& Curve(CurveType type) { return type == CurveType::kA ? kCurveA : kCurveB; }

double BezierCurve::Inverse(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((*this)(mid) < s ? lo : hi) = mid;
  }
  return hi;
}

std::vector<Eigen::VectorXd> TimeSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                         const BezierCurve& curve, const TimingDef& def) {
  std::vector<Eigen::VectorXd> out;
  const double largest = LargestChange(a, b);
  if (largest == 0.0) return out;
  const int ticks = std::max(
      1, static_cast<int>(std::ceil(def.bezier_duration_scale * largest / def.max_step_rad - kStepSlack)));
  const double dt = 1.0 / ticks;      // curve time per tick
  const double ds_max = def.max_step_rad / largest;  // progress per tick at the limit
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
  for (size_t i = 1; i < waypoints.size(); ++i) AppendLimited(waypoints[i], def.max_step_rad, &out);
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
