#include "naobox/arena/arena.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "joint_drive.h"
#include "naobox/bullet/shapes.h"
#include "naobox/robots/rigid_bodies.h"
#include "naobox/robots/summary.h"

namespace naobox::arena {
namespace {

using bullet::FromBt;
using bullet::ToBt;

size_t At(int i) { return static_cast<size_t>(i); }

// A robot has fallen when its torso is below this fraction of its start
// height, or tilted further than kFallTiltRad from vertical.
constexpr double kFallHeightFraction = 0.6;
constexpr double kFallTiltRad = 60.0 * std::numbers::pi / 180.0;

// Collision-object user indices: what a contact touches.
enum UserKind : int { kUserRobot = 1, kUserProp = 2, kUserFloor = 3 };

btQuaternion ToBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

std::string FormatTime(double t) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(4);
  os << t;
  return os.str();
}

// What a robot model compiles to, once per model: shared by the boxers that
// use it and by every world built from the Model.
struct Blueprint {
  const robots::RobotModel* model = nullptr;
  robots::RigidBodies bodies;
  std::vector<std::shared_ptr<bullet::CompoundShape>> shapes;  // per body; null: no shape
  std::vector<int> bt_link_of_dof;
  std::vector<JointDriveParams> drives;  // per dof
  // Per link: the dofs between the root and it.
  std::vector<std::vector<int>> dofs_above_link;
  std::array<int, 2> foot_links = {-1, -1};  // the soles' rigid bodies' own links

  bool IsFoot(int link) const { return link == foot_links[0] || link == foot_links[1]; }
};

std::shared_ptr<const Blueprint> MakeBlueprint(const robots::RobotModel& model) {
  auto bp = std::make_shared<Blueprint>();
  bp->model = &model;
  bp->bodies = robots::MergeFixedLinks(model);
  const auto& bodies = bp->bodies.bodies;
  bp->bt_link_of_dof.assign(At(model.num_dofs()), -1);
  for (int b = 1; b < static_cast<int>(bodies.size()); ++b) {
    bp->bt_link_of_dof[At(model.joint(model.link(bodies[At(b)].link).parent_joint).dof)] = b - 1;
  }
  for (int side = 0; side < 2; ++side) {
    const int sole = model.limb(side == 0 ? robots::LimbId::kLLeg : robots::LimbId::kRLeg).tip_link;
    bp->foot_links[At(side)] = bodies[At(bp->bodies.body_of_link[At(sole)])].link;
  }
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    std::shared_ptr<bullet::CompoundShape> shape = bullet::MakeBodyShape(model, bp->bodies, b, bodies[At(b)].X_LI);
    bp->shapes.push_back(shape->empty() ? nullptr : std::move(shape));
  }
  for (int d = 0; d < model.num_dofs(); ++d) {
    const robots::Joint& j = model.dof_joint(d);
    bp->drives.push_back({d, bp->bt_link_of_dof[At(d)], j.armature_kg_m2(), j.damping_n_m_s, j.friction_n_m});
  }
  bp->dofs_above_link.resize(model.links().size());
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    for (int up = l; up > 0; up = model.link(up).parent_link) {
      const int d = model.joint(model.link(up).parent_joint).dof;
      if (d >= 0) bp->dofs_above_link[At(l)].push_back(d);
    }
  }
  return bp;
}

// One boxer: its Bullet objects (rebuilt with the world) and its state (kept
// across a rebuild).
struct BulletRobot {
  const robots::RobotModel* model = nullptr;
  const Blueprint* bp = nullptr;  // the Model's
  std::string name;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<JointDriveConstraint> drive;                            // motor and gearbox per joint
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;  // per dof
  std::optional<Servo> servo;
  RobotState state;
  RobotState previous;  // state at the start of the current step
  RobotStats stats;
  // Per dof: when a link the joint moves last touched the other robot, a
  // prop, another link of this robot or the floor (other than by a sole).
  // Joints of a limb in contact count as back-driven, not as servo motion.
  std::vector<double> dof_contact_t;
  std::vector<int> touched_links;  // this step
};

struct BulletProp {
  std::string name;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  PropState state, previous;
};

// Bullet keeps contact manifolds in the order it made them, which is the
// world's history, and its Gauss-Seidel solver's result depends on that
// order. After each collision pass this world orders them by what they
// join (bodies, compound children; empty ones last), a function of the
// state alone: a world rebuilt from a snapshot then solves exactly as the
// one it was taken from. With m_deterministicOverlappingPairs Bullet also
// meets the body pairs in a fixed order and leaves empty manifolds out of
// the solver's islands.
class CanonicalWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

  void performDiscreteCollisionDetection() override {
    btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
    SortManifolds();
  }

  void SortManifolds() {
    auto* dispatcher = static_cast<btCollisionDispatcher*>(getDispatcher());
    btPersistentManifold** manifolds = dispatcher->getInternalManifoldPointer();
    const int n = dispatcher->getNumManifolds();
    using Key = std::array<int, 10>;
    auto key = [](const btPersistentManifold* m) {
      const btCollisionObject* a = m->getBody0();
      const btCollisionObject* b = m->getBody1();
      const btManifoldPoint& p = m->getContactPoint(0);
      return Key{a->getUserIndex(), a->getUserIndex2(), a->getUserIndex3(), p.m_partId0, p.m_index0,
                 b->getUserIndex(), b->getUserIndex2(), b->getUserIndex3(), p.m_partId1, p.m_index1};
    };
    std::stable_sort(manifolds, manifolds + n, [&key](const btPersistentManifold* x, const btPersistentManifold* y) {
      const bool x_empty = x->getNumContacts() == 0, y_empty = y->getNumContacts() == 0;
      if (x_empty || y_empty) return !x_empty && y_empty;
      return key(x) < key(y);
    });
    for (int i = 0; i < n; ++i) manifolds[i]->m_index1a = i;  // Bullet's own back-index
  }
};

// Hits still open, by body pair: the index into ledger.hits.
using BodyKey = std::tuple<int, int, int>;
using OpenHits = std::map<std::pair<BodyKey, BodyKey>, size_t>;

// A contact manifold's points as the world held them after a step, by the
// bodies and the compound children they join.
struct SavedManifold {
  BodyRef a, b;
  std::vector<btManifoldPoint> points;
};

// The same point seen from the other body: what a manifold holds when the
// rebuilt world pairs its bodies the other way round.
btManifoldPoint Swapped(const btManifoldPoint& p) {
  btManifoldPoint s = p;
  std::swap(s.m_localPointA, s.m_localPointB);
  std::swap(s.m_positionWorldOnA, s.m_positionWorldOnB);
  std::swap(s.m_partId0, s.m_partId1);
  std::swap(s.m_index0, s.m_index1);
  s.m_normalWorldOnB = -p.m_normalWorldOnB;
  s.m_lateralFrictionDir1 = -p.m_lateralFrictionDir1;
  s.m_lateralFrictionDir2 = -p.m_lateralFrictionDir2;
  return s;
}

}  // namespace

struct Model::Impl {
  ArenaDef def;
  int steps_per_tick = 20;
  std::array<std::shared_ptr<const Blueprint>, 2> blueprints;  // one for boxers of one model
  std::array<Eigen::Isometry3d, 2> X_WB0;                       // start pose of each root link
  std::vector<std::shared_ptr<bullet::CompoundShape>> prop_shapes;
  std::unique_ptr<btStaticPlaneShape> floor_shape;
};

