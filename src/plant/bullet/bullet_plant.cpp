#include "plant/bullet/bullet_plant.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/angles.hpp"
#include "core/diff_drive.hpp"
#include "core/format.hpp"
#include "model/standing_pose.hpp"
#include "plant/bullet/wheel_contact_solver.hpp"
#include "plant/odometry.hpp"
#include "plant/physics_channels.hpp"
#include "plant/runaway.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "the Bullet plant needs Bullet's float64 build");

namespace wmr {

namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btQuaternion to_bt_rotation(const Eigen::Matrix3d& m) {
  const Eigen::Quaterniond q(m);
  return {q.x(), q.y(), q.z(), q.w()};
}

btTransform to_bt(const Eigen::Isometry3d& t) {
  return btTransform(to_bt_rotation(t.linear()), to_bt(t.translation()));
}

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = to_eigen(t.getOrigin());
  return out;
}

// Bullet wants each body's frame at its centre of mass along its principal axes.
struct MassFrame {
  Eigen::Isometry3d com = Eigen::Isometry3d::Identity();  // link frame to COM frame
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();      // principal moments [kg m^2]
};

MassFrame principal_frame(const LinkDescription& link) {
  MassFrame frame;
  frame.com = link.inertial_origin;
  const Eigen::Matrix3d& inertia = link.inertia;
  const bool diagonal = inertia(0, 1) == 0.0 && inertia(0, 2) == 0.0 && inertia(1, 2) == 0.0;
  if (diagonal) {
    frame.moments = inertia.diagonal();
    return frame;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(0) = -axes.col(0);
  frame.com.linear() = link.inertial_origin.linear() * axes;
  frame.moments = solver.eigenvalues();
  return frame;
}

// A margin far below the robot's sizes: Bullet's default 0.04 m is wider than a small wheel.
constexpr double kCollisionMargin = 0.001;  // [m]

// Contact points farther apart than this are kept by Bullet's manifold but not solved.
constexpr double kContactProcessing = 0.001;  // [m]

// [J], of every link: Bullet gives each link's velocities in its own principal frame, where
// the inertia is diagonal.
double kinetic_energy(const btMultiBody& body) {
  const int links = body.getNumLinks();
  std::vector<btVector3> omega(static_cast<std::size_t>(links) + 1);
  std::vector<btVector3> velocity(static_cast<std::size_t>(links) + 1);
  body.compTreeLinkVelocities(omega.data(), velocity.data());
  const auto energy = [](double mass, const btVector3& inertia, const btVector3& w,
                         const btVector3& v) {
    return 0.5 * mass * v.length2() +
           0.5 * (inertia.x() * w.x() * w.x() + inertia.y() * w.y() * w.y() +
                  inertia.z() * w.z() * w.z());
  };
  double total = energy(body.getBaseMass(), body.getBaseInertia(), omega[0], velocity[0]);
  for (int i = 0; i < links; ++i) {
    const auto k = static_cast<std::size_t>(i) + 1;
    total += energy(body.getLinkMass(i), body.getLinkInertia(i), omega[k], velocity[k]);
  }
  return total;
}

// Bullet's default configuration preallocates pools of 4096 contact manifolds and 4096
// collision algorithms, several megabytes written through on every reset(), which builds a new
// world. One robot on a plane needs one manifold and one algorithm per collider pair (a
// handful), so small pools do; past them Bullet takes memory from the heap, which changes
// where objects live but nothing of the physics.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

}  // namespace

// Everything Bullet owns for one run; rebuilt by every reset() so that runs repeat exactly.
struct BulletPlant::World {
  struct Motor {
    std::unique_ptr<btMultiBodyJointMotor> motor;
    int link = 0;                 // Bullet link index of the wheel
    double sign = 1.0;            // +1 when positive joint speed drives the robot forward
    double max_speed = 0.0;       // [rad/s], the joint's velocity limit (0: none)
    double max_impulse = 0.0;     // [N m s], effort * dt
    double torque_sum = 0.0;      // [N m s], over the current controller period
    double previous_angle = 0.0;  // [rad], forward-positive, for odometry
  };
  struct PassiveJoint {
    int link = 0;
    double damping = 0.0;                             // [N m s/rad]
    std::unique_ptr<btMultiBodyJointMotor> friction;  // a zero-speed motor capped at friction
  };

