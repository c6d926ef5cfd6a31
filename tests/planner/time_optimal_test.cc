// TOPP-RA against a direct integration of the same problem on a grid 100
// times finer: on one straight segment the time-optimal profile is the
// largest acceleration the torques allow from rest, capped by the speed
// limits, and (ending at rest) the largest deceleration back from the end.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "naobox/planner/time_optimal.h"
#include "naobox/robots/dynamics.h"
#include "naobox/robots/kinematics.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;
using testing::RedPose;

const robots::Limb& RArm() { return Nao().limb(robots::LimbId::kRArm); }

Eigen::VectorXd LimbOf(const Eigen::VectorXd& q) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(RArm().dofs.size()));
  for (size_t k = 0; k < RArm().dofs.size(); ++k) out[static_cast<Eigen::Index>(k)] = q[RArm().dofs[k]];
  return out;
}

// A punch-like move of the right arm from guard: shoulder forward and out,
// elbow opening.
std::vector<Eigen::VectorXd> Strike() {
  const Eigen::VectorXd a = LimbOf(Pose("guard"));
  // RShoulderPitch -0.5 (the arm rises forward), RShoulderRoll +0.2, RElbowRoll +0.6 (the elbow opens).
  constexpr double kMove[] = {-0.5, 0.2, 0.0, 0.6};
  Eigen::VectorXd b = a;
  for (Eigen::Index k = 0; k < 4 && k < b.size(); ++k) b[k] += kMove[k];
  return {a, b};
}

TimeOptimalDef Limits(double torque_scale) {
  TimeOptimalDef def;
  const Eigen::VectorXd speed = robots::JointSpeedLimits(Nao(), 10.0 * std::numbers::pi / 180.0 / 0.02, true);
  def.speed_limit_rad_s.resize(static_cast<Eigen::Index>(RArm().dofs.size()));
  for (size_t k = 0; k < RArm().dofs.size(); ++k) def.speed_limit_rad_s[static_cast<Eigen::Index>(k)] = speed[RArm().dofs[k]];
  def.torque_limit_n_m = AvailableTorque(Nao(), robots::LimbId::kRArm, {}, speed) * torque_scale;
  return def;
}

// The direct integration: x = s'^2 on `steps` intervals, forward at the
// largest u, backward (end at rest) at the most negative, capped by the
// speed limit; the time of their lower envelope.
double ReferenceDuration(const std::vector<Eigen::VectorXd>& path, const TimeOptimalDef& def, bool end_at_rest,
                         int steps) {
  const Eigen::VectorXd a = path[0], dq = path[1] - path[0];
  const auto n = dq.size();
  Eigen::VectorXd q = Pose("guard");
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  double x_speed = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (dq[j] != 0.0) x_speed = std::min(x_speed, std::pow(def.speed_limit_rad_s[j] / std::abs(dq[j]), 2));
  }
  // The u range at (s, x).
  auto u_range = [&](double s, double x) {
    const Eigen::VectorXd ql = a + s * dq;
    for (Eigen::Index j = 0; j < n; ++j) q[RArm().dofs[static_cast<size_t>(j)]] = ql[j];
    robots::ForwardKinematicsOfLinks(Nao(), q, RArm().links, &kin);
    const Eigen::VectorXd g = robots::LimbInverseDynamics(Nao(), kin, RArm(), zero, zero);
    const Eigen::VectorXd m = robots::LimbInverseDynamics(Nao(), kin, RArm(), zero, dq) - g;
    const Eigen::VectorXd c = robots::LimbInverseDynamics(Nao(), kin, RArm(), dq, zero) - g;
    double lo = -1e12, hi = 1e12;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double top = (def.torque_limit_n_m[j] - c[j] * x - g[j]) / m[j];
      const double bottom = (-def.torque_limit_n_m[j] - c[j] * x - g[j]) / m[j];
      lo = std::max(lo, std::min(top, bottom));
      hi = std::min(hi, std::max(top, bottom));
    }
    return std::pair{lo, hi};
  };
  const double h = 1.0 / steps;
  std::vector<double> forward(static_cast<size_t>(steps + 1), 0.0), backward(static_cast<size_t>(steps + 1), x_speed);
  for (int i = 0; i < steps; ++i) {
    const double x = forward[static_cast<size_t>(i)];
    forward[static_cast<size_t>(i + 1)] = std::min(x_speed, x + 2.0 * h * u_range(i * h, x).second);
  }
  if (end_at_rest) {
    backward.back() = 0.0;
    for (int i = steps; i > 0; --i) {
      const double x = backward[static_cast<size_t>(i)];
      backward[static_cast<size_t>(i - 1)] = std::min(x_speed, x - 2.0 * h * u_range(i * h, x).first);
    }
  }
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double v0 = std::sqrt(std::min(forward[static_cast<size_t>(i)], backward[static_cast<size_t>(i)]));
    const double v1 = std::sqrt(std::min(forward[static_cast<size_t>(i + 1)], backward[static_cast<size_t>(i + 1)]));
    t += 2.0 * h / (v0 + v1);
  }
  return t;
}

TEST(TimeOptimalTest, MatchesTheDirectIntegrationEndingFree) {
  const TimeOptimalDef def = Limits(1.0);
  const TimeOptimalTiming timing = TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), def);
  ASSERT_TRUE(timing.ok) << timing.message;
  const double reference = ReferenceDuration(Strike(), def, false, 10000);
  // The grid of 100 against 10 000: the first interval, from rest, carries
  // most of the discretisation error.
  EXPECT_NEAR(timing.duration_s, reference, 0.02 * reference);
  EXPECT_LE(timing.peak_torque_fraction, 1.0 + 1e-9);
  EXPECT_GT(timing.peak_torque_fraction, 0.99);  // it is torque-limited somewhere
  // It ends fast: some joint at its speed limit.
  const Eigen::ArrayXd end_ratio = timing.end_velocity_rad_s.cwiseAbs().array() / def.speed_limit_rad_s.array();
  EXPECT_NEAR(end_ratio.maxCoeff(), 1.0, 1e-6);
}