struct ArenaState::Impl {
  std::shared_ptr<const Model> model;
  std::int64_t steps = 0;
  bool failed = false;
  std::string failure;
  double step_impulse = 0.0;
  struct Robot {
    // Bullet's own coordinates, bit for bit: the base CoM and orientation,
    // their velocities, and the joints by Bullet link.
    btVector3 base_position{0, 0, 0};
    btQuaternion world_to_base = btQuaternion::getIdentity();
    btVector3 base_velocity{0, 0, 0}, base_omega{0, 0, 0};
    std::vector<btScalar> q, qdot;
    std::optional<Servo> servo;
    RobotState state;
    RobotStats stats;
    std::vector<double> dof_contact_t;
  };
  std::array<Robot, 2> robots;
  struct Prop {
    btTransform pose = btTransform::getIdentity();
    btVector3 velocity{0, 0, 0}, omega{0, 0, 0};
    PropState state;
  };
  std::vector<Prop> props;
  ContactLedger ledger;
  OpenHits open_hits;
  std::vector<SavedManifold> manifolds;
};

struct Arena::Impl {
  std::shared_ptr<const Model> compiled;
  const ArenaDef* def = nullptr;  // the Model's
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<DriveSolver> solver;
  std::unique_ptr<CanonicalWorld> world;
  std::unique_ptr<btRigidBody> floor;
  std::array<BulletRobot, 2> robots;
  std::vector<BulletProp> props;
  ContactLedger ledger;
  std::int64_t steps = 0;
  bool failed = false;
  std::string failure;
  double step_impulse = 0.0;
  OpenHits open_hits;

  const Model::Impl& mi() const { return *compiled->impl_; }
  double time_s() const { return static_cast<double>(steps) * def->physics.step_s; }

  // The world and its bodies at the Model's start, and its teardown.
  void BuildWorld();
  void DestroyWorld();
  void BuildRobotBody(int r);
  void BuildPropBody(int p);
  // The state as a value, and the world rebuilt from one.
  ArenaState Capture() const;
  void Apply(const ArenaState::Impl& saved);

  void ReadRobotState(BulletRobot& robot);
  void ReadPropState(BulletProp& prop);
  void RecordContacts();
  void UpdateHits();
  void EndImpact(Hit* hit, bool previous, double approach_speed);
  void FinishImpact(Hit* hit);
  void UpdateStats(double t);
  // Linear momentum (kg m/s) of a robot (whole) or of the rigid body of one
  // of its links, or of a prop, from the state now or at the step's start.
  Eigen::Vector3d Momentum(const BodyRef& body, bool whole, bool previous) const;
  std::string CheckBlowUp(double t) const;
  BodyRef RefOf(const btCollisionObject* object) const;
  Eigen::Vector3d VelocityAt(const BodyRef& body, const Eigen::Vector3d& p_W, bool previous) const;
  HitSideMotion SideMotion(const BodyRef& side, const Eigen::Vector3d& p_W) const;

  static void TickCallback(btDynamicsWorld* world, btScalar) {
    static_cast<Impl*>(world->getWorldUserInfo())->RecordContacts();
  }

  ~Impl() { DestroyWorld(); }
};

void Arena::Impl::DestroyWorld() {
  if (!world) return;
  // Bullet keeps raw pointers: take everything out before it is destroyed.
  for (auto& robot : robots) {
    if (robot.drive) world->removeMultiBodyConstraint(robot.drive.get());
    for (auto& c : robot.limits) world->removeMultiBodyConstraint(c.get());
    for (auto& c : robot.colliders) world->removeCollisionObject(c.get());
    if (robot.multibody) world->removeMultiBody(robot.multibody.get());
    robot.drive.reset();
    robot.limits.clear();
    robot.colliders.clear();
    robot.multibody.reset();
  }
  for (auto& prop : props) world->removeRigidBody(prop.body.get());
  props.clear();
  if (floor) world->removeRigidBody(floor.get());
  floor.reset();
  world.reset();
  solver.reset();
  broadphase.reset();
  dispatcher.reset();
  collision_config.reset();
}

