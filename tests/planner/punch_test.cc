#include "naobox/planner/punch.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "naobox/planner/collision.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Blue;
using testing::Nao;
using testing::Pose;
using testing::RedPose;

constexpr double kLimitRad = 10.0 * std::numbers::pi / 180.0;
// Sample steps are built as s * (b - a): rounding only.
constexpr double kLimitRounding = 1e-12;

PunchPlan Plan(PathPlanner planner, Timing timing, const OpponentGeometry& blue = Blue(),
               Target target = Target::kHead) {
  PunchRequest request;
  request.planner = planner;
  request.timing = timing;
  request.target = target;
  return PlanPunch(Nao(), RedPose(), Pose("guard"), blue, request);
}

// Smallest distance from the arm to blue's links other than the target, over
// the raw path.
double Clearance(const PunchPlan& plan, const OpponentGeometry& blue) {
  CollisionScene scene(Nao(), plan.limb_links, *blue.model, blue.X_WB, blue.q);
  double clearance = 1.0;
  for (const auto& q : plan.raw_waypoints) {
    scene.SetMoving(RedPose(), q);
    for (const LinkContact& c : scene.Contacts(0.05)) {
      if (c.fixed_link != plan.target_link) clearance = std::min(clearance, c.distance_m);
    }
  }
  return clearance;
}

void ExpectValidTrajectory(const PunchPlan& plan) {
  ASSERT_FALSE(plan.trajectory.samples.empty());
  EXPECT_EQ(plan.trajectory.dofs, Nao().limb(robots::LimbId::kRArm).dofs);
  for (size_t i = 0; i < plan.trajectory.dofs.size(); ++i) {
    EXPECT_EQ(plan.trajectory.samples.front()[static_cast<Eigen::Index>(i)], Pose("guard")[plan.trajectory.dofs[i]]);
  }
  EXPECT_LE(LargestStep(plan.trajectory.samples), kLimitRad * (1 + kLimitRounding));
  for (const auto& s : plan.trajectory.samples) {
    for (size_t i = 0; i < plan.trajectory.dofs.size(); ++i) {
      const robots::Joint& j = Nao().dof_joint(plan.trajectory.dofs[i]);
      EXPECT_GE(s[static_cast<Eigen::Index>(i)], j.lower_rad);
      EXPECT_LE(s[static_cast<Eigen::Index>(i)], j.upper_rad);
    }
  }
}

TEST(PunchTest, StraightPunchAtTheGuardedHeadIsBlockedByTheGuard) {
  const PunchPlan plan = Plan(PathPlanner::kStraight, Timing::kNone);
  ASSERT_EQ(plan.status, PlanStatus::kBlocked) << plan.message;
  EXPECT_EQ(Nao().link(plan.blocking_link).name, "l_hand");
  EXPECT_EQ(plan.blocked_at_waypoint, static_cast<int>(plan.raw_waypoints.size()) - 1);
  // One IK step per waypoint, 0.5 mm each: ~6.4 cm to the guard (the
  // report's straight punch had 136 waypoints).
  EXPECT_EQ(plan.iterations + 1, static_cast<int>(plan.raw_waypoints.size()));
  EXPECT_GT(plan.raw_waypoints.size(), 100u);
  EXPECT_LT(plan.raw_waypoints.size(), 160u);
  // The path up to the guard is clear: two feature waypoints, as in Table I.
  EXPECT_EQ(plan.feature_indices, (std::vector<int>{0, static_cast<int>(plan.raw_waypoints.size()) - 1}));
  // Raw timing: one sample per raw waypoint, then the retract.
  EXPECT_EQ(plan.retract_start, plan.raw_waypoints.size());
  EXPECT_GT(plan.trajectory.samples.size(), plan.retract_start);
  ExpectValidTrajectory(plan);
  EXPECT_GT(plan.residual_m, 0.03);  // still short of the head
  EXPECT_LT((plan.attack_direction_W - (plan.target_point_W - Eigen::Vector3d(0.0758, -0.037, 0.5395)).normalized()).norm(), 1e-3);
}