  World(const DiffDriveGeometry& odometry_geometry, const PhysicsParams& physics,
        double breaking_threshold)
      : dt(physics.dt),
        configuration(small_pools()),
        dispatcher(&configuration, breaking_threshold),
        solver(physics.contact_frame, physics.warm_start),
        odometry(odometry_geometry) {}

  // The steps of BulletPlant::reset, in order.
  void build_body(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
                  const PhysicsParams& physics);
  void add_colliders(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
                     const PhysicsParams& physics);
  void add_ground();
  void add_joint_constraints(const RobotDescription& robot, const PhysicsParams& physics);
  btCollisionShape* make_shape(const ShapeDescription& shape);
  // After settling: the resting height and the limits; faults are watched from now on.
  void start_watch(const RobotDescription& robot, const PhysicsParams& physics);

  // One physics step of dt: the passive joints' damping torques, then Bullet's step.
  void step() {
    for (const PassiveJoint& p : passive) {
      if (p.damping > 0.0) body->addJointTorque(p.link, -p.damping * body->getJointVel(p.link));
    }
    // maxSubSteps = 0: exactly one step of dt, with no interpolation or accumulated time.
    world.stepSimulation(dt, 0, dt);
  }

  // The state clearly within every fault limit, by a margin far above the rounding in which
  // this test and physical_fault() differ; otherwise physical_fault() decides alone. It runs
  // after every physics step, so it reads Bullet's base state as it is and compares the
  // chassis's up axis with a precomputed cosine and squared speeds with squared limits: no
  // isometry, acos or square root.
  bool clearly_sound() const;

  double dt;  // [s], the physics step
  btDefaultCollisionConfiguration configuration;
  ContactDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  WheelContactSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btCollisionObject> ground;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<MassFrame> mass_frames;
  Motor left, right;
  std::vector<PassiveJoint> passive;
  int period_steps = 0;
  int saturated_steps = 0;  // physics steps of the period in which a motor hit its limit
  Odometry odometry;
  double rest_height = 0.0;  // [m], R's height once settled
  RunawayLimits runaway;
  // Faults are looked for after every physics step from t = 0 on; the first one is kept.
  bool watching = false;
  long long steps_since_start = 0;
  std::optional<std::string> fault;

  // The fault watch's quick test after every step, its limits set by start_watch().
  struct QuickWatch {
    btVector3 up_in_com;    // the root frame's z axis, in the base's COM frame
    btVector3 axle_in_com;  // R, in the base's COM frame [m]
    double min_up_z = 0.0;  // of the root's z axis in the world: cos(max_tilt) and the margin
    double max_rise = 0.0;  // [m], of R above or below its resting height
    double max_speed_squared = 0.0;  // [m^2/s^2]
    double max_spin_squared = 0.0;   // [rad^2/s^2]
  } quick;

