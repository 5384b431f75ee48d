#include <taugait/sim/bullet_robot.hpp>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <taugait/config/fnv1a.hpp>

namespace taugait::sim {

namespace {

// btScalar is double in the project's build; the casts matter only in the float32 measurement build.
btScalar bt(double x) {
  return static_cast<btScalar>(x);
}
btVector3 bt(const Eigen::Vector3d& v) {
  return {bt(v.x()), bt(v.y()), bt(v.z())};
}
btQuaternion bt(const Eigen::Quaterniond& q) {
  return {bt(q.x()), bt(q.y()), bt(q.z()), bt(q.w())};
}
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Quaterniond(t.linear()).normalized()), bt(Eigen::Vector3d(t.translation())));
}

// A link's principal COM frame (in the model frame at the zero pose) and principal moments.
struct Principal {
  Eigen::Isometry3d frame;
  Eigen::Vector3d moments;
};

Principal principal(const LinkSpec& l) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // keep it a rotation
  Principal p;
  p.frame = l.zero_pose * l.inertial;
  p.frame.linear() = p.frame.linear() * axes;
  p.moments = eig.eigenvalues().cwiseMax(1e-9);
  return p;
}

// The multibody solver, counting the constraint rows it builds each step (contact normals,
// friction directions, joint limits): the setup of each row costs one articulated-body pass, so
// rows are what a step costs.
class CountingSolver : public btMultiBodyConstraintSolver {
 public:
  SolverRows rows;

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* draw) override {
    const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, draw);
    rows.normal += static_cast<std::uint64_t>(m_multiBodyNormalContactConstraints.size());
    rows.friction += static_cast<std::uint64_t>(m_multiBodyFrictionContactConstraints.size());
    rows.limit += static_cast<std::uint64_t>(m_multiBodyNonContactConstraints.size());
    return r;
  }
};

std::unique_ptr<btCollisionShape> make_shape(const ShapeSpec& s) {
  switch (s.kind) {
    case ShapeSpec::Kind::box: return std::make_unique<btBoxShape>(bt(Eigen::Vector3d(s.size / 2)));
    case ShapeSpec::Kind::sphere: return std::make_unique<btSphereShape>(s.radius);
    case ShapeSpec::Kind::cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2));
  }
  throw std::logic_error("unknown shape kind");
}

// A link with one shape centred on its COM needs no compound (its collision algorithm and the
// extra child transform cost about 4 % of a trial): a sphere in any orientation, or a box whose
// axes are the principal axes in some order, becomes a shape of its own with the same geometry.
// Null when that does not hold.
std::unique_ptr<btCollisionShape> centred_shape(const ShapeSpec& s, const Eigen::Isometry3d& in_com_frame) {
  if (in_com_frame.translation().norm() > 1e-12) return nullptr;
  if (s.kind == ShapeSpec::Kind::sphere) return std::make_unique<btSphereShape>(s.radius);
  if (s.kind != ShapeSpec::Kind::box) return nullptr;
  // Each COM-frame axis must be one of the box's axes (up to sign): a signed permutation.
  const Eigen::Matrix3d r = in_com_frame.linear();
  Eigen::Vector3d half;
  for (int a = 0; a < 3; ++a) {
    int match = -1;
    for (int b = 0; b < 3; ++b) {
      if (std::fabs(std::fabs(r(a, b)) - 1) < 1e-12) match = b;
    }
    if (match < 0) return nullptr;
    half[a] = s.size[match] / 2;
  }
  return std::make_unique<btBoxShape>(bt(half));
}

}  // namespace

