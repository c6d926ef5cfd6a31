// The arena: two robots (and optional props) in a Bullet btMultiBody world
// with a floor, a fixed time step, the joint-servo layer and the contact
// ledger. Bullet stays behind this header.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "naobox/arena/contact_ledger.h"
#include "naobox/input/definition.h"
#include "naobox/arena/servo.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::arena {

// A setup the physics cannot run (overlapping robots, a tick that is not a
// whole number of steps, ...), naming the definition field to blame as the
// scenario format spells it ("robots.distance_m").
class ArenaError : public input::InputError {
 public:
  using InputError::InputError;
};

struct PhysicsDef {
  double step_s = 0.001;           // fixed physics step
  int solver_iterations = 10;      // Bullet's sequential-impulse iterations (at most)
  // Iterations in the steps where a blow lands (a contact between the robots,
  // or with a prop, at most two steps old, and while a hit's impact and the
  // push measured after it are not final): the impact impulse is the
  // headline figure, and it converges slower than the rest.
  int impact_solver_iterations = 50;
  double gravity_m_s2 = 9.81;
  double friction = 1.0;           // Coulomb coefficient of every surface (combined by product)
  double restitution = 0.0;
  // Contacts of the robots' links other than their feet (blows, guards,
  // a fallen robot's arm on the floor) as a stiff spring and damper (N/m,
  // N s/m; two robots' links in series: half the stiffness, twice the
  // damping). In Bullet's solver this removes the step's positional
  // correction: a blow first seen already 0.3 mm deep no longer rebounds at
  // up to 20% of its closing speed (erp 0.2 x depth / step, random with the
  // step's phase); the depth recovers with the time constant damping /
  // stiffness (0.1 s) instead. The feet keep Bullet's rigid contact.
  double contact_stiffness_n_m = 1e6;
  double contact_damping_n_s_m = 1e5;
  // Blow-up detection: a link faster than this stops the run (m/s). A fist
  // at the servo limit moves at about 2 m/s.
  double max_link_speed_m_s = 20.0;
  // ... or a joint faster than this (rad/s). Impacts back-drive joints to
  // 12-29 rad/s and they settle; the servo limit is 8.7 rad/s.
  double max_joint_speed_rad_s = 60.0;

  // Each field's name in a scenario file and its range.
  static const std::vector<input::Field<PhysicsDef>>& Fields();
};

// One boxer. Red stands at the origin facing +x; blue at (distance, 0) facing -x.
struct BoxerDef {
  const robots::RobotModel* model = nullptr;  // not owned; outlives the arena
  std::string name;                           // "red", "blue"
  Eigen::VectorXd q0;                         // start configuration (rad)
};

// A free rigid body (a target, a punching bag, a test body).
struct PropDef {
  std::string name = "prop";
  robots::Shape shape;  // box, sphere or cylinder; X_LS is ignored
  double mass_kg = 1.0;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WP = Eigen::Vector3d::Zero();
  bool gravity = true;  // false: floats where it is put until struck
};

struct ArenaDef {
  PhysicsDef physics;
  ServoDef servo;
  double distance_m = 0.32;  // torso to torso, along x
  std::array<BoxerDef, 2> boxers;
  std::vector<PropDef> props;
  // Keep every robot-robot contact point of every step in ledger().log (for
  // analysis and determinism checks; a long clinch makes it large).
  bool keep_contact_log = false;

  // Torso to torso, m: closer, the robots interpenetrate in guard and
  // explode in Bullet; farther, no strike reaches.
  static constexpr input::Range kDistanceRange{0.26, 5.0, false, "m"};
  // The first field out of its range, or a servo tick that is not a whole
  // number of physics steps, as an error naming the field; nothing when the
  // definition can run. Model::Compile checks this and the models.
  std::optional<input::InputError> Check() const;
};

// The state of one robot after a step, in our own terms.
struct RobotState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // root (torso) link frame
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // velocity of the root frame's origin
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // angular velocity of the root
  Eigen::VectorXd q, qdot;
  robots::Kinematics kin;  // world poses of every link
  // For the step that ended here: the servo's velocity target per joint
  // (rad/s) and the torque each joint's drive applied (N m: the motor, less
  // what its gearbox's rotor inertia, damping and friction took).
  Eigen::VectorXd qdot_command, tau_drive;
};

struct PropState {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WP = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WP = Eigen::Vector3d::Zero();
};

// What the physics measured of one robot so far.
struct RobotStats {
  double start_torso_height_m = 0.0;
  double min_torso_height_m = 0.0;
  double max_tilt_rad = 0.0;        // torso z axis from vertical
  bool fell = false;                // torso below 60% of its start height, or tilted past 60 deg
  std::optional<double> fell_at_s;
  // Which way it fell, in its start heading: where the torso's z axis
  // leaned at fell_at_s ("front", "back", "left", "right").
  std::string fell_toward;
  // The first link other than a foot to touch the floor (model link index),
  // and when: a hand that breaks a fall, or a fall's first blow on the floor.
  int first_floor_link = -1;
  std::optional<double> first_floor_link_at_s;
  // Servo compliance: largest joint speed while driven by the servos alone
  // (no link the joint moves touched the other robot, a prop or this robot
  // within kBackdriveSettle_s), and that speed over the joint's own limit.
  double max_joint_speed_rad_s = 0.0;
  std::string max_joint;
  double max_joint_speed_at_s = 0.0;
  double max_speed_ratio = 0.0;  // largest speed / that joint's limit
  std::string max_speed_ratio_joint;
  // The same for the joints of a limb during or just after its contact
  // (back-driven by impacts).
  double max_backdriven_rad_s = 0.0;
  std::string max_backdriven_joint;
  double max_backdriven_ratio = 0.0;
  std::string max_backdriven_ratio_joint;
};