void Arena::Impl::BuildWorld() {
  const PhysicsDef& physics = def->physics;
  collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<DriveSolver>();
  world = std::make_unique<CanonicalWorld>(dispatcher.get(), broadphase.get(), solver.get(), collision_config.get());
  world->getDispatchInfo().m_deterministicOverlappingPairs = true;
  world->setGravity(btVector3(0, 0, -physics.gravity_m_s2));
  world->getSolverInfo().m_numIterations = physics.solver_iterations;
  // A blow between the robots (or on a prop) is solved to convergence: at
  // the default 10 iterations a kick's 1 ms impact impulse came out 23% above
  // its converged value (50 iterations, or a 0.25 ms step).
  solver->SetImpactIterations(physics.impact_solver_iterations, [](const btPersistentManifold& manifold) {
    const int a = manifold.getBody0()->getUserIndex(), b = manifold.getBody1()->getUserIndex();
    if (a == kUserFloor || b == kUserFloor) return false;
    return a == kUserProp || b == kUserProp ||
           manifold.getBody0()->getUserIndex2() != manifold.getBody1()->getUserIndex2();
  });
  world->setInternalTickCallback(&Impl::TickCallback, this, /*isPreTick=*/false);

  btRigidBody::btRigidBodyConstructionInfo floor_info(0.0, nullptr, mi().floor_shape.get());
  floor_info.m_friction = physics.friction;
  floor_info.m_restitution = physics.restitution;
  floor = std::make_unique<btRigidBody>(floor_info);
  floor->setUserIndex(kUserFloor);
  // Friction anchors on every floor contact: the friction rows also undo the
  // tangential drift of the contact point since it was made, so that a
  // standing sole does not creep under the solver's inexact static friction.
  floor->setCollisionFlags(floor->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  world->addRigidBody(floor.get());
  for (int r = 0; r < 2; ++r) BuildRobotBody(r);
  for (int p = 0; p < static_cast<int>(def->props.size()); ++p) BuildPropBody(p);
}

void Arena::Impl::BuildRobotBody(int r) {
  BulletRobot& robot = robots[At(r)];
  const Blueprint& bp = *mi().blueprints[At(r)];
  const robots::RobotModel& model = *bp.model;
  const auto& bodies = bp.bodies.bodies;
  const robots::RigidBody& base = bodies[0];
  const int num_links = static_cast<int>(bodies.size()) - 1;

  robot.multibody = std::make_unique<btMultiBody>(num_links, base.mass_kg, ToBt(base.principal_moments),
                                                  /*fixedBase=*/false, /*canSleep=*/false);
  btMultiBody* mb = robot.multibody.get();
  // A btMultiBody link frame is the body's principal inertial frame; joint
  // pivots and axes are expressed in it.
  for (int b = 1; b <= num_links; ++b) {
    const robots::RigidBody& body = bodies[At(b)];
    const robots::RigidBody& parent = bodies[At(body.parent_body)];
    const robots::Joint& joint = model.joint(model.link(body.link).parent_joint);
    const Eigen::Isometry3d X_PJ = bp.bodies.X_BL[At(joint.parent_link)] * joint.X_PJ;
    const Eigen::Isometry3d X_IpJ = parent.X_LI.inverse() * X_PJ;   // joint in parent inertial
    const Eigen::Isometry3d X_IcL = body.X_LI.inverse();            // child link in child inertial
    const Eigen::Matrix3d R_child_parent = X_IcL.linear() * X_IpJ.linear().transpose();
    mb->setupRevolute(b - 1, body.mass_kg, ToBt(body.principal_moments), body.parent_body - 1,
                      ToBtQuaternion(R_child_parent), ToBt(Eigen::Vector3d(X_IcL.linear() * joint.axis_J)),
                      ToBt(Eigen::Vector3d(X_IpJ.translation())),
                      ToBt(Eigen::Vector3d(-X_IcL.translation())),
                      /*disableParentCollision=*/true);
    // Nao's clusters of tiny links (hip, shoulder) explode when a link may
    // touch its ancestors: filter every ancestor, keep other self-contacts.
    mb->getLink(b - 1).m_flags |= BT_MULTIBODYLINKFLAGS_DISABLE_ALL_PARENT_COLLISION;
  }
  mb->finalizeMultiDof();
  mb->setHasSelfCollision(true);
  // Bullet's default damping (0.04) eats momentum; the Nao has none modelled.
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setUseGyroTerm(true);
  // Bullet silently clamps joint speeds at 100 rad/s, which would hide a
  // blow-up; our own check (physics.max_joint_speed_rad_s) stops the run.
  mb->setMaxCoordinateVelocity(1e4);
  mb->setBaseWorldTransform(ToBt(mi().X_WB0[At(r)] * base.X_LI));
  const Eigen::VectorXd& q0 = def->boxers[At(r)].q0;
  for (int d = 0; d < model.num_dofs(); ++d) mb->setJointPos(bp.bt_link_of_dof[At(d)], q0[d]);
  world->addMultiBody(mb);

  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  mb->forwardKinematics(scratch_q, scratch_v);
  for (int b = 0; b <= num_links; ++b) {
    if (!bp.shapes[At(b)]) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(mb, b - 1);
    collider->setCollisionShape(bp.shapes[At(b)]->get());
    collider->setFriction(def->physics.friction);
    collider->setRestitution(def->physics.restitution);
    if (!bp.IsFoot(bodies[At(b)].link)) {
      collider->setContactStiffnessAndDamping(def->physics.contact_stiffness_n_m, def->physics.contact_damping_n_s_m);
    }
    collider->setUserIndex(kUserRobot);
    collider->setUserIndex2(r);
    collider->setUserIndex3(bodies[At(b)].link);
    const btTransform X_WI = b == 0 ? mb->getBaseWorldTransform() : mb->getLink(b - 1).m_cachedWorldTransform;
    collider->setWorldTransform(X_WI);
    world->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                              btBroadphaseProxy::AllFilter);
    if (b == 0) {
      mb->setBaseCollider(collider.get());
    } else {
      mb->getLink(b - 1).m_collider = collider.get();
    }
    robot.colliders.push_back(std::move(collider));
  }
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);

  for (int d = 0; d < model.num_dofs(); ++d) {
    const robots::Joint& j = model.dof_joint(d);
    auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(mb, bp.bt_link_of_dof[At(d)], j.lower_rad, j.upper_rad);
    world->addMultiBodyConstraint(limit.get());
    robot.limits.push_back(std::move(limit));
  }
  robot.drive = std::make_unique<JointDriveConstraint>(mb, bp.drives);
  world->addMultiBodyConstraint(robot.drive.get());
  solver->AddDrive(robot.drive.get());
}

void Arena::Impl::BuildPropBody(int p) {
  const PropDef& prop_def = def->props[At(p)];
  BulletProp prop;
  prop.name = prop_def.name;
  btCompoundShape* shape = mi().prop_shapes[At(p)]->get();
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(prop_def.mass_kg, inertia);
  prop.motion = std::make_unique<btDefaultMotionState>(ToBt(prop_def.X_WP));
  btRigidBody::btRigidBodyConstructionInfo info(prop_def.mass_kg, prop.motion.get(), shape, inertia);
  info.m_friction = def->physics.friction;
  info.m_restitution = def->physics.restitution;
  prop.body = std::make_unique<btRigidBody>(info);
  prop.body->setActivationState(DISABLE_DEACTIVATION);
  prop.body->setUserIndex(kUserProp);
  prop.body->setUserIndex2(p);
  prop.body->setUserIndex3(-1);
  if (!prop_def.gravity) prop.body->setFlags(prop.body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  world->addRigidBody(prop.body.get());
  if (!prop_def.gravity) prop.body->setGravity(btVector3(0, 0, 0));
  prop.body->setLinearVelocity(ToBt(prop_def.v_WP));
  props.push_back(std::move(prop));
}

ArenaState Arena::Impl::Capture() const {
  auto s = std::make_shared<ArenaState::Impl>();
  s->model = compiled;
  s->steps = steps;
  s->failed = failed;
  s->failure = failure;
  s->step_impulse = step_impulse;
  for (int r = 0; r < 2; ++r) {
    const BulletRobot& robot = robots[At(r)];
    const btMultiBody& mb = *robot.multibody;
    ArenaState::Impl::Robot& out = s->robots[At(r)];
    out.base_position = mb.getBasePos();
    out.world_to_base = mb.getWorldToBaseRot();
    out.base_velocity = mb.getBaseVel();
    out.base_omega = mb.getBaseOmega();
    for (int l = 0; l < mb.getNumLinks(); ++l) {
      out.q.push_back(mb.getJointPos(l));
      out.qdot.push_back(mb.getJointVel(l));
    }
    out.servo = robot.servo;
    out.state = robot.state;
    out.stats = robot.stats;
    out.dof_contact_t = robot.dof_contact_t;
  }
  for (const BulletProp& prop : props) {
    s->props.push_back({prop.body->getWorldTransform(), prop.body->getLinearVelocity(),
                        prop.body->getAngularVelocity(), prop.state});
  }
  s->ledger = ledger;
  s->open_hits = open_hits;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    SavedManifold saved{RefOf(manifold->getBody0()), RefOf(manifold->getBody1()), {}};
    for (int i = 0; i < manifold->getNumContacts(); ++i) saved.points.push_back(manifold->getContactPoint(i));
    s->manifolds.push_back(std::move(saved));
  }
  ArenaState state;
  state.impl_ = std::move(s);
  return state;
}