namespace {

// The world of one robot and the ground, and what the robot's parts are (BulletRobot::Impl is this).
struct RobotWorld {
  // One robot and the ground make at most a few dozen manifolds and algorithms; the default pools
  // of 4096 each are allocated and cleared for every world, 1.5 % of a trial (pools grow if needed).
  static btDefaultCollisionConstructionInfo small_pools() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 64;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
    return info;
  }
  btDefaultCollisionConfiguration collision_config{small_pools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  CountingSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btCollisionObject ground;
  btMultiBody* body = nullptr;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<int> link_of_joint;               // btMultiBody link index of each servo
  std::vector<const btCollisionObject*> torso;  // the two halves' colliders
  std::vector<const btCollisionObject*> feet;   // colliders of links without children
  btTransform base_com_to_link;                 // the root link's frame relative to its principal COM frame

  // Calls `fn(distance)` for every contact point between the ground and one of `bodies`; stops
  // and returns true as soon as `fn` does.
  template <class Fn>
  bool for_each_ground_contact(const std::vector<const btCollisionObject*>& bodies, Fn&& fn) {
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      const btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(i);
      const btCollisionObject* other = man->getBody0() == &ground   ? man->getBody1()
                                       : man->getBody1() == &ground ? man->getBody0()
                                                                    : nullptr;
      if (!other || std::find(bodies.begin(), bodies.end(), other) == bodies.end()) continue;
      for (int c = 0; c < man->getNumContacts(); ++c) {
        if (fn(man->getContactPoint(c).getDistance())) return true;
      }
    }
    return false;
  }

  ~RobotWorld() {
    for (auto& c : limits) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    world.removeCollisionObject(&ground);
    if (body) {
      world.removeMultiBody(body);
      delete body;
    }
  }
};

// Gravity, the solver's settings and deterministic pair order.
void configure_world(btMultiBodyDynamicsWorld& w, const PhysicsParams& physics) {
  w.setGravity(btVector3(0, 0, -physics.gravity));
  auto& si = w.getSolverInfo();
  si.m_numIterations = physics.solver_iterations;
  si.m_erp = physics.erp;
  si.m_erp2 = physics.contact_erp;
  si.m_frictionERP = physics.friction_erp;
  si.m_linearSlop = physics.linear_slop;
  si.m_leastSquaresResidualThreshold = physics.residual_threshold;
  si.m_minimumSolverBatchSize = 0;
  // Split impulse is on by default, but multibody constraints ignore its penetration part: joint
  // limits violated by less than 0.04 rad would get no position correction at all (and m_erp2
  // instead of m_erp). Off, limits and contacts use Baumgarte correction with their own ERP.
  si.m_splitImpulse = false;
  w.getDispatchInfo().m_deterministicOverlappingPairs = true;
}