  ~World() {
    for (Motor* m : {&left, &right}) {
      if (m->motor) world.removeMultiBodyConstraint(m->motor.get());
    }
    for (PassiveJoint& p : passive) {
      if (p.friction) world.removeMultiBodyConstraint(p.friction.get());
    }
    if (body) world.removeMultiBody(body.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (ground) world.removeCollisionObject(ground.get());
  }

  Eigen::Isometry3d root_pose() const {
    return to_eigen(body->getBaseWorldTransform()) * mass_frames[0].com.inverse();
  }
};

BulletPlant::BulletPlant(const RobotDescription& robot, const PhysicsParams& physics,
                         const DiffDriveGeometry& odometry_geometry, StopToken stop)
    : robot_(robot), physics_(physics), odometry_geometry_(odometry_geometry), stop_(stop) {
  reset({});
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::World::build_body(const RobotDescription& robot,
                                    const Eigen::Isometry3d& world_from_root,
                                    const PhysicsParams& physics) {
  const std::size_t link_count = robot.links.size();
  for (const LinkDescription& link : robot.links) mass_frames.push_back(principal_frame(link));
  body = std::make_unique<btMultiBody>(static_cast<int>(link_count - 1), robot.links[0].mass,
                                       to_bt(mass_frames[0].moments), false, false);
  for (std::size_t i = 1; i < link_count; ++i) {
    const JointDescription& joint = robot.joints[i - 1];
    const std::size_t parent = robot.parent_of(i);
    const MassFrame& parent_frame = mass_frames[parent];
    const MassFrame& frame = mass_frames[i];
    const Eigen::Matrix3d parent_axes = parent_frame.com.linear();
    const Eigen::Isometry3d com_in_parent = joint.origin * frame.com;
    const btQuaternion parent_to_this =
        to_bt_rotation(com_in_parent.linear().transpose() * parent_axes);
    const btVector3 parent_com_to_pivot = to_bt(
        parent_axes.transpose() * (joint.origin.translation() - parent_frame.com.translation()));
    const btVector3 pivot_to_com = to_bt(frame.com.linear().transpose() * frame.com.translation());
    const int index = static_cast<int>(i - 1);
    const int parent_index = static_cast<int>(parent) - 1;
    const LinkDescription& link = robot.links[i];
    if (joint.type == JointDescription::Type::kFixed) {
      body->setupFixed(index, link.mass, to_bt(frame.moments), parent_index, parent_to_this,
                       parent_com_to_pivot, pivot_to_com);
    } else {
      body->setupRevolute(index, link.mass, to_bt(frame.moments), parent_index, parent_to_this,
                          to_bt(frame.com.linear().transpose() * joint.axis), parent_com_to_pivot,
                          pivot_to_com, true);
    }
  }
  body->setBaseWorldTransform(to_bt(world_from_root * mass_frames[0].com));
  body->finalizeMultiDof();
  // Bullet's defaults slow a rolling robot (0.04 damping) and cap joint speeds at 100 rad/s.
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setMaxCoordinateVelocity(1e4);
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  world.addMultiBody(body.get());
  world.setGravity(btVector3(0.0, 0.0, -physics.gravity));
  world.getSolverInfo().m_numIterations = physics.solver_iterations;
}

btCollisionShape* BulletPlant::World::make_shape(const ShapeDescription& s) {
  std::unique_ptr<btCollisionShape> shape;
  switch (s.kind) {
    case ShapeDescription::Kind::kBox:
      shape = std::make_unique<btBoxShape>(to_bt(0.5 * s.box_size));
      shape->setMargin(kCollisionMargin);
      break;
    case ShapeDescription::Kind::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
      shape->setMargin(kCollisionMargin);
      break;
    case ShapeDescription::Kind::kSphere:
      shape = std::make_unique<btSphereShape>(s.radius);
      break;
  }
  shapes.push_back(std::move(shape));
  return shapes.back().get();
}

void BulletPlant::World::add_colliders(const RobotDescription& robot,
                                       const Eigen::Isometry3d& world_from_root,
                                       const PhysicsParams& physics) {
  const std::size_t left_link = *robot.link_index(robot.joints[robot.drive.left_joint].child);
  const std::size_t right_link = *robot.link_index(robot.joints[robot.drive.right_joint].child);
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const LinkDescription& link = robot.links[i];
    if (link.collisions.empty()) continue;
    const Eigen::Isometry3d com_from_link = mass_frames[i].com.inverse();
    btCollisionShape* shape = nullptr;
    const Eigen::Isometry3d first = com_from_link * link.collisions.front().origin;
    if (link.collisions.size() == 1 && first.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
      shape = make_shape(link.collisions.front());
    } else {
      auto compound = std::make_unique<btCompoundShape>();
      for (const ShapeDescription& s : link.collisions) {
        compound->addChildShape(to_bt(com_from_link * s.origin), make_shape(s));
      }
      shapes.push_back(std::move(compound));
      shape = shapes.back().get();
    }
    const int index = static_cast<int>(i) - 1;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), index);
    collider->setCollisionShape(shape);
    collider->setWorldTransform(to_bt(world_from_root * robot.rest_pose(i) * mass_frames[i].com));
    // The drive wheels and the chassis take the wheel friction; every other link (the
    // caster) takes the caster's.
    const bool drive_or_chassis = i == 0 || i == left_link || i == right_link;
    collider->setFriction(drive_or_chassis ? physics.friction : physics.caster_friction);
    collider->setRollingFriction(physics.rolling_friction);
    collider->setSpinningFriction(physics.spinning_friction);
    // A rolling sphere's manifold keeps the points it rolled away from for centimetres, each a
    // contact of three constraint rows. Only points within the margin take part.
    collider->setContactProcessingThreshold(kContactProcessing);
    world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                             btBroadphaseProxy::AllFilter);
    if (index < 0) {
      body->setBaseCollider(collider.get());
    } else {
      body->getLink(index).m_collider = collider.get();
    }
    colliders.push_back(std::move(collider));
  }
}

