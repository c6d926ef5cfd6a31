#include <array>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "naobox/arena/arena.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"

namespace naobox::arena {
namespace {

const std::string kNaoUrdf = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";

// Standing still: 30 s in guard moves no sole or torso more than 2 mm and
// no joint faster than 0.05 rad/s (after the placement settles).
constexpr double kStillDuration_s = 30.0;
constexpr double kStillDisplacement_m = 0.002;
constexpr double kStillJointSpeed_rad_s = 0.05;
constexpr double kPlacementSettle_s = 0.05;
constexpr double kSoleTiltTolerance_rad = 0.02;  // ~1 degree: flat on the floor
// Ledger impulse against the struck body's momentum change: the issue's 2%.
constexpr double kImpulseTolerance = 0.02;
// Measured joint speed against the servo limit: the issue's 2% (the solver
// meets a velocity-motor target to within its iteration tolerance).
constexpr double kServoLimitTolerance = 0.02;

class ArenaTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new robots::RobotModel(robots::RobotModel::LoadFile(kNaoUrdf)); }
  static void TearDownTestSuite() { delete model_; }
  static const robots::RobotModel& m() { return *model_; }
  static Eigen::VectorXd Pose(const char* name) {
    Eigen::VectorXd q;
    robots::NamedPose(m(), name, &q);
    return q;
  }
  static ArenaDef GuardDef(double distance = 0.32) {
    ArenaDef def;
    def.distance_m = distance;
    def.boxers[0] = {model_, "red", Pose("guard")};
    def.boxers[1] = {model_, "blue", Pose("guard")};
    return def;
  }
  static void Run(Arena* arena, double seconds) {
    while (arena->time_s() < seconds - 1e-9) {
      const StepStatus s = arena->Step();
      ASSERT_TRUE(s.ok) << s.error;
    }
  }
  // Red's right arm punches straight forward at the servo limit.
  static void PunchForward(Arena* arena) {
    Eigen::VectorXd goal = arena->state(0).q;
    goal[m().FindDof("RShoulderPitch")] = 0.0;
    goal[m().FindDof("RElbowRoll")] = 0.05;
    goal[m().FindDof("RElbowYaw")] = 0.0;
    goal[m().FindDof("RShoulderRoll")] = 0.0;
    arena->CommandPose(0, goal);
  }
  static robots::RobotModel* model_;
};
robots::RobotModel* ArenaTest::model_ = nullptr;

// Two robots in guard for 30 s, close and far apart: every sole and torso
// stays within kStillDisplacement_m of where it started, and every joint
// slower than kStillJointSpeed_rad_s once the floor contacts have taken the
// weight (the robots are placed, not lowered: for kPlacementSettle_s the
// contacts build up from zero force, and ankles move at up to 0.1 rad/s).
class StandingStill : public ArenaTest, public ::testing::WithParamInterface<double> {};

TEST_P(StandingStill, ThirtySecondsInGuardMovesNothing) {
  Arena arena(GuardDef(GetParam()));
  auto points = [&](int r) {
    const RobotState& s = arena.state(r);
    return std::array<Eigen::Vector3d, 3>{s.X_WB.translation(),
                                          s.kin.X_WL[static_cast<size_t>(m().FindLink("l_sole"))].translation(),
                                          s.kin.X_WL[static_cast<size_t>(m().FindLink("r_sole"))].translation()};
  };
  const std::array<Eigen::Vector3d, 3> start[2] = {points(0), points(1)};
  double moved[2] = {0.0, 0.0}, fastest[2] = {0.0, 0.0};
  while (arena.time_s() < kStillDuration_s - 1e-9) {
    const StepStatus status = arena.Step();
    ASSERT_TRUE(status.ok) << status.error;
    for (int r = 0; r < 2; ++r) {
      const std::array<Eigen::Vector3d, 3> now = points(r);
      for (size_t k = 0; k < now.size(); ++k) moved[r] = std::max(moved[r], (now[k] - start[r][k]).norm());
      if (arena.time_s() > kPlacementSettle_s) fastest[r] = std::max(fastest[r], arena.state(r).qdot.cwiseAbs().maxCoeff());
    }
  }
  for (int r = 0; r < 2; ++r) {
    std::printf("distance %.2f m, robot %d: largest sole or torso displacement %.3f mm, fastest joint %.4f rad/s\n",
                GetParam(), r, 1e3 * moved[r], fastest[r]);
    EXPECT_FALSE(arena.stats(r).fell) << r;
    EXPECT_LT(moved[r], kStillDisplacement_m) << r;
    EXPECT_LT(fastest[r], kStillJointSpeed_rad_s) << r;
    for (const char* sole : {"l_sole", "r_sole"}) {
      const Eigen::Isometry3d& X = arena.state(r).kin.X_WL[static_cast<size_t>(m().FindLink(sole))];
      EXPECT_LT(std::acos(std::min(1.0, X.linear()(2, 2))), kSoleTiltTolerance_rad) << sole;
    }
  }
  EXPECT_TRUE(arena.ledger().hits.empty());
  EXPECT_FALSE(arena.ledger().floor_contacts.empty());
}