void add_ground(RobotWorld& impl, const PhysicsParams& physics) {
  auto& w = impl.world;
  impl.ground.setCollisionShape(&impl.ground_shape);
  impl.ground.setFriction(physics.ground_friction);
  impl.ground.setRestitution(physics.restitution);
  w.addCollisionObject(&impl.ground, btBroadphaseProxy::StaticFilter,
                       btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

// The links as one btMultiBody, each about its principal axes (`pr`), spawned at `lift`.
btMultiBody* add_multibody(RobotWorld& impl, const RobotModel& model, const std::vector<Principal>& pr,
                           const PhysicsParams& physics, const Eigen::Isometry3d& lift) {
  const std::size_t n = model.links.size();
  // btMultiBody links are numbered 0..n-2 for URDF links 1..n-1 (the URDF root is the base).
  auto* mb = new btMultiBody(static_cast<int>(n - 1), model.links[0].mass, bt(pr[0].moments), false, false);
  impl.body = mb;
  for (std::size_t i = 1; i < n; ++i) {
    const LinkSpec& l = model.links[i];
    const JointSpec& j = model.joints[l.joint];
    const Principal& parent = pr[l.parent];
    const Principal& self = pr[i];
    const Eigen::Vector3d pivot = l.zero_pose.translation();  // child link frame = joint frame
    const Eigen::Matrix3d rot_parent_to_this = self.frame.linear().transpose() * parent.frame.linear();
    const Eigen::Vector3d axis = self.frame.linear().transpose() * (l.zero_pose.linear() * j.axis);
    const Eigen::Vector3d parent_com_to_pivot =
        parent.frame.linear().transpose() * (pivot - parent.frame.translation());
    const Eigen::Vector3d pivot_to_com = self.frame.linear().transpose() * (self.frame.translation() - pivot);
    mb->setupRevolute(static_cast<int>(i - 1), l.mass, bt(self.moments), l.parent - 1,
                      bt(Eigen::Quaterniond(rot_parent_to_this).normalized()), bt(axis), bt(parent_com_to_pivot),
                      bt(pivot_to_com), /*disableParentCollision=*/true);
    impl.link_of_joint[l.joint] = static_cast<int>(i - 1);
  }
  mb->setLinearDamping(physics.link_damping);
  mb->setAngularDamping(physics.link_damping);
  mb->setHasSelfCollision(physics.self_collision);
  mb->setCanSleep(false);
  mb->setMaxCoordinateVelocity(physics.max_joint_velocity);
  mb->finalizeMultiDof();
  mb->setBaseWorldTransform(bt(lift * pr[0].frame));
  impl.base_com_to_link = bt(Eigen::Isometry3d(pr[0].frame.inverse() * model.links[0].zero_pose));
  impl.world.addMultiBody(mb);
  return mb;
}

// Colliders: each link's shapes in one compound, placed relative to its principal COM frame.
void add_colliders(RobotWorld& impl, btMultiBody* mb, const RobotModel& model, const std::vector<Principal>& pr,
                   const PhysicsParams& physics, const Eigen::Isometry3d& lift) {
  const std::size_t n = model.links.size();
  auto& w = impl.world;
  std::vector<int> children(n, 0);
  for (std::size_t i = 1; i < n; ++i) ++children[static_cast<std::size_t>(model.links[i].parent)];
  for (std::size_t i = 0; i < n; ++i) {
    const LinkSpec& l = model.links[i];
    if (l.shapes.empty()) continue;
    btCollisionShape* link_shape = nullptr;
    if (l.shapes.size() == 1) {
      if (auto single = centred_shape(l.shapes[0], pr[i].frame.inverse() * l.zero_pose * l.shapes[0].origin)) {
        link_shape = single.get();
        impl.shapes.push_back(std::move(single));
      }
    }
    if (!link_shape) {
      // A handful of children: a linear pass beats the compound's own AABB tree.
      auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
      for (const auto& s : l.shapes) {
        std::unique_ptr<btCollisionShape> shape = make_shape(s);
        shape->setMargin(physics.collision_margin);
        compound->addChildShape(bt(pr[i].frame.inverse() * l.zero_pose * s.origin), shape.get());
        impl.shapes.push_back(std::move(shape));
      }
      link_shape = compound.get();
      impl.shapes.push_back(std::move(compound));
    }
    link_shape->setMargin(physics.collision_margin);
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, static_cast<int>(i) - 1);
    col->setCollisionShape(link_shape);
    col->setWorldTransform(bt(lift * pr[i].frame));
    const bool foot = children[i] == 0;
    col->setFriction(foot ? physics.foot_friction : physics.link_friction);
    col->setRestitution(physics.restitution);
    w.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (i == 0) {
      mb->setBaseCollider(col.get());
    } else {
      mb->getLink(static_cast<int>(i) - 1).m_collider = col.get();
    }
    // The torso: the root and every body segment that carries legs (two or more joints below it),
    // such as the Quadratot's half beyond its midline joint; a leg's links carry one joint or none.
    if (l.joint < 0 || children[i] >= 2) impl.torso.push_back(col.get());
    if (foot) impl.feet.push_back(col.get());
    impl.colliders.push_back(std::move(col));
  }
}

}  // namespace

struct BulletRobot::Impl : RobotWorld {};