void BulletPlant::World::add_ground() {
  // Bullet multiplies the two bodies' coefficients; the ground's are 1 for sliding and 0 for
  // rolling and spinning, so each link's own settings apply as they are.
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0);
  ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(plane.get());
  ground->setFriction(1.0);
  ground->setRollingFriction(0.0);
  ground->setSpinningFriction(0.0);
  shapes.push_back(std::move(plane));
  world.addCollisionObject(ground.get());
}

void BulletPlant::World::add_joint_constraints(const RobotDescription& robot,
                                               const PhysicsParams& physics) {
  auto setup_motor = [&](Motor& m, std::size_t joint_index) {
    const JointDescription& joint = robot.joints[joint_index];
    m.link = static_cast<int>(*robot.link_index(joint.child)) - 1;
    m.sign = (joint.origin.linear() * joint.axis).y() > 0.0 ? 1.0 : -1.0;
    m.max_speed = joint.max_velocity;
    // The motor's impulse limit is per step: torque times the step.
    m.max_impulse = physics.wheel_effort.value_or(joint.effort) * physics.dt;
    m.motor = std::make_unique<btMultiBodyJointMotor>(body.get(), m.link, 0, 0.0, m.max_impulse);
    world.addMultiBodyConstraint(m.motor.get());
  };
  setup_motor(left, robot.drive.left_joint);
  setup_motor(right, robot.drive.right_joint);
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const JointDescription& joint = robot.joints[j];
    if (joint.type == JointDescription::Type::kFixed || j == robot.drive.left_joint ||
        j == robot.drive.right_joint) {
      continue;
    }
    PassiveJoint p;
    p.link = static_cast<int>(j);  // joints[j] has links[j + 1] as its child
    p.damping = joint.damping;
    if (joint.friction > 0.0) {
      p.friction = std::make_unique<btMultiBodyJointMotor>(body.get(), p.link, 0, 0.0,
                                                           joint.friction * physics.dt);
      world.addMultiBodyConstraint(p.friction.get());
    }
    if (p.damping > 0.0 || p.friction) passive.push_back(std::move(p));
  }
}

namespace {

// [m]: how far a contact point may move over its shape between two steps and still replace
// its cached point. A rolling wheel's contact moves over it at that wheel's ground speed, which
// stays under the runaway speed (three times the top rim speed unless set) while a run goes on,
// short of a fast spin about the far caster.
double contact_breaking_threshold(const RunawayLimits& limits, double dt) {
  return limits.speed * dt;
}

}  // namespace

void BulletPlant::reset(const Pose2& pose) {
  world_ = std::make_unique<World>(
      odometry_geometry_, physics_,
      contact_breaking_threshold(runaway_limits(robot_, physics_), physics_.dt));
  World& w = *world_;
  const Eigen::Isometry3d world_from_root = standing_pose(robot_, pose);
  w.build_body(robot_, world_from_root, physics_);
  w.add_colliders(robot_, world_from_root, physics_);
  w.add_ground();
  w.add_joint_constraints(robot_, physics_);

  // Settle on the wheels with the motors holding still, then start the clock, the odometry
  // and the fault watch.
  step_physics(std::llround(physics_.settle_time / physics_.dt));
  w.odometry.reset(this->pose());
  w.start_watch(robot_, physics_);
  for (World::Motor* m : {&w.left, &w.right}) {
    m->previous_angle = m->sign * w.body->getJointPos(m->link);
    m->torque_sum = 0.0;
  }
  w.period_steps = 0;
  w.saturated_steps = 0;
}