TEST(PunchTest, ReportsPlannerGoesThroughTheGuardButSaysWhere) {
  PunchRequest request;
  request.stop_at_obstacle = false;  // the report's planner: only the target counts
  const PunchPlan plan = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  ASSERT_EQ(plan.status, PlanStatus::kReachedTarget) << plan.message;
  EXPECT_LE(plan.residual_m, 0.0);
  EXPECT_EQ(Nao().link(plan.blocking_link).name, "l_hand");
  EXPECT_GT(plan.blocked_at_waypoint, 100);
  EXPECT_LT(plan.blocked_at_waypoint, static_cast<int>(plan.raw_waypoints.size()) - 1);
}

TEST(PunchTest, PotentialFieldPunchPassesUnderTheGuardToTheHead) {
  const OpponentGeometry blue = Blue();
  const PunchPlan plan = Plan(PathPlanner::kPotentialField, Timing::kNone, blue);
  ASSERT_EQ(plan.status, PlanStatus::kReachedTarget) << plan.message;
  EXPECT_EQ(plan.blocking_link, -1);
  EXPECT_LE(plan.residual_m, 0.0);
  // Measured 9.1 mm; 5 mm is what keeps it off the guard in physics.
  EXPECT_GT(Clearance(plan, blue), 0.005);
  // Longer than the straight path (the report: 351 against 136), and its
  // detour needs a waypoint between start and goal.
  EXPECT_GT(plan.raw_waypoints.size(), 200u);
  EXPECT_GE(plan.feature_waypoints.size(), 3u);
  EXPECT_EQ(plan.feature_waypoints.front(), plan.raw_waypoints.front());
  EXPECT_EQ(plan.feature_waypoints.back(), plan.raw_waypoints.back());
  ExpectValidTrajectory(plan);
  // It dips under the guard: its lowest fist point is below the straight line's.
  double lowest = 1.0;
  for (const auto& q : plan.raw_waypoints) {
    robots::Kinematics kin;
    robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
    lowest = std::min(lowest, StrikingPoint(Nao(), kin, robots::LimbId::kRArm).z());
  }
  EXPECT_LT(lowest, plan.target_point_W.z() - 0.03);
}

TEST(PunchTest, WithoutTheGuardTheStraightPunchLandsWithTwoFeatureWaypoints) {
  const PunchPlan plan = Plan(PathPlanner::kStraight, Timing::kBezier, Blue("stand"));
  ASSERT_EQ(plan.status, PlanStatus::kReachedTarget) << plan.message;
  EXPECT_EQ(plan.feature_waypoints.size(), 2u);
  ExpectValidTrajectory(plan);
  // Bezier timing: a few ticks, not one per raw waypoint.
  EXPECT_LT(plan.trajectory.samples.size(), 30u);
  EXPECT_EQ(plan.follow_through.size(), 1u);
}