BulletRobot::BulletRobot(const RobotModel& model, const ServoParams& servo, const PhysicsParams& physics,
                         double control_rate)
    : impl_(std::make_unique<Impl>()), period_(1.0 / control_rate), dt_(period_ / physics.substeps) {
  configure_world(impl_->world, physics);
  add_ground(*impl_, physics);
  // Spawn so the lowest point is `spawn_clearance` above the ground.
  Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
  lift.translation().z() = physics.spawn_clearance - model.lowest_point();

  std::vector<Principal> pr(model.links.size());
  for (std::size_t i = 0; i < pr.size(); ++i) pr[i] = principal(model.links[i]);
  impl_->link_of_joint.assign(model.joints.size(), -1);
  applied_torque_ = robot::JointArray(model.joints.size());
  btMultiBody* mb = add_multibody(*impl_, model, pr, physics, lift);
  add_colliders(*impl_, mb, model, pr, physics, lift);
  // Joint limits as unilateral constraints (rows only while violated).
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointSpec& js = model.joints[j];
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, impl_->link_of_joint[j], js.lower, js.upper);
    impl_->world.addMultiBodyConstraint(c.get());
    impl_->limits.push_back(std::move(c));
    servos_.emplace_back(servo, js.lower, js.upper);
  }
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> m;
  mb->forwardKinematics(q, m);
  mb->updateCollisionObjectWorldTransforms(q, m);
}

BulletRobot::~BulletRobot() = default;

void BulletRobot::write(const robot::JointTargets& targets) {
  command_seq_ = targets.seq;
  const std::size_t joints = servos_.size();
  if (targets.position.size() != joints || (targets.speed && targets.speed->size() != joints))
    throw std::invalid_argument(
        fmt::format("targets for {} joints; the robot has {}", targets.position.size(), joints));
  for (std::size_t j = 0; j < joints; ++j) {
    servos_[j].set_goal(targets.position[j], targets.speed ? std::optional<double>((*targets.speed)[j]) : std::nullopt);
  }
  btMultiBody* mb = impl_->body;
  applied_torque_.fill(0);
  for (int s = 0; s < static_cast<int>(std::lround(period_ / dt_)); ++s) {
    for (std::size_t j = 0; j < joints; ++j) {
      const int link = impl_->link_of_joint[j];
      const double tau = servos_[j].torque(mb->getJointPos(link), mb->getJointVel(link));
      mb->addJointTorque(link, tau);
      servos_[j].update(tau, dt_);
      applied_torque_[j] += tau;
    }
    impl_->world.stepSimulation(dt_, 0, dt_);
    ++impl_->solver.rows.steps;
    // Deepest foot contact of this step.
    impl_->for_each_ground_contact(impl_->feet, [this](double distance) {
      max_penetration_ = std::max(max_penetration_, -distance);
      return false;
    });
  }
  const double steps = static_cast<double>(std::lround(period_ / dt_));
  for (auto& t : applied_torque_) t /= steps;
  time_ += period_;
}

robot::RobotState BulletRobot::read() {
  robot::RobotState s = robot::sized_state(servos_.size());
  s.time = time_;
  s.command_seq = command_seq_;
  const btMultiBody* mb = impl_->body;
  for (std::size_t j = 0; j < servos_.size(); ++j) {
    const int link = impl_->link_of_joint[j];
    const ServoReading r = servos_[j].read(mb->getJointPos(link), mb->getJointVel(link), applied_torque_[j]);
    s.position[j] = r.position;
    s.velocity[j] = r.velocity;
    s.load[j] = r.load;
    s.temperature[j] = r.temperature;
    s.error_flags[j] = r.error_flags;
  }
  // Pose and twist of the root link's frame (not of its principal inertia frame).
  robot::BasePose base;
  const btTransform& com = mb->getBaseWorldTransform();
  const btTransform t = com * impl_->base_com_to_link;
  const btVector3 v = mb->getBaseVel() + mb->getBaseOmega().cross(t.getOrigin() - com.getOrigin());
  for (int i = 0; i < 3; ++i) {
    base.position[i] = t.getOrigin()[i];
    base.linear_velocity[i] = v[i];
    base.angular_velocity[i] = mb->getBaseOmega()[i];
  }
  const btQuaternion q = t.getRotation();
  base.orientation = {q.x(), q.y(), q.z(), q.w()};
  s.base = base;
  s.torso_contact = torso_on_ground();
  return s;
}