void BulletPlant::World::start_watch(const RobotDescription& robot, const PhysicsParams& physics) {
  rest_height = (root_pose() * robot.drive.axle_midpoint).z();
  runaway = runaway_limits(robot, physics);
  // The root is the base's COM frame turned by com.inverse(): its z axis there is the COM
  // frame's rotation's last row.
  const Eigen::Isometry3d& com = mass_frames[0].com;
  quick.up_in_com = to_bt(Eigen::Vector3d(com.linear().row(2).transpose()));
  quick.axle_in_com = to_bt(com.inverse() * robot.drive.axle_midpoint);
  // 1e-9 (as a cosine, in metres and as a fraction of the limits) is millions of times the
  // rounding of either computation; within it of a limit, physical_fault() decides.
  constexpr double kMargin = 1e-9;
  quick.min_up_z = std::cos(physics.max_tilt) + kMargin;
  quick.max_rise = physics.max_height_change - kMargin;
  const auto squared = [](double limit) {
    const double below = limit * (1.0 - kMargin);
    return below * below;
  };
  quick.max_speed_squared = squared(runaway.speed);
  quick.max_spin_squared = squared(runaway.spin);
  watching = true;
}

bool BulletPlant::World::clearly_sound() const {
  // Every comparison is false for NaN, which physical_fault() then reports.
  const btMatrix3x3 rotation(body->getWorldToBaseRot().inverse());  // world from base COM
  const btVector3 z_row = rotation.getRow(2);
  const double rise =
      body->getBasePos().z() + z_row.dot(quick.axle_in_com) - rest_height;  // [m], of R
  return z_row.dot(quick.up_in_com) >= quick.min_up_z && std::abs(rise) <= quick.max_rise &&
         body->getBaseVel().length2() <= quick.max_speed_squared &&
         body->getBaseOmega().length2() <= quick.max_spin_squared;
}

void BulletPlant::apply(const WheelSpeeds& target) {
  World& w = *world_;
  auto set = [](World::Motor& m, double speed) {
    if (m.max_speed > 0.0) speed = std::clamp(speed, -m.max_speed, m.max_speed);
    m.motor->setVelocityTarget(m.sign * speed);
  };
  set(w.left, target.left);
  set(w.right, target.right);
  w.period_steps = 0;
  w.saturated_steps = 0;
  w.left.torque_sum = 0.0;
  w.right.torque_sum = 0.0;
}

void BulletPlant::step_physics(long long steps) {
  World& w = *world_;
  btMultiBody& body = *w.body;
  for (long long s = 0; s < steps; ++s) {
    stop_.throw_if_stopped();
    w.step();
    ++w.period_steps;
    if (w.watching) {
      ++w.steps_since_start;
      if (!w.fault && !w.clearly_sound()) w.fault = physical_fault();
    }
    double travel[2];  // forward wheel travel over the step [rad]
    int side = 0;
    bool saturated = false;
    for (World::Motor* m : {&w.left, &w.right}) {
      const double impulse = m->motor->getAppliedImpulse(0);
      m->torque_sum += m->sign * impulse;
      saturated |= std::abs(impulse) >= m->max_impulse * (1.0 - 1e-9);
      const double angle = m->sign * body.getJointPos(m->link);
      travel[side++] = angle - m->previous_angle;
      m->previous_angle = angle;
    }
    w.saturated_steps += saturated;
    // Dead reckoning with the robot's believed geometry, at the encoder rate.
    w.odometry.update(travel[1], travel[0]);
  }
}

void BulletPlant::step_bullet_only(long long steps) {
  for (long long s = 0; s < steps; ++s) world_->step();
}

void BulletPlant::advance(double dt) { step_physics(std::llround(dt / physics_.dt)); }

Pose2 BulletPlant::pose() const {
  const Eigen::Isometry3d root = world_->root_pose();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Matrix3d& rot = root.linear();
  return {r.x(), r.y(), std::atan2(rot(1, 0), rot(0, 0))};
}

std::optional<WheelAngles> BulletPlant::wheel_angles() const {
  // The angles of the last physics step, as its odometry read them.
  return WheelAngles{world_->right.previous_angle, world_->left.previous_angle};
}

Pose2 BulletPlant::feedback_pose() const {
  return physics_.feedback == Feedback::kOdometry ? world_->odometry.pose() : pose();
}