TEST(TimeOptimalTest, MatchesTheDirectIntegrationEndingAtRest) {
  TimeOptimalDef def = Limits(1.0);
  def.end_at_rest = true;
  const TimeOptimalTiming timing = TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), def);
  ASSERT_TRUE(timing.ok) << timing.message;
  const double reference = ReferenceDuration(Strike(), def, true, 10000);
  EXPECT_NEAR(timing.duration_s, reference, 0.02 * reference);
  EXPECT_LT(timing.end_velocity_rad_s.norm(), 1e-9);
  EXPECT_GT(timing.duration_s, TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), Limits(1.0)).duration_s);
}

TEST(TimeOptimalTest, SamplesKeepTheSpeedLimitAndEndOnTheLastWaypoint) {
  const TimeOptimalDef def = Limits(1.0);
  const TimeOptimalTiming timing = TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), def);
  ASSERT_TRUE(timing.ok);
  ASSERT_GE(timing.samples.size(), 3u);
  EXPECT_EQ(timing.samples.front(), Strike()[0]);
  EXPECT_EQ(timing.samples.back(), Strike()[1]);
  EXPECT_NEAR(timing.duration_s, def.tick_s * static_cast<double>(timing.samples.size() - 1), def.tick_s);
  for (size_t i = 1; i < timing.samples.size(); ++i) {
    const Eigen::ArrayXd step = (timing.samples[i] - timing.samples[i - 1]).cwiseAbs().array();
    EXPECT_TRUE((step <= def.speed_limit_rad_s.array() * def.tick_s * (1.0 + 1e-9)).all()) << "tick " << i;
  }
}

TEST(TimeOptimalTest, StrongerDrivesAreFasterUntilOnlyTheSpeedLimitsCount) {
  double previous = std::numeric_limits<double>::infinity();
  for (double scale : {0.5, 1.0, 2.0, 1000.0}) {
    const TimeOptimalTiming timing =
        TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), Limits(scale));
    ASSERT_TRUE(timing.ok) << scale;
    EXPECT_LT(timing.duration_s, previous) << scale;
    previous = timing.duration_s;
  }
  // With 1000 times the torque the move is at the speed limit all along but
  // for the first grid interval (of 100), which starts from rest at constant
  // acceleration and so takes twice as long: 1% more.
  const TimeOptimalDef def = Limits(1.0);
  const Eigen::VectorXd dq = Strike()[1] - Strike()[0];
  const double at_limit = (dq.cwiseAbs().array() / def.speed_limit_rad_s.array()).maxCoeff();
  EXPECT_NEAR(previous, at_limit * 1.01, 0.002 * at_limit);
}

// Stopping at the corner, a path of two segments takes as long as the two
// timed apart (the first ending at rest); turning it at the speed the
// drives can turn in a tick, less, and still within the speed limits.
TEST(TimeOptimalTest, CornersAreTurnedAtTheSpeedTheDrivesCanTurnInATick) {
  const std::vector<Eigen::VectorXd> one = Strike();
  const Eigen::VectorXd mid = 0.5 * (one[0] + one[1]) + Eigen::VectorXd::Unit(one[0].size(), 2) * 0.3;
  TimeOptimalDef stop = Limits(1.0);
  stop.stop_at_corners = true;
  TimeOptimalDef first_def = stop;
  first_def.end_at_rest = true;
  const auto time = [&](const std::vector<Eigen::VectorXd>& path, const TimeOptimalDef& def) {
    const TimeOptimalTiming t = TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, path, def);
    EXPECT_TRUE(t.ok) << t.message;
    EXPECT_LE(t.peak_torque_fraction, 1.0 + 1e-9);
    for (size_t i = 1; i < t.samples.size(); ++i) {
      const Eigen::ArrayXd step = (t.samples[i] - t.samples[i - 1]).cwiseAbs().array();
      EXPECT_TRUE((step <= def.speed_limit_rad_s.array() * def.tick_s * (1.0 + 1e-9)).all()) << "tick " << i;
    }
    return t.duration_s;
  };
  const double apart = time({one[0], mid}, first_def) + time({mid, one[1]}, stop);
  EXPECT_NEAR(time({one[0], mid, one[1]}, stop), apart, 1e-12);
  const double turning = time({one[0], mid, one[1]}, Limits(1.0));
  EXPECT_LT(turning, apart - 0.01);  // at least 10 ms saved on this corner
  // A corner with no turn (a straight line split in two) costs nothing.
  const Eigen::VectorXd half = 0.5 * (one[0] + one[1]);
  EXPECT_NEAR(time({one[0], half, one[1]}, Limits(1.0)), time(one, Limits(1.0)), 0.01 * time(one, Limits(1.0)));
}

TEST(TimeOptimalTest, DrivesTooWeakToHoldTheArmAreAMessage) {
  const TimeOptimalTiming timing =
      TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), Limits(0.01));
  EXPECT_FALSE(timing.ok);
  EXPECT_NE(timing.message.find("torque limits cannot move the limb"), std::string::npos) << timing.message;
  EXPECT_TRUE(timing.samples.empty());
  TimeOptimalDef bad = Limits(1.0);
  bad.torque_limit_n_m.resize(2);
  EXPECT_FALSE(TimeOptimalSamples(Nao(), RedPose(), Pose("guard"), robots::LimbId::kRArm, Strike(), bad).ok);
}

}  // namespace
}  // namespace naobox::planner