BulletRobot::Snapshot BulletRobot::save() const {
  const btMultiBody* mb = impl_->body;
  Snapshot s;
  // The stored quaternion itself: a round trip through a rotation matrix would change its last bits.
  const btVector3& p = mb->getBasePos();
  const btQuaternion& q = mb->getWorldToBaseRot();
  s.base_pose = {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
  s.base_twist = {mb->getBaseVel().x(),   mb->getBaseVel().y(),   mb->getBaseVel().z(),
                  mb->getBaseOmega().x(), mb->getBaseOmega().y(), mb->getBaseOmega().z()};
  for (int l = 0; l < mb->getNumLinks(); ++l) {
    s.joint_position.push_back(mb->getJointPos(l));
    s.joint_velocity.push_back(mb->getJointVel(l));
  }
  s.servos = servos_;
  s.time = time_;
  s.max_penetration = max_penetration_;
  s.command_seq = command_seq_;
  s.applied_torque = applied_torque_;
  return s;
}

void BulletRobot::restore(const Snapshot& s) {
  btMultiBody* mb = impl_->body;
  if (s.joint_position.size() != static_cast<std::size_t>(mb->getNumLinks()) || s.servos.size() != servos_.size()) {
    throw std::invalid_argument("BulletRobot::restore: the snapshot is of another robot model");
  }
  mb->setBasePos(btVector3(s.base_pose[0], s.base_pose[1], s.base_pose[2]));
  mb->setWorldToBaseRot(btQuaternion(s.base_pose[3], s.base_pose[4], s.base_pose[5], s.base_pose[6]));
  mb->setBaseVel(btVector3(s.base_twist[0], s.base_twist[1], s.base_twist[2]));
  mb->setBaseOmega(btVector3(s.base_twist[3], s.base_twist[4], s.base_twist[5]));
  for (int l = 0; l < mb->getNumLinks(); ++l) {
    mb->setJointPos(l, s.joint_position[static_cast<std::size_t>(l)]);
    mb->setJointVel(l, s.joint_velocity[static_cast<std::size_t>(l)]);
  }
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> m;
  mb->forwardKinematics(q, m);
  mb->updateCollisionObjectWorldTransforms(q, m);
  servos_ = s.servos;
  time_ = s.time;
  max_penetration_ = s.max_penetration;
  command_seq_ = s.command_seq;
  applied_torque_ = s.applied_torque;
}

const SolverRows& BulletRobot::solver_rows() const {
  return impl_->solver.rows;
}

bool BulletRobot::torso_on_ground() const {
  return impl_->for_each_ground_contact(impl_->torso, [](double distance) { return distance < 0; });
}

std::uint64_t BulletRobot::state_hash() const {
  // FNV-1a of the state's doubles, each as its 8 bytes in little-endian order.
  std::uint64_t h = config::kFnv1aBasis;
  auto mix = [&h](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    std::array<unsigned char, 8> bytes;
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(bits >> (8 * i));
    h = config::fnv1a64_add(h, bytes);
  };
  const btMultiBody* mb = impl_->body;
  for (int l = 0; l < mb->getNumLinks(); ++l) {
    mix(mb->getJointPos(l));
    mix(mb->getJointVel(l));
  }
  const btTransform& t = mb->getBaseWorldTransform();
  for (int i = 0; i < 3; ++i) {
    mix(t.getOrigin()[i]);
    mix(mb->getBaseVel()[i]);
    mix(mb->getBaseOmega()[i]);
  }
  const btQuaternion q = t.getRotation();
  mix(q.x());
  mix(q.y());
  mix(q.z());
  mix(q.w());
  return h;
}

}  // namespace taugait::sim