void Arena::Impl::Apply(const ArenaState::Impl& saved) {
  DestroyWorld();
  BuildWorld();
  steps = saved.steps;
  failed = saved.failed;
  failure = saved.failure;
  step_impulse = saved.step_impulse;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  for (int r = 0; r < 2; ++r) {
    BulletRobot& robot = robots[At(r)];
    const ArenaState::Impl::Robot& in = saved.robots[At(r)];
    btMultiBody& mb = *robot.multibody;
    mb.setBasePos(in.base_position);
    mb.setWorldToBaseRot(in.world_to_base);
    mb.setBaseVel(in.base_velocity);
    mb.setBaseOmega(in.base_omega);
    for (int l = 0; l < mb.getNumLinks(); ++l) {
      mb.setJointPos(l, in.q[At(l)]);
      mb.setJointVel(l, in.qdot[At(l)]);
    }
    mb.forwardKinematics(scratch_q, scratch_v);
    mb.updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
    robot.servo = in.servo;
    robot.state = in.state;
    robot.previous = in.state;
    robot.stats = in.stats;
    robot.dof_contact_t = in.dof_contact_t;
  }
  for (size_t p = 0; p < props.size(); ++p) {
    const ArenaState::Impl::Prop& in = saved.props[p];
    btRigidBody& body = *props[p].body;
    body.setWorldTransform(in.pose);
    body.setInterpolationWorldTransform(in.pose);
    props[p].motion->setWorldTransform(in.pose);
    body.setLinearVelocity(in.velocity);
    body.setAngularVelocity(in.omega);
    body.setInterpolationLinearVelocity(in.velocity);
    body.setInterpolationAngularVelocity(in.omega);
    props[p].state = in.state;
    props[p].previous = in.state;
  }
  ledger = saved.ledger;
  open_hits = saved.open_hits;

  // The contact points, with their warm-start impulses and friction anchors:
  // a collision pass makes the manifolds (Bullet's collision algorithms own
  // them), then each takes the saved points of its bodies' compound
  // children. Deterministic: the same saved state gives the same world.
  world->performDiscreteCollisionDetection();
  using ChildKey = std::tuple<int, int, int, int, int, int, int, int>;
  auto child_key = [](const BodyRef& a, const BodyRef& b, const btManifoldPoint& p) {
    return ChildKey(static_cast<int>(a.kind), a.index, a.link, p.m_index0, static_cast<int>(b.kind), b.index,
                    b.link, p.m_index1);
  };
  std::map<ChildKey, std::vector<btManifoldPoint>> by_child;
  for (const SavedManifold& m : saved.manifolds) {
    for (const btManifoldPoint& p : m.points) by_child[child_key(m.a, m.b, p)].push_back(p);
  }
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    const BodyRef a = RefOf(manifold->getBody0()), b = RefOf(manifold->getBody1());
    const btManifoldPoint& fresh = manifold->getContactPoint(0);
    std::vector<btManifoldPoint> points;
    if (auto it = by_child.find(child_key(a, b, fresh)); it != by_child.end()) {
      points = it->second;
    } else if (auto swapped = by_child.find(child_key(b, a, Swapped(fresh))); swapped != by_child.end()) {
      for (const btManifoldPoint& p : swapped->second) points.push_back(Swapped(p));
    }
    // Unmatched: a manifold the saved world makes in its next collision
    // pass, from no points.
    manifold->clearManifold();
    for (const btManifoldPoint& p : points) manifold->addManifoldPoint(p);
  }
  world->SortManifolds();
}

void Arena::Impl::ReadRobotState(BulletRobot& robot) {
  const btMultiBody& mb = *robot.multibody;
  const robots::RobotModel& model = *robot.model;
  RobotState& s = robot.state;
  const Eigen::Isometry3d X_WI = FromBt(mb.getBaseWorldTransform());
  s.X_WB = X_WI * robot.bp->bodies.bodies[0].X_LI.inverse();
  s.w_WB = FromBt(mb.getBaseOmega());
  // Bullet's base velocity is that of the base CoM; ours is the root origin's.
  s.v_WB = FromBt(mb.getBaseVel()) + s.w_WB.cross(s.X_WB.translation() - X_WI.translation());
  s.q.resize(model.num_dofs());
  s.qdot.resize(model.num_dofs());
  for (int d = 0; d < model.num_dofs(); ++d) {
    s.q[d] = mb.getJointPos(robot.bp->bt_link_of_dof[At(d)]);
    s.qdot[d] = mb.getJointVel(robot.bp->bt_link_of_dof[At(d)]);
  }
  robots::ForwardKinematics(model, s.X_WB, s.q, &s.kin);
}

void Arena::Impl::ReadPropState(BulletProp& prop) {
  prop.state.X_WP = FromBt(prop.body->getWorldTransform());
  prop.state.v_WP = FromBt(prop.body->getLinearVelocity());
  prop.state.w_WP = FromBt(prop.body->getAngularVelocity());
}

BodyRef Arena::Impl::RefOf(const btCollisionObject* object) const {
  BodyRef ref;
  switch (object->getUserIndex()) {
    case kUserRobot:
      ref.kind = BodyRef::Kind::kRobot;
      break;
    case kUserProp:
      ref.kind = BodyRef::Kind::kProp;
      break;
    default:
      ref.kind = BodyRef::Kind::kFloor;
      return ref;
  }
  ref.index = object->getUserIndex2();
  ref.link = object->getUserIndex3();
  return ref;
}

// Runs inside Bullet's step, after the solver: m_appliedImpulse holds this
// step's impulses now (read later, a multi-substep step loses most of them).
void Arena::Impl::RecordContacts() {
  ledger.robot_contacts.clear();
  ledger.floor_contacts.clear();
  for (auto& robot : robots) robot.touched_links.clear();
  const int manifolds = dispatcher->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const BodyRef a = RefOf(manifold->getBody0());
    const BodyRef b = RefOf(manifold->getBody1());
    // Self-contacts of one robot are neither hits nor floor support, but they
    // back-drive joints as any contact does.
    const bool self_contact =
        a.kind == BodyRef::Kind::kRobot && b.kind == BodyRef::Kind::kRobot && a.index == b.index;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& pt = manifold->getContactPoint(i);
      // Touching or pushed by the solver; manifold points within the
      // breaking threshold but apart and idle are not contacts.
      if (pt.getDistance() > 0.0 && pt.getAppliedImpulse() <= 0.0) continue;
      if (self_contact) {
        robots[At(a.index)].touched_links.push_back(a.link);
        robots[At(a.index)].touched_links.push_back(b.link);
        continue;
      }
      ContactPoint c;
      c.a = a;
      c.b = b;
      c.p_W = 0.5 * (FromBt(pt.getPositionWorldOnA()) + FromBt(pt.getPositionWorldOnB()));
      c.n_W = FromBt(pt.m_normalWorldOnB);
      c.distance_m = pt.getDistance();
      c.normal_impulse_n_s = pt.getAppliedImpulse();
      c.impulse_on_a_W = c.n_W * pt.getAppliedImpulse() +
                         FromBt(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                         FromBt(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2;
      if (a.kind == BodyRef::Kind::kFloor || b.kind == BodyRef::Kind::kFloor) {
        ledger.floor_contacts.push_back(c);
        // Standing on its feet is not contact; anything else on the floor
        // (a hand, a knee: a fall) back-drives its limb.
        const BodyRef& side = a.kind == BodyRef::Kind::kFloor ? b : a;
        if (side.kind == BodyRef::Kind::kRobot && !robots[At(side.index)].bp->IsFoot(side.link)) {
          robots[At(side.index)].touched_links.push_back(side.link);
        }
      } else {
        ledger.robot_contacts.push_back(c);
        for (const BodyRef* side : {&a, &b}) {
          if (side->kind == BodyRef::Kind::kRobot) robots[At(side->index)].touched_links.push_back(side->link);
        }
      }
    }
  }
}