INSTANTIATE_TEST_SUITE_P(CloseAndApart, StandingStill, ::testing::Values(0.32, 1.0));

TEST_F(ArenaTest, StateMatchesOurKinematics) {
  // Bullet's multibody and our FK describe the same robot: place red, read it
  // back, and compare with an FK of the commanded start.
  Arena arena(GuardDef());
  const RobotState& s = arena.state(1);
  EXPECT_LT((s.q - Pose("guard")).norm(), 1e-12);
  robots::Kinematics kin;
  robots::ForwardKinematics(m(), s.X_WB, Pose("guard"), &kin);
  for (size_t l = 0; l < kin.X_WL.size(); ++l) {
    EXPECT_LT((kin.X_WL[l].matrix() - s.kin.X_WL[l].matrix()).norm(), 1e-9) << l;
  }
  // Blue faces red.
  EXPECT_NEAR(s.X_WB.translation().x(), 0.32, 1e-12);
  EXPECT_NEAR(s.X_WB.linear()(0, 0), -1.0, 1e-12);
}

TEST_F(ArenaTest, RefusesOverlappingOrOddSetups) {
  EXPECT_THROW(Arena arena(GuardDef(0.2)), ArenaError);
  ArenaDef def = GuardDef();
  def.servo.tick_s = 0.0205;
  EXPECT_THROW(Arena arena(def), ArenaError);
}

TEST_F(ArenaTest, LedgerImpulseEqualsTheStruckBodysMomentumChange) {
  // A 0.4 kg box floats (no gravity on it) in front of red's right fist;
  // the arm swings into it at the servo limit.
  ArenaDef def = GuardDef(0.6);
  PropDef box;
  box.name = "box";
  box.shape.type = robots::ShapeType::kBox;
  box.shape.box_size_m = Eigen::Vector3d(0.06, 0.06, 0.06);
  box.mass_kg = 0.4;
  box.gravity = false;
  box.X_WP.translation() << 0.25, -0.11, 0.42;
  def.props.push_back(box);
  Arena arena(def);
  PunchForward(&arena);
  Run(&arena, 0.6);
  const ContactLedger& ledger = arena.ledger();
  ASSERT_FALSE(ledger.hits.empty());
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  for (const Hit& hit : ledger.hits) {
    EXPECT_EQ(hit.struck.kind, BodyRef::Kind::kProp);
    EXPECT_EQ(arena.BodyName(hit.striker).rfind("red/", 0), 0u) << arena.BodyName(hit.striker);
    impulse += hit.impulse_W;
  }
  const Eigen::Vector3d momentum = box.mass_kg * arena.prop_state(0).v_WP;
  ASSERT_GT(momentum.norm(), 0.05);  // it was really struck
  EXPECT_LT((impulse - momentum).norm(), kImpulseTolerance * momentum.norm())
      << "impulse " << impulse.transpose() << " momentum " << momentum.transpose();
  const Hit& first = ledger.hits.front();
  EXPECT_EQ(first.striker_motion.limb, "RArm");
  EXPECT_GT(first.striker_motion.point_speed_m_s, 0.3);
  EXPECT_EQ(first.struck_motion.point_speed_m_s, 0.0);  // the box was at rest
  EXPECT_GT(first.limb_momentum_along_impulse(), 0.0);
  EXPECT_GT(first.closing_speed_m_s, 0.0);
}