// After a limb's contact ends, its joints ring for a while; their speeds in
// this window count as back-driven, not as servo motion.
inline constexpr double kBackdriveSettle_s = 0.1;

struct StepStatus {
  bool ok = true;
  std::string error;  // "physics blow-up at t = 1.234 s: robot 'red' link 'r_hand' ..."
};

// The compiled, immutable part of a fight, in the manner of MuJoCo's mjModel:
// the definition, each robot model's merged rigid bodies, collision shapes
// and drive parameters (built once, and shared by both boxers when they use
// the same RobotModel), the start placements and the props' shapes. Any
// number of arenas may run on one Model, on any threads.
class Model {
 public:
  // Checks and compiles `def`. Throws ArenaError for a setup that cannot run
  // (a tick that is not a whole number of steps, robots too close, a model
  // without collision shapes, a start pose of the wrong size).
  static std::shared_ptr<const Model> Compile(const ArenaDef& def);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const ArenaDef& def() const;
  int steps_per_tick() const;  // servo ticks happen every this many steps
  bool SharesRobotBodies() const;  // both boxers use one compiled robot
  // The frame of robot r's start heading (columns forward, left, up: the
  // torso's x turned level, and the vertical), in world.
  Eigen::Matrix3d start_heading(int r) const;

 private:
  Model();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend class Arena;
};

// Everything in a fight that changes, as a value (MuJoCo's mjData, taken
// whole): Bullet's coordinates and velocities bit for bit, the servos'
// setpoints, goals and trajectories, the contact points with their
// warm-start impulses and friction anchors, the ledger with its open hits,
// and the statistics. Cheap to copy (shared and immutable).
class ArenaState {
 public:
  ArenaState();  // empty: restoring it is an error
  ~ArenaState();
  ArenaState(const ArenaState&);
  ArenaState& operator=(const ArenaState&);

  double time_s() const;
  std::int64_t steps() const;
  // FNV-1a over the bits the next step reads (coordinates, velocities,
  // setpoints, contact points and their impulses) and the hits' impulses.
  std::uint64_t Hash() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  friend class Arena;
};

class Arena {
 public:
  // Compiles `def` and builds the world. Throws ArenaError for a setup that
  // cannot run, or for robots that overlap at the start.
  explicit Arena(const ArenaDef& def);
  explicit Arena(std::shared_ptr<const Model> model);
  ~Arena();
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  // Servo commands for robot r (0 red, 1 blue), taking effect at the next tick.
  void CommandPose(int r, const Eigen::VectorXd& q_goal);  // every dof
  void CommandJoints(int r, const std::vector<int>& dofs, const Eigen::VectorXd& goal);
  void CommandTrajectory(int r, robots::JointTrajectory trajectory);

  // A one-step push on a robot link (world impulse at the link's CoM, N s).
  void ApplyImpulse(int r, int link, const Eigen::Vector3d& impulse_W);
  // A torque on a joint for the next step, beside its drive (N m).
  void ApplyJointTorque(int r, int dof, double torque_n_m);

  // Advances one physics step. After a blow-up (NaN, or a link faster than
  // max_link_speed_m_s) returns the error and refuses to step again.
  StepStatus Step();

  // The state now, as a value. Bullet's world also holds what it cannot
  // export (its broadphase pair order, its collision algorithms' caches), so
  // taking a snapshot rebuilds the world from the value: stepping on from
  // here and stepping from Restore(snapshot) are then the same, bit for bit.
  // The rebuilt world keeps the contact points with their warm-start
  // impulses and friction anchors, and the arena solves contacts in an order
  // given by the state alone: a run with snapshots is the same as one
  // without, to the bit (tested). A push or joint torque applied and not yet
  // stepped is not part of a snapshot.
  ArenaState Snapshot();
  // Back to `state` (taken from an arena on the same Model). Throws
  // ArenaError for an empty state or one of another Model.
  void Restore(const ArenaState& state);
  const std::shared_ptr<const Model>& compiled() const;

  double time_s() const;
  std::int64_t steps() const;
  const ArenaDef& def() const;
  const robots::RobotModel& model(int r) const;
  const RobotState& state(int r) const;
  const PropState& prop_state(int p) const;
  const RobotStats& stats(int r) const;
  const ContactLedger& ledger() const;
  const Servo& servo(int r) const;
  // Sum of the robot-robot (and robot-prop) impulse magnitudes this step, N s.
  double step_contact_impulse_n_s() const;
  // Name of a ledger body: "red/r_hand", "prop:bag", "floor".
  std::string BodyName(const BodyRef& body) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::arena