Eigen::Vector3d Arena::Impl::VelocityAt(const BodyRef& body, const Eigen::Vector3d& p_W,
                                        bool previous) const {
  if (body.kind == BodyRef::Kind::kRobot) {
    const BulletRobot& robot = robots[At(body.index)];
    const RobotState& s = previous ? robot.previous : robot.state;
    const Eigen::Vector3d p_L = s.kin.X_WL[At(body.link)].inverse() * p_W;
    return robots::PointVelocity(*robot.model, s.kin, body.link, p_L, s.v_WB, s.w_WB, s.qdot);
  }
  if (body.kind == BodyRef::Kind::kProp) {
    const PropState& s = previous ? props[At(body.index)].previous : props[At(body.index)].state;
    return s.v_WP + s.w_WP.cross(p_W - s.X_WP.translation());
  }
  return Eigen::Vector3d::Zero();
}

HitSideMotion Arena::Impl::SideMotion(const BodyRef& side, const Eigen::Vector3d& p_W) const {
  HitSideMotion m;
  if (side.kind == BodyRef::Kind::kProp) {
    const PropState& p = props[At(side.index)].previous;
    m.point_speed_m_s = p.v_WP.norm();
    m.limb_momentum_W = p.v_WP * props[At(side.index)].body->getMass();
    m.body_momentum_W = m.limb_momentum_W;
    m.link_momentum_W = m.limb_momentum_W;
    return m;
  }
  if (side.kind != BodyRef::Kind::kRobot) return m;
  m.link_momentum_W = Momentum(side, false, true);
  const BulletRobot& robot = robots[At(side.index)];
  const RobotState& state = robot.previous;
  std::vector<int> all(robot.model->links().size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  m.body_momentum_W =
      robots::LinearMomentum(*robot.model, state.kin, all, state.v_WB, state.w_WB, state.qdot);
  for (robots::LimbId id : robots::kAllLimbs) {
    const robots::Limb& limb = robot.model->limb(id);
    if (std::find(limb.links.begin(), limb.links.end(), side.link) == limb.links.end()) continue;
    m.limb = limb.name;
    m.point_speed_m_s = robots::PointVelocity(*robot.model, state.kin, limb.tip_link, Eigen::Vector3d::Zero(),
                                              state.v_WB, state.w_WB, state.qdot)
                            .norm();
    m.limb_momentum_W = robots::LinearMomentum(*robot.model, state.kin, limb.links, state.v_WB,
                                               state.w_WB, state.qdot);
    return m;
  }
  // Not a limb (e.g. the torso): the contact point and the whole robot.
  m.point_speed_m_s = VelocityAt(side, p_W, true).norm();
  m.limb_momentum_W = m.body_momentum_W;
  return m;
}

Eigen::Vector3d Arena::Impl::Momentum(const BodyRef& body, bool whole, bool previous) const {
  if (body.kind == BodyRef::Kind::kProp) {
    const BulletProp& prop = props[At(body.index)];
    return (previous ? prop.previous : prop.state).v_WP * prop.body->getMass();
  }
  if (body.kind != BodyRef::Kind::kRobot) return Eigen::Vector3d::Zero();
  const BulletRobot& robot = robots[At(body.index)];
  const RobotState& s = previous ? robot.previous : robot.state;
  std::vector<int> links;
  if (whole) {
    links.resize(robot.model->links().size());
    for (size_t i = 0; i < links.size(); ++i) links[i] = static_cast<int>(i);
  } else {
    // The struck link with what is merged into it (a fist frame, a sole).
    const robots::RigidBodies& rb = robot.bp->bodies;
    links = rb.bodies[At(rb.body_of_link[At(body.link)])].links;
  }
  return robots::LinearMomentum(*robot.model, s.kin, links, s.v_WB, s.w_WB, s.qdot);
}

void Arena::Impl::EndImpact(Hit* hit, bool previous, double approach_speed) {
  hit->in_impact = false;
  hit->approach_speed_end_m_s = approach_speed;
  for (auto [side, motion] : {std::pair{&hit->striker, &hit->striker_motion}, std::pair{&hit->struck, &hit->struck_motion}}) {
    motion->body_momentum_change_W = Momentum(*side, true, previous) - motion->body_momentum_W;
    motion->link_momentum_change_W = Momentum(*side, false, previous) - motion->link_momentum_W;
  }
}

void Arena::Impl::FinishImpact(Hit* hit) {
  // Over a baseline cut short by the end of the contact, the mean is over
  // what was seen (none: no push).
  if (hit->baseline_s > 0.0) hit->push_force_W *= kPushBaseline_s / hit->baseline_s;
  hit->impact_final = true;
  hit->impact_impulse_W = hit->impact_raw_impulse_W - hit->push_force_W * hit->impact_duration_s;
}

void Arena::Impl::UpdateHits() {
  const double t = time_s();
  const double dt = def->physics.step_s;
  auto key_of = [](const BodyRef& r) {
    return std::tuple<int, int, int>(static_cast<int>(r.kind), r.index, r.link);
  };
  // Group this step's points by body pair, (a, b) ordered.
  struct PairContact {
    BodyRef a, b;
    Eigen::Vector3d impulse_on_a = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  // from b towards a
    int points = 0;
  };
  std::map<std::pair<std::tuple<int, int, int>, std::tuple<int, int, int>>, PairContact> pairs;
  step_impulse = 0.0;
  for (const ContactPoint& c : ledger.robot_contacts) {
    const bool swap = key_of(c.b) < key_of(c.a);
    const BodyRef& a = swap ? c.b : c.a;
    const BodyRef& b = swap ? c.a : c.b;
    PairContact& pc = pairs[{key_of(a), key_of(b)}];
    pc.a = a;
    pc.b = b;
    pc.impulse_on_a += swap ? Eigen::Vector3d(-c.impulse_on_a_W) : c.impulse_on_a_W;
    pc.p_W += c.p_W;
    pc.n_W += swap ? Eigen::Vector3d(-c.n_W) : c.n_W;
    ++pc.points;
  }
  for (auto& [key, pc] : pairs) {
    pc.p_W /= pc.points;
    if (pc.n_W.norm() > 0) pc.n_W.normalize();
    auto open = open_hits.find(key);
    if (open == open_hits.end()) {
      Hit hit;
      hit.t_start_s = t - dt;  // the step that ends at t
      hit.p_first_W = pc.p_W;
      // Striker: the body moving faster towards the other along the normal.
      const double a_towards_b = VelocityAt(pc.a, pc.p_W, true).dot(-pc.n_W);
      const double b_towards_a = VelocityAt(pc.b, pc.p_W, true).dot(pc.n_W);
      const bool a_strikes = a_towards_b >= b_towards_a;
      hit.striker = a_strikes ? pc.a : pc.b;
      hit.struck = a_strikes ? pc.b : pc.a;
      hit.n_first_W = a_strikes ? Eigen::Vector3d(-pc.n_W) : pc.n_W;
      hit.closing_speed_m_s =
          (VelocityAt(hit.striker, pc.p_W, true) - VelocityAt(hit.struck, pc.p_W, true)).dot(hit.n_first_W);
      hit.striker_motion = SideMotion(hit.striker, pc.p_W);
      hit.struck_motion = SideMotion(hit.struck, pc.p_W);
      ledger.hits.push_back(hit);
      open = open_hits.emplace(key, ledger.hits.size() - 1).first;
    }
    Hit& hit = ledger.hits[open->second];
    const Eigen::Vector3d impulse = hit.struck == pc.a ? pc.impulse_on_a : Eigen::Vector3d(-pc.impulse_on_a);
    hit.impulse_W += impulse;
    hit.steps += 1;
    hit.duration_s = hit.steps * dt;
    hit.peak_force_n = std::max(hit.peak_force_n, impulse.norm() / dt);
    for (size_t w = 0; w < std::size(kImpulseWindows_s); ++w) {
      if (hit.duration_s <= kImpulseWindows_s[w] + 0.5 * dt) hit.window_impulse_W[w] += impulse;
    }
    if (!hit.in_impact && !hit.impact_final) {
      // The push baseline after the impact.
      hit.push_force_W += impulse / kPushBaseline_s;
      hit.baseline_s += dt;
      if (hit.baseline_s >= kPushBaseline_s - 0.5 * dt) FinishImpact(&hit);
    }
    if (hit.in_impact) {
      hit.impact_raw_impulse_W += impulse;
      hit.impact_impulse_W = hit.impact_raw_impulse_W;
      hit.impact_steps += 1;
      hit.impact_duration_s = hit.duration_s;
      const Eigen::Vector3d n_into_struck = hit.struck == pc.a ? pc.n_W : Eigen::Vector3d(-pc.n_W);
      const double approach =
          (VelocityAt(hit.striker, pc.p_W, false) - VelocityAt(hit.struck, pc.p_W, false)).dot(n_into_struck);
      const bool stopped =
          approach <= std::max(kImpactEndFraction * hit.closing_speed_m_s, kImpactEndSpeed_m_s);
      if (stopped || hit.duration_s >= kImpactCap_s - 0.5 * dt) EndImpact(&hit, false, approach);
    }
    step_impulse += pc.impulse_on_a.norm();
  }
  // Hits whose pair is no longer in contact end here; an impact still open
  // ends with its last contact step (the state at the start of this one).
  for (auto it = open_hits.begin(); it != open_hits.end();) {
    if (pairs.count(it->first) == 0) {
      Hit& hit = ledger.hits[it->second];
      hit.open = false;
      if (hit.in_impact) EndImpact(&hit, true, 0.0);
      if (!hit.impact_final) FinishImpact(&hit);
      it = open_hits.erase(it);
    } else {
      ++it;
    }
  }
  if (def->keep_contact_log && !ledger.robot_contacts.empty()) {
    ledger.log.push_back({steps, t, ledger.robot_contacts});
  }
}

namespace {

// Where the torso's z axis leans, in a heading frame (forward, left, up).
std::string FallDirection(const Eigen::Matrix3d& heading, const Eigen::Isometry3d& X_WB) {
  const Eigen::Vector3d up = X_WB.linear().col(2);
  const double f = up.dot(heading.col(0)), l = up.dot(heading.col(1));
  if (std::abs(f) >= std::abs(l)) return f >= 0.0 ? "front" : "back";
  return l >= 0.0 ? "left" : "right";
}

}  // namespace

void Arena::Impl::UpdateStats(double t) {
  for (int r = 0; r < 2; ++r) {
    BulletRobot& robot = robots[At(r)];
    RobotStats& st = robot.stats;
    const double height = robot.state.X_WB.translation().z();
    const double tilt = std::acos(std::clamp(robot.state.X_WB.linear()(2, 2), -1.0, 1.0));
    st.min_torso_height_m = std::min(st.min_torso_height_m, height);
    st.max_tilt_rad = std::max(st.max_tilt_rad, tilt);
    if (!st.fell && (height < kFallHeightFraction * st.start_torso_height_m || tilt > kFallTiltRad)) {
      st.fell = true;
      st.fell_at_s = t;
      st.fell_toward = FallDirection(compiled->start_heading(r), robot.state.X_WB);
    }
    if (st.first_floor_link < 0) {
      for (const ContactPoint& c : ledger.floor_contacts) {
        const BodyRef& side = c.a.kind == BodyRef::Kind::kRobot ? c.a : c.b;
        if (side.kind != BodyRef::Kind::kRobot || side.index != r || robot.bp->IsFoot(side.link)) continue;
        st.first_floor_link = side.link;
        st.first_floor_link_at_s = t;
        break;
      }
    }
    for (int link : robot.touched_links) {
      for (int d : robot.bp->dofs_above_link[At(link)]) robot.dof_contact_t[At(d)] = t;
    }
    for (int d = 0; d < robot.model->num_dofs(); ++d) {
      const double speed = std::abs(robot.state.qdot[d]);
      const double ratio = speed / robot.servo->limit_rad_s()[d];
      const std::string& name = robot.model->dof_name(d);
      if (t - robot.dof_contact_t[At(d)] <= kBackdriveSettle_s) {
        if (speed > st.max_backdriven_rad_s) {
          st.max_backdriven_rad_s = speed;
          st.max_backdriven_joint = name;
        }
        if (ratio > st.max_backdriven_ratio) {
          st.max_backdriven_ratio = ratio;
          st.max_backdriven_ratio_joint = name;
        }
        continue;
      }
      if (speed > st.max_joint_speed_rad_s) {
        st.max_joint_speed_rad_s = speed;
        st.max_joint = name;
        st.max_joint_speed_at_s = t;
      }
      if (ratio > st.max_speed_ratio) {
        st.max_speed_ratio = ratio;
        st.max_speed_ratio_joint = name;
      }
    }
  }
}

std::string Arena::Impl::CheckBlowUp(double t) const {
  const double limit = def->physics.max_link_speed_m_s;
  for (const BulletRobot& robot : robots) {
    const RobotState& s = robot.state;
    const robots::RobotModel& model = *robot.model;
    auto where = [&](int link) {
      return "physics blow-up at t = " + FormatTime(t) + " s: robot '" + robot.name + "' link '" +
             model.link(link).name + "'";
    };
    if (!s.X_WB.matrix().allFinite() || !s.v_WB.allFinite() || !s.w_WB.allFinite()) {
      return where(0) + " has a non-finite pose or velocity";
    }
    for (int d = 0; d < model.num_dofs(); ++d) {
      if (!std::isfinite(s.q[d]) || !std::isfinite(s.qdot[d])) {
        return where(model.dof_joint(d).child_link) + ": joint '" + model.dof_name(d) +
               "' is not finite";
      }
      if (std::abs(s.qdot[d]) > def->physics.max_joint_speed_rad_s) {
        std::ostringstream os;
        os.precision(3);
        os << where(model.dof_joint(d).child_link) << ": joint '" << model.dof_name(d)
           << "' turns at " << std::abs(s.qdot[d])
           << " rad/s (limit physics.max_joint_speed_rad_s = " << def->physics.max_joint_speed_rad_s
           << ")";
        return os.str();
      }
    }
    for (const robots::RigidBody& body : robot.bp->bodies.bodies) {
      const double speed = robots::PointVelocity(model, s.kin, body.link, body.X_LI.translation(),
                                                 s.v_WB, s.w_WB, s.qdot)
                               .norm();
      if (!(speed <= limit)) {
        std::ostringstream os;
        os.precision(3);
        os << where(body.link) << " moves at " << speed << " m/s (limit physics.max_link_speed_m_s = "
           << limit << ")";
        return os.str();
      }
    }
  }
  for (const BulletProp& prop : props) {
    const double speed = prop.state.v_WP.norm();
    if (!prop.state.X_WP.matrix().allFinite() || !(speed <= limit)) {
      return "physics blow-up at t = " + FormatTime(t) + " s: prop '" + prop.name +
             "' has a non-finite or absurd velocity";
    }
  }
  return "";
}

const std::vector<input::Field<PhysicsDef>>& PhysicsDef::Fields() {
  static const std::vector<input::Field<PhysicsDef>> fields = {
      {"step_s", &PhysicsDef::step_s, {1e-4, 0.01, false, "s"}},
      {"solver_iterations", &PhysicsDef::solver_iterations, {1, 200, false, ""}},
      {"impact_solver_iterations", &PhysicsDef::impact_solver_iterations, {1, 500, false, ""}},
      {"gravity_m_s2", &PhysicsDef::gravity_m_s2, {0.0, 30.0, false, "m/s^2"}},
      {"friction", &PhysicsDef::friction, {0.0, 5.0, false, ""}},
      {"restitution", &PhysicsDef::restitution, {0.0, 1.0, false, ""}},
      {"contact_stiffness_n_m", &PhysicsDef::contact_stiffness_n_m, {1e3, 1e9, false, "N/m"}},
      {"contact_damping_n_s_m", &PhysicsDef::contact_damping_n_s_m, {1e2, 1e8, false, "N s/m"}},
      {"max_link_speed_m_s", &PhysicsDef::max_link_speed_m_s, {0.0, 1000.0, true, "m/s"}},
      {"max_joint_speed_rad_s", &PhysicsDef::max_joint_speed_rad_s, {0.0, 1000.0, true, "rad/s"}},
  };
  return fields;
}

std::optional<input::InputError> ArenaDef::Check() const {
  if (auto e = input::CheckFields(physics, PhysicsDef::Fields(), "physics")) return e;
  if (auto e = input::CheckFields(servo, ServoDef::Fields(), "servo")) return e;
  if (std::string why = input::OutOfRange(distance_m, kDistanceRange); !why.empty()) {
    return input::InputError("robots.distance_m", why);
  }
  const double ratio = servo.tick_s / physics.step_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1) {
    std::ostringstream os;
    os << "the servo tick (" << servo.tick_s << " s) must be a whole number of physics steps ("
       << physics.step_s << " s)";
    return input::InputError(std::vector<std::string>{"servo.tick_s", "physics.step_s"}, os.str());
  }
  return std::nullopt;
}

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::~Model() = default;

