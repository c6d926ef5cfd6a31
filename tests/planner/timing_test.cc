#include "naobox/planner/timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace naobox::planner {
namespace {

constexpr double kLimit = 10.0 * std::numbers::pi / 180.0;
// Rounding of s * (b - a) with |b - a| ~ 1 rad.
constexpr double kRounding = 1e-12;

// The curve's two bisections written out plainly (50 halvings each), as
// they were before BezierCurve skipped the evaluations it can settle.
double PlainCubic(double c1, double c2, double u) {
  const double v = 1.0 - u;
  return 3.0 * v * v * u * c1 + 3.0 * v * u * u * c2 + u * u * u;
}
double PlainProgress(const BezierCurve& c, double t) {
  t = std::clamp(t, 0.0, 1.0);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (PlainCubic(c.p1.x(), c.p2.x(), mid) < t ? lo : hi) = mid;
  }
  return PlainCubic(c.p1.y(), c.p2.y(), 0.5 * (lo + hi));
}
double PlainInverse(const BezierCurve& c, double s) {
  s = std::clamp(s, 0.0, 1.0);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (PlainProgress(c, mid) < s ? lo : hi) = mid;
  }
  return hi;
}

TEST(TimingTest, CurvesGiveThePlainBisectionsBits) {
  // The timing's samples depend on these bits: plans must not change.
  const BezierCurve curves[] = {kCurveA, kCurveB, {{0.0, 0.0}, {1.0, 1.0}}, {{1.0, 0.0}, {0.0, 1.0}},
                                {{0.3, 0.9}, {0.7, 0.2}}, {{-0.2, 0.5}, {1.3, 0.5}}};
  for (const BezierCurve& c : curves) {
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const double s = PlainProgress(c, t);
      EXPECT_EQ(c(t), s) << t;
      EXPECT_EQ(c.Inverse(s), PlainInverse(c, s)) << s;
      EXPECT_EQ(c.Inverse(t), PlainInverse(c, t)) << t;
    }
  }
}

TEST(TimingTest, CurvesRunFromZeroToOneAndHaveTheirShapes) {
  for (CurveType type : {CurveType::kA, CurveType::kB}) {
    const BezierCurve& c = Curve(type);
    EXPECT_NEAR(c(0.0), 0.0, kRounding);
    EXPECT_NEAR(c(1.0), 1.0, kRounding);
    double last = 0.0;
    for (int i = 1; i <= 100; ++i) {
      const double s = c(i / 100.0);
      EXPECT_GE(s, last - kRounding);
      last = s;
      EXPECT_NEAR(c(c.Inverse(s)), s, 1e-12);
    }
  }
  // A: fast start, slow end; B: slow start, fast end (slopes 5 and 0).
  const double h = 1e-4;
  EXPECT_NEAR(kCurveA(h) / h, 5.0, 0.01);
  EXPECT_NEAR((1.0 - kCurveA(1.0 - h)) / h, 0.0, 0.01);
  EXPECT_NEAR(kCurveB(h) / h, 0.0, 0.01);
  EXPECT_NEAR((1.0 - kCurveB(1.0 - h)) / h, 5.0, 0.01);
  // B is A mirrored in time and progress.
  for (double t : {0.1, 0.3, 0.5, 0.8}) EXPECT_NEAR(kCurveB(t), 1.0 - kCurveA(1.0 - t), 1e-9);
}

Eigen::VectorXd V(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }

TEST(TimingTest, SegmentsKeepTheLimitAndHitItWhereTheCurveIsFast) {
  TimingDef def;
  const Eigen::VectorXd a = V(0.0, 0.3), b = V(1.5, -0.2);  // 1.5 rad on joint 0
  for (CurveType type : {CurveType::kA, CurveType::kB}) {
    std::vector<Eigen::VectorXd> samples{a};
    for (auto& q : TimeSegment(a, b, Curve(type), def)) samples.push_back(q);
    EXPECT_LT((samples.back() - b).norm(), kRounding);
    EXPECT_LE(LargestStep(samples), kLimit * (1 + kRounding));
    const double first = std::abs(samples[1][0] - samples[0][0]);
    const double last = std::abs(samples.back()[0] - samples[samples.size() - 2][0]);
    if (type == CurveType::kB) {
      EXPECT_NEAR(last, kLimit, 1e-9);  // at the limit when it strikes
      EXPECT_LT(first, 0.1 * kLimit);   // from rest
    } else {
      EXPECT_NEAR(first, kLimit, 1e-9);
      EXPECT_LT(last, 0.5 * kLimit);
    }
    // Longer than the linear move at the limit (9 ticks), not absurdly so.
    EXPECT_GT(samples.size() - 1, 9u);
    EXPECT_LT(samples.size() - 1, 30u);
  }
}

TEST(TimingTest, WaypointSamplesAreOnePerWaypointUnlessAJumpNeedsMore) {
  TimingDef def;
  const std::vector<Eigen::VectorXd> small{V(0, 0), V(0.01, 0), V(0.02, 0.01)};
  EXPECT_EQ(WaypointSamples(small, def).size(), 3u);
  const std::vector<Eigen::VectorXd> jump{V(0, 0), V(0.5, 0)};  // 0.5 rad: 3 ticks
  const auto samples = WaypointSamples(jump, def);
  EXPECT_EQ(samples.size(), 4u);
  EXPECT_LE(LargestStep(samples), kLimit);
  EXPECT_LT((samples.back() - jump.back()).norm(), kRounding);
}

TEST(TimingTest, BezierSamplesPassThroughEveryWaypoint) {
  TimingDef def;
  const std::vector<Eigen::VectorXd> w{V(0, 0), V(0.8, 0.2), V(0.8, 1.0), V(0.0, 1.0)};
  const auto samples = BezierSamples(w, {CurveType::kB, CurveType::kB, CurveType::kA}, def);
  EXPECT_LT((samples.front() - w.front()).norm(), kRounding);
  EXPECT_LE(LargestStep(samples), kLimit * (1 + kRounding));
  for (const auto& q : w) {
    double nearest = 1e9;
    for (const auto& s : samples) nearest = std::min(nearest, (s - q).norm());
    EXPECT_LT(nearest, kRounding);
  }
  // A zero-length segment adds nothing.
  EXPECT_EQ(BezierSamples({V(1, 1), V(1, 1)}, {CurveType::kB}, def).size(), 1u);
}

}  // namespace
}  // namespace naobox::planner