TEST(PunchTest, BezierTimingEndsAtTheLimitAndFollowsThrough) {
  const PunchPlan plan = Plan(PathPlanner::kStraight, Timing::kBezier);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ExpectValidTrajectory(plan);
  // Curve B on the striking segment: its last tick is a full 10 degrees.
  const size_t end = plan.retract_start - 1;  // the strike's last sample
  const Eigen::VectorXd last = plan.trajectory.samples[end] - plan.trajectory.samples[end - 1];
  EXPECT_NEAR(last.cwiseAbs().maxCoeff(), kLimitRad, 1e-9);
  // The goal lies past the contact waypoint (hit through the target).
  robots::Kinematics at_contact, at_end;
  robots::ForwardKinematics(Nao(), RedPose(), plan.raw_waypoints.back(), &at_contact);
  Eigen::VectorXd q_end = plan.raw_waypoints.back();
  for (size_t i = 0; i < plan.trajectory.dofs.size(); ++i) q_end[plan.trajectory.dofs[i]] = plan.trajectory.samples[end][static_cast<Eigen::Index>(i)];
  robots::ForwardKinematics(Nao(), RedPose(), q_end, &at_end);
  const Eigen::Vector3d beyond = StrikingPoint(Nao(), at_end, robots::LimbId::kRArm) -
                                 StrikingPoint(Nao(), at_contact, robots::LimbId::kRArm);
  EXPECT_NEAR(beyond.norm(), 0.01, 0.003);
  EXPECT_GT(beyond.normalized().dot(plan.attack_direction_W), 0.8);
  // Without follow-through the trajectory ends on the contact waypoint.
  PunchRequest request;
  request.timing = Timing::kBezier;
  request.follow_through_m = 0.0;
  request.retract = false;
  const PunchPlan stop = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  EXPECT_TRUE(stop.follow_through.empty());
  EXPECT_EQ(stop.retract_start, stop.trajectory.samples.size());
  for (size_t i = 0; i < stop.trajectory.dofs.size(); ++i) {
    EXPECT_NEAR(stop.trajectory.samples.back()[static_cast<Eigen::Index>(i)], stop.raw_waypoints.back()[stop.trajectory.dofs[i]], 1e-12);
  }
  // The literal reading (A on the striking segment) arrives slowly.
  request.last_curve = CurveType::kA;
  const PunchPlan literal = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  const Eigen::VectorXd slow = literal.trajectory.samples.back() - literal.trajectory.samples[literal.trajectory.samples.size() - 2];
  EXPECT_LT(slow.cwiseAbs().maxCoeff(), 0.5 * kLimitRad);
}

TEST(PunchTest, AStrikeRetractsToItsStartPoseAtTheLimit) {
  const PunchPlan plan = Plan(PathPlanner::kStraight, Timing::kBezier);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ASSERT_LT(plan.retract_start, plan.trajectory.samples.size());
  // It ends where the punch started (guard), leaving at the limit (curve A
  // starts fast) and slowing to rest.
  for (size_t i = 0; i < plan.trajectory.dofs.size(); ++i) {
    EXPECT_NEAR(plan.trajectory.samples.back()[static_cast<Eigen::Index>(i)], Pose("guard")[plan.trajectory.dofs[i]], 1e-12);
  }
  const size_t k = plan.retract_start;
  EXPECT_NEAR((plan.trajectory.samples[k] - plan.trajectory.samples[k - 1]).cwiseAbs().maxCoeff(), kLimitRad, 1e-9);
  const Eigen::VectorXd final_tick = plan.trajectory.samples.back() - plan.trajectory.samples[plan.trajectory.samples.size() - 2];
  EXPECT_LT(final_tick.cwiseAbs().maxCoeff(), 0.5 * kLimitRad);
}

// Time-optimal timing (time_optimal.h) on the same path and follow-through
// as Bezier timing: within the servo limit, at rest at the inner waypoints,
// ending where Bezier's strike ends, sooner; and drives too weak for the arm
// are a status.
TEST(PunchTest, TimeOptimalTimingStrikesSoonerOnTheSamePath) {
  for (Target target : {Target::kHead, Target::kTorso}) {
    SCOPED_TRACE(TargetName(target));
    const PunchPlan bezier = Plan(PathPlanner::kPotentialField, Timing::kBezier, Blue(), target);
    const PunchPlan topp = Plan(PathPlanner::kPotentialField, Timing::kTimeOptimal, Blue(), target);
    ASSERT_TRUE(bezier.ok() && topp.ok()) << topp.message;
    ExpectValidTrajectory(topp);
    ASSERT_EQ(topp.feature_waypoints.size(), bezier.feature_waypoints.size());
    ASSERT_GE(topp.feature_waypoints.size(), 3u);  // inner waypoints: corners
    EXPECT_LT((topp.trajectory.samples[topp.retract_start - 1] - bezier.trajectory.samples[bezier.retract_start - 1]).norm(), 1e-12);
    // Bezier's plan does not know the torque limits: on the head's short
    // path (3 waypoints) it plans 10 ticks the drives cannot follow, against
    // the time-optimal 13 (in physics both land at 0.21 s). On the body's
    // path of 19 waypoints, the time-optimal plan is the shorter.
    if (target == Target::kTorso) {
      EXPECT_LT(topp.retract_start, bezier.retract_start);
    }
  }
  PunchRequest weak;
  weak.planner = PathPlanner::kPotentialField;
  weak.timing = Timing::kTimeOptimal;
  // 0.2 N m: after friction and damping at speed, 0.07 N m for the
  // shoulder pitch, less than it needs to hold the arm up along the path.
  weak.torque_limit_n_m = Eigen::VectorXd::Constant(Nao().num_dofs(), 0.2);
  const PunchPlan plan = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), weak);
  EXPECT_EQ(plan.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(plan.message.find("time-optimal timing: the torque limits cannot move the limb"), std::string::npos)
      << plan.message;
  weak.torque_limit_n_m.resize(3);
  EXPECT_EQ(PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), weak).status, PlanStatus::kInvalidRequest);
}