RobotSnapshot BulletPlant::snapshot() const {
  RobotSnapshot s;
  s.root = world_->root_pose();
  s.joints.assign(robot_.joints.size(), 0.0);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    if (robot_.joints[j].type != JointDescription::Type::kFixed) {
      // joints[j] has links[j + 1] as its child, Bullet's link j; a wheel's sign is its own.
      s.joints[j] = world_->body->getJointPos(static_cast<int>(j));
    }
  }
  return s;
}

std::optional<std::string> BulletPlant::fault() const { return world_->fault; }

std::optional<std::string> BulletPlant::physical_fault() const {
  const World& w = *world_;
  const btMultiBody& body = *w.body;
  const Eigen::Isometry3d root = w.root_pose();
  const double t = static_cast<double>(w.steps_since_start) * physics_.dt;  // [s]
  // The chassis's up axis against the world's: the tilt whatever the heading.
  const double tilt = std::acos(std::clamp(root.linear()(2, 2), -1.0, 1.0));
  const double rise = (root * robot_.drive.axle_midpoint).z() - w.rest_height;
  if (auto fault = posture_fault(tilt, rise, physics_, t)) return fault;
  return runaway_fault(w.runaway, to_eigen(body.getBaseVel()).norm(),
                       to_eigen(body.getBaseOmega()).norm(), t);
}

std::vector<std::string> BulletPlant::extra_channel_names() const {
  return physics_channel_names();
}

void BulletPlant::extra_channels(std::span<double> out) const {
  const World& w = *world_;
  const btMultiBody& body = *w.body;
  const Eigen::Isometry3d root = w.root_pose();
  const Eigen::Matrix3d& rot = root.linear();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Vector3d forward{rot(0, 0), rot(1, 0), 0.0};
  const Eigen::Vector3d left{-forward.y(), forward.x(), 0.0};
  const Eigen::Vector3d com = to_eigen(body.getBaseWorldTransform().getOrigin());
  const Eigen::Vector3d velocity = to_eigen(body.getBaseVel());
  const Eigen::Vector3d omega = to_eigen(body.getBaseOmega());
  auto point_velocity = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return velocity + omega.cross(p - com);
  };
  auto wheel = [&](const World::Motor& m, std::size_t joint) {
    const double speed = m.sign * body.getJointVel(m.link);
    const Eigen::Vector3d centre = root * robot_.joints[joint].origin.translation();
    // Slip [m/s]: how much faster the tread turns than the wheel centre moves forward.
    const double slip =
        robot_.drive.wheel_radius * speed - point_velocity(centre).dot(forward.normalized());
    const double torque = w.period_steps ? m.torque_sum / (w.period_steps * physics_.dt) : 0.0;
    return std::array<double, 3>{speed, torque, slip};
  };
  const auto right_wheel = wheel(w.right, robot_.drive.right_joint);
  const auto left_wheel = wheel(w.left, robot_.drive.left_joint);
  const Pose2 truth = pose();
  const double values[] = {
      r.z(),
      std::atan2(rot(2, 1), rot(2, 2)),
      std::asin(std::clamp(-rot(2, 0), -1.0, 1.0)),
      right_wheel[0],
      left_wheel[0],
      right_wheel[1],
      left_wheel[1],
      w.period_steps ? static_cast<double>(w.saturated_steps) / w.period_steps : 0.0,
      right_wheel[2],
      left_wheel[2],
      point_velocity(r).dot(left.normalized()),
      w.odometry.pose().x,
      w.odometry.pose().y,
      w.odometry.pose().theta,
      std::hypot(w.odometry.pose().x - truth.x, w.odometry.pose().y - truth.y),
      velocity.norm(),
      kinetic_energy(body)};
  std::copy(std::begin(values), std::end(values), out.begin());
}

void register_bullet_plant(PlantRegistry& registry) {
  registry.add({"bullet", true,
                [] {
                  const int version = btGetVersion();  // 324 for 3.24
                  return "Bullet " + std::to_string(version / 100) + "." +
                         std::to_string(version % 100);
                },
                [](const PlantSetup& setup) -> std::unique_ptr<Plant> {
                  return std::make_unique<BulletPlant>(*setup.model, setup.physics,
                                                       setup.believed_geometry, setup.stop);
                }});
}

}  // namespace wmr