std::shared_ptr<const Model> Model::Compile(const ArenaDef& def) {
  if (const std::optional<input::InputError> e = def.Check()) throw ArenaError(e->fields(), e->reason());
  const int steps_per_tick = static_cast<int>(std::lround(def.servo.tick_s / def.physics.step_s));
  for (const BoxerDef& boxer : def.boxers) {
    // A caller's mistake, not the input's.
    if (boxer.model == nullptr) throw std::invalid_argument("arena: boxer '" + boxer.name + "' has no model");
    if (boxer.q0.size() != boxer.model->num_dofs()) {
      throw std::invalid_argument("arena: boxer '" + boxer.name + "': start configuration has " +
                                  std::to_string(boxer.q0.size()) + " values, the model " +
                                  std::to_string(boxer.model->num_dofs()) + " dofs");
    }
  }
  std::shared_ptr<Model> model(new Model());
  Impl& m = *model->impl_;
  m.def = def;
  m.steps_per_tick = steps_per_tick;
  for (int r = 0; r < 2; ++r) {
    const BoxerDef& boxer = def.boxers[At(r)];
    // Boxers of one model share its compiled bodies and shapes.
    m.blueprints[At(r)] = r == 1 && boxer.model == def.boxers[0].model ? m.blueprints[0] : MakeBlueprint(*boxer.model);
    // Soles on the floor: lift each torso by the depth of its lowest shape.
    robots::Kinematics kin;
    robots::ForwardKinematics(*boxer.model, Eigen::Isometry3d::Identity(), boxer.q0, &kin);
    const robots::Aabb bounds = robots::CollisionBounds(*boxer.model, kin);
    if (!(bounds.min.z() <= bounds.max.z())) {
      throw ArenaError("robots." + boxer.name + ".urdf", "model '" + boxer.model->name() + "' (" +
                       boxer.model->source() + ") has no collision shapes to stand on");
    }
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() << (r == 0 ? 0.0 : def.distance_m), 0.0, -bounds.min.z();
    if (r == 1) X_WB.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.X_WB0[At(r)] = X_WB;
  }
  for (const PropDef& prop : def.props) {
    auto shape = std::make_shared<bullet::CompoundShape>();
    shape->Add(prop.shape, Eigen::Isometry3d::Identity());
    m.prop_shapes.push_back(std::move(shape));
  }
  m.floor_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  return model;
}