// The report's adaptive IK step (section V): the same plans in a quarter of
// the iterations or fewer, the straight path within 2 mm of its line, and
// the contact where the fixed step finds it, within 3 mm.
TEST(PunchTest, AdaptiveStepsPlanTheSamePunchInFewerIterations) {
  struct Case {
    PathPlanner planner;
    Target target;
    const char* blue_pose;
    double distance_m;
  };
  for (const Case& c : {Case{PathPlanner::kStraight, Target::kHead, "stand", 0.26},
                        Case{PathPlanner::kStraight, Target::kHead, "guard", 0.275},
                        Case{PathPlanner::kPotentialField, Target::kHead, "guard", 0.275},
                        Case{PathPlanner::kPotentialField, Target::kTorso, "stand", 0.26}}) {
    SCOPED_TRACE(std::string(PathPlannerName(c.planner)) + " at the " + std::string(TargetName(c.target)) +
                 ", blue in " + c.blue_pose);
    PunchRequest request;
    request.planner = c.planner;
    request.target = c.target;
    const OpponentGeometry blue = Blue(c.blue_pose, c.distance_m);
    const PunchPlan fixed = PlanPunch(Nao(), RedPose(), Pose("guard"), blue, request);
    request.adaptive_step_max_m = 0.004;
    const PunchPlan adaptive = PlanPunch(Nao(), RedPose(), Pose("guard"), blue, request);
    ASSERT_TRUE(fixed.ok() && adaptive.ok()) << adaptive.message;
    EXPECT_EQ(adaptive.status, fixed.status);
    EXPECT_EQ(adaptive.blocking_link, fixed.blocking_link);
    EXPECT_LE(4 * adaptive.iterations, fixed.iterations);
    EXPECT_LT((adaptive.contact_point_W - fixed.contact_point_W).norm(), 0.003);
    ExpectValidTrajectory(adaptive);
    if (c.planner == PathPlanner::kStraight) {
      robots::Kinematics kin;
      robots::ForwardKinematics(Nao(), RedPose(), adaptive.raw_waypoints.front(), &kin);
      const Eigen::Vector3d start = StrikingPoint(Nao(), kin, robots::LimbId::kRArm);
      for (const auto& q : adaptive.raw_waypoints) {
        robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
        const Eigen::Vector3d x = StrikingPoint(Nao(), kin, robots::LimbId::kRArm) - start;
        EXPECT_LT((x - x.dot(adaptive.attack_direction_W) * adaptive.attack_direction_W).norm(), 0.002);
      }
    }
  }
  PunchRequest bad;
  bad.adaptive_step_max_m = 0.06;
  EXPECT_EQ(PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), bad).status, PlanStatus::kInvalidRequest);
}