TEST_F(ArenaTest, StruckRobotMomentumChangeMatchesAllImpulses) {
  // Blue's whole-body momentum change equals what the ledger says acted on
  // it: red's blows, the floor, and gravity.
  ArenaDef def = GuardDef(0.30);
  Arena arena(def);
  PunchForward(&arena);
  const double mass = m().total_mass_kg();
  auto momentum = [&](int r) {
    const RobotState& s = arena.state(r);
    std::vector<int> all(m().links().size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    return robots::LinearMomentum(m(), s.kin, all, s.v_WB, s.w_WB, s.qdot);
  };
  const Eigen::Vector3d p0 = momentum(1);
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  bool struck = false;
  while (arena.time_s() < 0.5) {
    ASSERT_TRUE(arena.Step().ok);
    for (const auto& c : arena.ledger().floor_contacts) {
      if (c.a.kind == BodyRef::Kind::kRobot && c.a.index == 1) applied += c.impulse_on_a_W;
      if (c.b.kind == BodyRef::Kind::kRobot && c.b.index == 1) applied -= c.impulse_on_a_W;
    }
    for (const auto& c : arena.ledger().robot_contacts) {
      if (c.a.kind == BodyRef::Kind::kRobot && c.a.index == 1) applied += c.impulse_on_a_W;
      if (c.b.kind == BodyRef::Kind::kRobot && c.b.index == 1) applied -= c.impulse_on_a_W;
      struck = true;
    }
    applied.z() -= mass * def.physics.gravity_m_s2 * def.physics.step_s;
  }
  ASSERT_TRUE(struck);
  const Eigen::Vector3d delta = momentum(1) - p0;
  // Absolute: the blow is ~0.1-0.5 N s; 1e-4 N s is far below the 2% bound.
  EXPECT_LT((delta - applied).norm(), 1e-4) << delta.transpose() << " vs " << applied.transpose();
}

TEST_F(ArenaTest, FullSpeedSwingStaysWithinTheServoLimit) {
  Arena arena(GuardDef(0.6));
  Eigen::VectorXd goal = arena.state(0).q;
  // Several joints at once, clear of the robot's own body.
  goal[m().FindDof("RShoulderPitch")] = 1.0;
  goal[m().FindDof("LShoulderPitch")] = -1.5;
  goal[m().FindDof("RElbowRoll")] = 0.1;
  goal[m().FindDof("HeadYaw")] = 1.5;
  arena.CommandPose(0, goal);
  Run(&arena, 1.0);
  // Each joint against its own limit (the lower of 10 deg / 20 ms and its URDF velocity).
  const RobotStats& st = arena.stats(0);
  EXPECT_LE(st.max_speed_ratio, 1.0 + kServoLimitTolerance) << st.max_speed_ratio_joint;
  // The swing really ran at the limit (the test could fail the other way).
  EXPECT_GE(st.max_speed_ratio, 0.95) << st.max_speed_ratio_joint;
  EXPECT_FALSE(st.fell);
  EXPECT_NEAR(arena.state(0).q[m().FindDof("HeadYaw")], 1.5, 0.01);
}

std::string Fingerprint(const Arena& arena) {
  std::ostringstream os;
  os << std::hexfloat;
  for (const auto& record : arena.ledger().log) {
    os << record.step << ':';
    for (const auto& c : record.points) {
      os << c.p_W.transpose() << ' ' << c.impulse_on_a_W.transpose() << ' ' << c.normal_impulse_n_s << ';';
    }
  }
  for (const Hit& h : arena.ledger().hits) os << h.t_start_s << h.impulse_W.transpose() << h.striker_motion.limb_momentum_W.transpose();
  for (int r = 0; r < 2; ++r) os << arena.state(r).q.transpose() << arena.state(r).X_WB.matrix();
  return os.str();
}

TEST_F(ArenaTest, SameRunTwiceGivesBitIdenticalLedgers) {
  std::string prints[2];
  for (auto& print : prints) {
    ArenaDef def = GuardDef(0.30);
    def.keep_contact_log = true;
    Arena arena(def);
    PunchForward(&arena);
    Run(&arena, 0.4);
    ASSERT_FALSE(arena.ledger().hits.empty());
    ASSERT_FALSE(arena.ledger().log.empty());
    print = Fingerprint(arena);
  }
  EXPECT_EQ(prints[0], prints[1]);
}

// Steps until a blow has landed (red's punch on blue), then one more: a
// state in the middle of an impact, with warm-started contact points.
void RunIntoTheBlow(Arena* arena) {
  while (arena->ledger().hits.empty()) ASSERT_TRUE(arena->Step().ok);
  ASSERT_TRUE(arena->Step().ok);
}

void StepFor(Arena* arena, int steps) {
  for (int i = 0; i < steps; ++i) ASSERT_TRUE(arena->Step().ok) << "step " << i;
}

TEST_F(ArenaTest, RestoredSnapshotStepsBitIdentically) {
  ArenaDef def = GuardDef(0.30);
  def.keep_contact_log = true;
  Arena arena(def);
  PunchForward(&arena);
  RunIntoTheBlow(&arena);
  const ArenaState snapshot = arena.Snapshot();
  constexpr int kSteps = 300;  // the rest of the blow, the push, the retreat
  StepFor(&arena, kSteps);
  const std::string first = Fingerprint(arena);
  const std::uint64_t first_hash = arena.Snapshot().Hash();

  arena.Restore(snapshot);
  EXPECT_EQ(arena.steps(), snapshot.steps());
  StepFor(&arena, kSteps);
  EXPECT_EQ(Fingerprint(arena), first);

  // And in another arena on the same Model.
  Arena other(arena.compiled());
  other.Restore(snapshot);
  StepFor(&other, kSteps);
  EXPECT_EQ(Fingerprint(other), first);
  EXPECT_EQ(other.Snapshot().Hash(), first_hash);
  EXPECT_NE(snapshot.Hash(), first_hash);
}

TEST_F(ArenaTest, SnapshotKeepsTheBlowAndTheStance) {
  // Rebuilding the world from a snapshot keeps the contact points' warm
  // start: with a snapshot in the impact and every 20 ms for 2 s, the blow
  // and the struck robot's stance come out as in a run left alone.
  auto run = [&](bool snapshots) {
    Arena arena(GuardDef(0.30));
    PunchForward(&arena);
    RunIntoTheBlow(&arena);
    if (snapshots) arena.Snapshot();  // in the impact
    while (arena.time_s() < 2.0) {
      if (snapshots && arena.steps() % 20 == 0) arena.Snapshot();
      EXPECT_TRUE(arena.Step().ok);
    }
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(arena.ledger().hits.front().impact_impulse_W,
                                                       arena.state(1).X_WB.translation());
  };
  const auto [impact, blue_torso] = run(false);
  const auto [impact_s, blue_torso_s] = run(true);
  // Measured: identical to the bit. Without the contact points' impulses
  // and anchors the impact came out 1.2% low and blue's torso 3.7 mm away.
  EXPECT_LT((impact_s - impact).norm(), 1e-6 * impact.norm()) << impact.transpose() << " vs " << impact_s.transpose();
  EXPECT_LT((blue_torso_s - blue_torso).norm(), 1e-6) << blue_torso.transpose() << " vs " << blue_torso_s.transpose();
}

TEST_F(ArenaTest, RestoreRefusesAForeignOrEmptyState) {
  Arena arena(GuardDef());
  EXPECT_THROW(arena.Restore(ArenaState()), std::invalid_argument);
  Arena stranger(GuardDef());  // the same definition, but another Model
  EXPECT_THROW(arena.Restore(stranger.Snapshot()), std::invalid_argument);
  EXPECT_TRUE(arena.compiled()->SharesRobotBodies());
}

TEST_F(ArenaTest, BlowUpStopsTheRunNamingTimeAndLink) {
  Arena arena(GuardDef());
  Run(&arena, 0.1);
  arena.ApplyImpulse(0, m().FindLink("r_hand"), Eigen::Vector3d(0, 0, 50.0));
  const StepStatus s = arena.Step();
  ASSERT_FALSE(s.ok);
  EXPECT_TRUE(std::regex_search(s.error, std::regex(R"(blow-up at t = 0\.1010 s: robot 'red' link '\w+'.* (moves|turns) at)")))
      << s.error;
  // It stays stopped.
  EXPECT_FALSE(arena.Step().ok);
  EXPECT_NEAR(arena.time_s(), 0.101, 1e-12);
}

TEST_F(ArenaTest, NonFiniteStateIsABlowUp) {
  Arena arena(GuardDef());
  arena.ApplyImpulse(1, m().FindLink("head"), Eigen::Vector3d(std::nan(""), 0, 0));
  const StepStatus s = arena.Step();
  ASSERT_FALSE(s.ok);
  EXPECT_NE(s.error.find("robot 'blue'"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("t = 0.0010 s"), std::string::npos) << s.error;
}

TEST_F(ArenaTest, ExternalImpulseChangesMomentumByItsSize) {
  // Free fall for one step with a known push: Δp = J - m g dt, before any
  // floor reaction (the robot is lifted off the floor by its own start).
  ArenaDef def = GuardDef();
  def.physics.gravity_m_s2 = 0.0;
  Arena arena(def);
  auto momentum = [&] {
    const RobotState& s = arena.state(0);
    std::vector<int> all(m().links().size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    return robots::LinearMomentum(m(), s.kin, all, s.v_WB, s.w_WB, s.qdot);
  };
  const Eigen::Vector3d before = momentum();
  arena.ApplyImpulse(0, 0, Eigen::Vector3d(0.2, 0.0, 0.0));
  ASSERT_TRUE(arena.Step().ok);
  Eigen::Vector3d floor = Eigen::Vector3d::Zero();
  for (const auto& c : arena.ledger().floor_contacts) {
    if (c.a.kind == BodyRef::Kind::kRobot && c.a.index == 0) floor += c.impulse_on_a_W;
    if (c.b.kind == BodyRef::Kind::kRobot && c.b.index == 0) floor -= c.impulse_on_a_W;
  }
  // Semi-implicit Euler: the momentum is evaluated at the updated
  // configuration, which differs from the solve's by O(dt v): 1e-5 N s here.
  EXPECT_LT((momentum() - before - floor - Eigen::Vector3d(0.2, 0, 0)).norm(), 1e-4);
}

}  // namespace
}  // namespace naobox::arena