const ArenaDef& Model::def() const { return impl_->def; }
int Model::steps_per_tick() const { return impl_->steps_per_tick; }
bool Model::SharesRobotBodies() const { return impl_->blueprints[0] == impl_->blueprints[1]; }
Eigen::Matrix3d Model::start_heading(int r) const {
  Eigen::Vector3d forward = impl_->X_WB0.at(At(r)).linear().col(0);
  forward.z() = 0.0;
  forward.normalize();
  Eigen::Matrix3d heading;
  heading << forward, Eigen::Vector3d::UnitZ().cross(forward), Eigen::Vector3d::UnitZ();
  return heading;
}

ArenaState::ArenaState() = default;
ArenaState::~ArenaState() = default;
ArenaState::ArenaState(const ArenaState&) = default;
ArenaState& ArenaState::operator=(const ArenaState&) = default;

double ArenaState::time_s() const {
  return impl_ ? static_cast<double>(impl_->steps) * impl_->model->def().physics.step_s : 0.0;
}
std::int64_t ArenaState::steps() const { return impl_ ? impl_->steps : 0; }

std::uint64_t ArenaState::Hash() const {
  // FNV-1a over the bits of what the next step reads.
  std::uint64_t h = 14695981039346656037ull;
  auto bytes = [&h](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  auto number = [&bytes](auto x) { bytes(&x, sizeof(x)); };
  auto vec = [&number](const btVector3& v) {
    for (int i = 0; i < 3; ++i) number(v[i]);
  };
  if (!impl_) return h;
  number(impl_->steps);
  for (const ArenaState::Impl::Robot& r : impl_->robots) {
    vec(r.base_position);
    for (int i = 0; i < 4; ++i) number(r.world_to_base[i]);
    vec(r.base_velocity);
    vec(r.base_omega);
    for (btScalar x : r.q) number(x);
    for (btScalar x : r.qdot) number(x);
    const Eigen::VectorXd setpoint = r.servo->Setpoint(time_s());
    for (double x : setpoint) number(x);
  }
  for (const ArenaState::Impl::Prop& p : impl_->props) {
    vec(p.pose.getOrigin());
    vec(p.velocity);
    vec(p.omega);
  }
  number(impl_->ledger.hits.size());
  for (const Hit& hit : impl_->ledger.hits) {
    for (double x : hit.impulse_W) number(x);
  }
  for (const SavedManifold& m : impl_->manifolds) {
    for (const btManifoldPoint& p : m.points) {
      vec(p.m_localPointA);
      vec(p.m_localPointB);
      number(p.m_appliedImpulse);
      number(p.m_appliedImpulseLateral1);
      number(p.m_appliedImpulseLateral2);
    }
  }
  return h;
}

Arena::Arena(const ArenaDef& def) : Arena(Model::Compile(def)) {}

Arena::Arena(std::shared_ptr<const Model> model) : impl_(std::make_unique<Impl>()) {
  if (!model) throw std::invalid_argument("arena: no model");
  Impl& m = *impl_;
  m.compiled = std::move(model);
  m.def = &m.compiled->def();
  m.BuildWorld();
  for (int r = 0; r < 2; ++r) {
    BulletRobot& robot = m.robots[At(r)];
    const BoxerDef& boxer = m.def->boxers[At(r)];
    robot.bp = m.mi().blueprints[At(r)].get();
    robot.model = boxer.model;
    robot.name = boxer.name;
    robot.servo.emplace(*boxer.model, m.def->servo, boxer.q0);
    robot.dof_contact_t.assign(At(boxer.model->num_dofs()), -std::numeric_limits<double>::infinity());
    m.ReadRobotState(robot);
    robot.previous = robot.state;
    robot.stats.start_torso_height_m = robot.state.X_WB.translation().z();
    robot.stats.min_torso_height_m = robot.stats.start_torso_height_m;
  }
  for (BulletProp& prop : m.props) {
    m.ReadPropState(prop);
    prop.previous = prop.state;
  }

  // Refuse a start in which the robots already touch.
  m.world->performDiscreteCollisionDetection();
  m.RecordContacts();
  for (const ContactPoint& c : m.ledger.robot_contacts) {
    if (c.distance_m < 0.0 && c.a.kind == BodyRef::Kind::kRobot && c.b.kind == BodyRef::Kind::kRobot) {
      std::ostringstream os;
      os.precision(3);
      os << "the robots overlap at the start (" << BodyName(c.a) << " touches " << BodyName(c.b) << " at x = "
         << c.p_W.x() << " m, " << -c.distance_m * 1000.0 << " mm deep): increase robots.distance_m or change "
         << "the start poses";
      throw ArenaError(std::vector<std::string>{"robots.distance_m", "robots.red.pose", "robots.blue.pose"}, os.str());
    }
  }
  m.ledger.robot_contacts.clear();
  m.ledger.floor_contacts.clear();
}

Arena::~Arena() = default;

ArenaState Arena::Snapshot() {
  ArenaState state = impl_->Capture();
  impl_->Apply(*state.impl_);
  return state;
}

void Arena::Restore(const ArenaState& state) {
  if (!state.impl_) throw std::invalid_argument("restore: an empty ArenaState (take one with Snapshot())");
  if (state.impl_->model != impl_->compiled) {
    throw std::invalid_argument("restore: the state was taken from an arena of another Model");
  }
  impl_->Apply(*state.impl_);
}

const std::shared_ptr<const Model>& Arena::compiled() const { return impl_->compiled; }

void Arena::CommandPose(int r, const Eigen::VectorXd& q_goal) {
  std::vector<int> dofs(At(model(r).num_dofs()));
  for (size_t i = 0; i < dofs.size(); ++i) dofs[i] = static_cast<int>(i);
  impl_->robots.at(At(r)).servo->SetGoal(dofs, q_goal);
}

void Arena::CommandJoints(int r, const std::vector<int>& dofs, const Eigen::VectorXd& goal) {
  impl_->robots.at(At(r)).servo->SetGoal(dofs, goal);
}

void Arena::CommandTrajectory(int r, robots::JointTrajectory trajectory) {
  impl_->robots.at(At(r)).servo->SetTrajectory(std::move(trajectory));
}

void Arena::ApplyJointTorque(int r, int dof, double torque_n_m) {
  BulletRobot& robot = impl_->robots.at(At(r));
  robot.multibody->addJointTorque(robot.bp->bt_link_of_dof.at(At(dof)), torque_n_m);
}

void Arena::ApplyImpulse(int r, int link, const Eigen::Vector3d& impulse_W) {
  BulletRobot& robot = impl_->robots.at(At(r));
  const int body = robot.bp->bodies.body_of_link.at(At(link));
  // A force held for one step delivers force x dt.
  const btVector3 force = ToBt(Eigen::Vector3d(impulse_W / impl_->def->physics.step_s));
  if (body == 0) {
    robot.multibody->addBaseForce(force);
  } else {
    robot.multibody->addLinkForce(body - 1, force);
  }
}

StepStatus Arena::Step() {
  Impl& m = *impl_;
  if (m.failed) return {false, m.failure};
  const double dt = m.def->physics.step_s;
  const double t = m.time_s();
  for (BulletRobot& robot : m.robots) {
    if (m.steps % m.mi().steps_per_tick == 0) robot.servo->Tick(t);
    RobotState& s = robot.state;
    s.qdot_command = robot.servo->MotorVelocity(t + dt, s.q);
    robot.drive->SetStep(s.qdot.data(), s.qdot_command.data(), robot.servo->torque_limit_n_m().data());
    robot.previous = s;
  }
  for (BulletProp& prop : m.props) prop.previous = prop.state;

  bool impact_open = false;
  for (const auto& [pair, index] : m.open_hits) impact_open = impact_open || !m.ledger.hits[index].impact_final;
  m.solver->SetImpactOpen(impact_open);
  m.world->stepSimulation(dt, 1, dt);
  ++m.steps;
  const double t_end = m.time_s();
  for (BulletRobot& robot : m.robots) {
    m.ReadRobotState(robot);
    robot.state.tau_drive.resize(robot.model->num_dofs());
    robot.drive->AppliedTorques(dt, robot.state.tau_drive.data());
  }
  for (BulletProp& prop : m.props) m.ReadPropState(prop);

  const std::string blow_up = m.CheckBlowUp(t_end);
  if (!blow_up.empty()) {
    m.failed = true;
    m.failure = blow_up;
    return {false, blow_up};
  }
  m.UpdateHits();
  m.UpdateStats(t_end);
  return {};
}

double Arena::time_s() const { return impl_->time_s(); }
std::int64_t Arena::steps() const { return impl_->steps; }
const ArenaDef& Arena::def() const { return *impl_->def; }
const robots::RobotModel& Arena::model(int r) const { return *impl_->robots.at(At(r)).model; }
const RobotState& Arena::state(int r) const { return impl_->robots.at(At(r)).state; }
const PropState& Arena::prop_state(int p) const { return impl_->props.at(At(p)).state; }
const RobotStats& Arena::stats(int r) const { return impl_->robots.at(At(r)).stats; }
const ContactLedger& Arena::ledger() const { return impl_->ledger; }
const Servo& Arena::servo(int r) const { return *impl_->robots.at(At(r)).servo; }
double Arena::step_contact_impulse_n_s() const { return impl_->step_impulse; }

std::string Arena::BodyName(const BodyRef& body) const {
  switch (body.kind) {
    case BodyRef::Kind::kRobot: {
      const BulletRobot& robot = impl_->robots.at(At(body.index));
      return robot.name + "/" + robot.model->link(body.link).name;
    }
    case BodyRef::Kind::kProp:
      return "prop:" + impl_->props.at(At(body.index)).name;
    case BodyRef::Kind::kFloor:
      break;
  }
  return "floor";
}

}  // namespace naobox::arena