TEST(PunchTest, SegmentCurvesOverrideTheDefaults) {
  PunchRequest literal;
  literal.planner = PathPlanner::kPotentialField;
  literal.timing = Timing::kBezier;
  literal.curve = CurveType::kB;
  literal.last_curve = CurveType::kA;
  PunchRequest listed;
  listed.planner = PathPlanner::kPotentialField;
  listed.timing = Timing::kBezier;
  listed.segment_curves = {CurveType::kB, CurveType::kA};
  const PunchPlan a = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), literal);
  const PunchPlan b = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), listed);
  ASSERT_EQ(a.feature_waypoints.size(), 3u);  // two segments
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  for (size_t i = 0; i < a.trajectory.samples.size(); ++i) EXPECT_EQ(a.trajectory.samples[i], b.trajectory.samples[i]);
  // ... and differ from the defaults (A then B).
  const PunchPlan d = Plan(PathPlanner::kPotentialField, Timing::kBezier);
  EXPECT_NE(d.trajectory.samples.size() == a.trajectory.samples.size() ? (d.trajectory.samples[1] - a.trajectory.samples[1]).norm() : 1.0, 0.0);
}

TEST(PunchTest, ExpectedFailuresAreStatuses) {
  // Two metres away: unreachable, nothing planned.
  PunchPlan far = Plan(PathPlanner::kStraight, Timing::kBezier, Blue("guard", 2.0));
  EXPECT_EQ(far.status, PlanStatus::kUnreachable);
  EXPECT_GT(far.residual_m, 1.0);
  EXPECT_NE(far.message.find("reach"), std::string::npos);
  EXPECT_TRUE(far.trajectory.samples.empty());
  EXPECT_FALSE(far.ok());
  // A cap of 20 iterations.
  PunchRequest request;
  request.max_iterations = 20;
  PunchPlan cap = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  EXPECT_EQ(cap.status, PlanStatus::kIterationCap);
  EXPECT_EQ(cap.iterations, 20);
  EXPECT_EQ(cap.raw_waypoints.size(), 21u);
  EXPECT_GT(cap.residual_m, 0.05);
  EXPECT_TRUE(cap.trajectory.samples.empty());
  // Within the reach bound but out of the arm's real reach (the head 0.31 m
  // away, arm fully stretched): the fist stalls.
  PunchPlan stuck = Plan(PathPlanner::kStraight, Timing::kNone, Blue("stand", 0.31));
  EXPECT_EQ(stuck.status, PlanStatus::kIkStuck) << PlanStatusName(stuck.status) << ": " << stuck.message;
  EXPECT_GT(stuck.residual_m, 0.0);
  // Broken requests.
  request = PunchRequest{};
  EXPECT_EQ(PlanPunch(Nao(), RedPose(), Eigen::VectorXd::Zero(3), Blue(), request).status,
            PlanStatus::kInvalidRequest);
  OpponentGeometry nobody;
  EXPECT_EQ(PlanPunch(Nao(), RedPose(), Pose("guard"), nobody, request).status, PlanStatus::kInvalidRequest);
  request.step_m = 0.0;
  const PunchPlan bad = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  EXPECT_EQ(bad.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(bad.message.find("step_m"), std::string::npos);
}

TEST(PunchTest, CheckPunchRefusesWhatPlanPunchRefusesAndNothingElse) {
  PunchRequest request;
  const std::optional<PunchPlan> far = CheckPunch(Nao(), RedPose(), Pose("guard"), Blue("guard", 2.0), request);
  ASSERT_TRUE(far.has_value());
  EXPECT_EQ(far->status, PlanStatus::kUnreachable);
  EXPECT_EQ(far->message, PlanPunch(Nao(), RedPose(), Pose("guard"), Blue("guard", 2.0), request).message);
  request.step_m = 0.0;
  const std::optional<PunchPlan> bad = CheckPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->status, PlanStatus::kInvalidRequest);
  // Plannable, even where the plan then ends short of the target.
  EXPECT_FALSE(CheckPunch(Nao(), RedPose(), Pose("guard"), Blue(), PunchRequest{}).has_value());
  EXPECT_FALSE(CheckPunch(Nao(), RedPose(), Pose("guard"), Blue("stand", 0.31), PunchRequest{}).has_value());
}

TEST(PunchTest, TargetsAndLimbsResolveToTheRightLinks) {
  EXPECT_EQ(Nao().link(TargetLink(Nao(), Target::kHead)).name, "head");
  EXPECT_EQ(Nao().link(TargetLink(Nao(), Target::kTorso)).name, "torso");
  std::vector<std::string> names;
  for (int l : AttackingLinks(Nao(), robots::LimbId::kRArm)) names.push_back(Nao().link(l).name);
  EXPECT_EQ(names, (std::vector<std::string>{"r_forearm", "r_hand", "r_fist"}));
  names.clear();
  for (int l : AttackingLinks(Nao(), robots::LimbId::kLLeg)) names.push_back(Nao().link(l).name);
  EXPECT_EQ(names, (std::vector<std::string>{"l_tibia", "l_ankle", "l_foot", "l_sole"}));
  // The head's centroid is its sphere's centre: 0.054 above HeadPitch.
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), Eigen::Isometry3d::Identity(), Pose("guard"), &kin);
  EXPECT_LT((TargetCentroid(Nao(), kin, TargetLink(Nao(), Target::kHead)) - Eigen::Vector3d(0, 0, 0.1805)).norm(), 1e-12);
  // Forearms: elbow to fist frame, both arms.
  const auto forearms = ForearmSegments(Nao(), kin);
  ASSERT_EQ(forearms.size(), 2u);
  EXPECT_LT((forearms[0].b_W - kin.X_WL[static_cast<size_t>(Nao().FindLink("l_fist"))].translation()).norm(), 1e-12);
  EXPECT_LT((forearms[1].a_W - kin.X_WL[static_cast<size_t>(Nao().FindLink("r_elbow"))].translation()).norm(), 1e-12);
}

TEST(PunchTest, PlansAreDeterministic) {
  const PunchPlan a = Plan(PathPlanner::kPotentialField, Timing::kBezier);
  const PunchPlan b = Plan(PathPlanner::kPotentialField, Timing::kBezier);
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  for (size_t i = 0; i < a.trajectory.samples.size(); ++i) EXPECT_EQ(a.trajectory.samples[i], b.trajectory.samples[i]);
  EXPECT_EQ(a.raw_waypoints.back(), b.raw_waypoints.back());
}

TEST(PunchTest, NamesRoundTrip) {
  for (const std::string& n : TargetNames()) {
    Target t;
    ASSERT_TRUE(ParseTarget(n, &t));
    EXPECT_EQ(TargetName(t), n);
  }
  for (const std::string& n : PlannerNames()) {
    PathPlanner p;
    ASSERT_TRUE(ParsePlanner(n, &p));
    EXPECT_EQ(PathPlannerName(p), n);
  }
  for (const std::string& n : TimingNames()) {
    Timing t;
    ASSERT_TRUE(ParseTiming(n, &t));
    EXPECT_EQ(TimingName(t), n);
  }
  for (const std::string& n : CurveTypeNames()) {
    CurveType c;
    ASSERT_TRUE(ParseCurveType(n, &c));
    EXPECT_EQ(CurveTypeName(c), n);
  }
  EXPECT_EQ(TargetNames(), (std::vector<std::string>{"head", "torso"}));
  EXPECT_EQ(PlannerNames(), (std::vector<std::string>{"straight", "potential_field", "swing", "rrt_connect"}));
  EXPECT_EQ(TimingNames(), (std::vector<std::string>{"none", "bezier", "topp"}));
  Target t;
  EXPECT_FALSE(ParseTarget("Head", &t));
  PathPlanner p;
  EXPECT_FALSE(ParsePlanner("rrt", &p));
  Timing timing;
  EXPECT_FALSE(ParseTiming("", &timing));
  EXPECT_EQ(PlanStatusName(PlanStatus::kBlocked), "blocked");
}

}  // namespace
}  // namespace naobox::planner
