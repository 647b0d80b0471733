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
#include <stdexcept>

#include "core/angles.hpp"
#include "core/diff_drive.hpp"
#include "core/format.hpp"
#include "plant/bullet/wheel_contact_solver.hpp"
#include "plant/bullet/wheel_servo.hpp"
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
double link_kinetic_energy(const btMultiBody& body) {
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

// Everything Bullet owns for one run; rebuilt by every place() so that runs repeat exactly.
struct World {
  struct Motor {
    std::unique_ptr<WheelServo> motor;
    int link = 0;  // Bullet link index of the wheel
    // A zero-speed motor capped at the rolling resistance's impulse, or none.
    std::unique_ptr<btMultiBodyJointMotor> rolling;
  };
  struct PassiveJoint {
    int link = 0;
    double damping = 0.0;                             // [N m s/rad]
    std::unique_ptr<btMultiBodyJointMotor> friction;  // a zero-speed motor capped at friction
  };

  World(const PhysicsParams& physics, double breaking_threshold)
      : dt(physics.dt),
        configuration(small_pools()),
        dispatcher(&configuration, breaking_threshold),
        solver(physics.contact_frame, physics.friction_solve, physics.warm_start) {}

  // The steps of BulletPlant::place, in order.
  void build_body(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
                  const PhysicsParams& physics);
  void add_colliders(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
                     const PhysicsParams& physics);
  void add_ground(double robot_mass, const PhysicsParams& physics);
  void add_joint_constraints(const RobotDescription& robot, const PhysicsParams& physics,
                             const std::array<MotorLaw, 2>& laws);
  btCollisionShape* make_shape(const ShapeDescription& shape);

  // One physics step of dt: the motors' torque ranges at the wheels' speeds now, the passive
  // joints' damping torques, then Bullet's step.
  void step() {
    for (const Motor& m : motors) m.motor->set_speed(body->getJointVel(m.link));
    for (const PassiveJoint& p : passive) {
      if (p.damping > 0.0) body->addJointTorque(p.link, -p.damping * body->getJointVel(p.link));
    }
    // maxSubSteps = 0: exactly one step of dt, with no interpolation or accumulated time.
    world.stepSimulation(dt, 0, dt);
  }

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
  std::array<Motor, 2> motors;  // by Wheel
  std::vector<PassiveJoint> passive;
  // The quick fault test's geometry (clearly_sound), in the base's COM frame, where Bullet
  // keeps the base's state.
  btVector3 up_in_com;    // the root frame's z axis
  btVector3 axle_in_com;  // R [m]

  ~World() {
    for (Motor& m : motors) {
      if (m.motor) world.removeMultiBodyConstraint(m.motor.get());
      if (m.rolling) world.removeMultiBodyConstraint(m.rolling.get());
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

void World::build_body(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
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

btCollisionShape* World::make_shape(const ShapeDescription& s) {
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
    case ShapeDescription::Kind::kMesh:  // visuals only: the loader keeps no collision mesh
      throw std::logic_error("a collision mesh reached the Bullet plant");
  }
  shapes.push_back(std::move(shape));
  return shapes.back().get();
}

void World::add_colliders(const RobotDescription& robot, const Eigen::Isometry3d& world_from_root,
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

void World::add_ground(double robot_mass, const PhysicsParams& physics) {
  // Bullet multiplies the two bodies' coefficients; the ground's are 1 for sliding and 0 for
  // rolling and spinning, so each link's own settings apply as they are.
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0);
  ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(plane.get());
  ground->setFriction(1.0);
  ground->setRollingFriction(0.0);
  ground->setSpinningFriction(0.0);
  if (physics.contact_sink > 0.0) {
    // A robot on four points at one height (two wheels, two fixed casters) can share its weight
    // in many ways that all balance; a rigid solver settles on whichever its row order favours,
    // and ros2_control's diffbot stood on its casters with its wheels spinning. A stiff spring
    // makes the share that of equal springs (one per contact point), while on three supports
    // it changes only the sink.
    const double stiffness = robot_mass * physics.gravity / physics.contact_sink;  // [N/m]
    // Critically damped for the whole robot on one such contact: it does not bounce.
    const double damping = 2.0 * std::sqrt(stiffness * robot_mass);  // [N s/m]
    ground->setContactStiffnessAndDamping(stiffness, damping);
  }
  shapes.push_back(std::move(plane));
  world.addCollisionObject(ground.get());
}

void World::add_joint_constraints(const RobotDescription& robot, const PhysicsParams& physics,
                                  const std::array<MotorLaw, 2>& laws) {
  auto setup_motor = [&](Wheel wheel, std::size_t joint_index) {
    const JointDescription& joint = robot.joints[joint_index];
    const MotorLaw& law = laws[static_cast<std::size_t>(wheel)];
    Motor& m = motors[static_cast<std::size_t>(wheel)];
    m.link = static_cast<int>(*robot.link_index(joint.child)) - 1;
    m.motor = std::make_unique<WheelServo>(body.get(), m.link, law, physics.dt);
    world.addMultiBodyConstraint(m.motor.get());
    if (law.friction_torque > 0.0) {
      // Its impulse limit is per step: torque times the step.
      m.rolling = std::make_unique<btMultiBodyJointMotor>(body.get(), m.link, 0, 0.0,
                                                          law.friction_torque * physics.dt);
      world.addMultiBodyConstraint(m.rolling.get());
    }
  };
  setup_motor(Wheel::kLeft, robot.drive.left_joint);
  setup_motor(Wheel::kRight, robot.drive.right_joint);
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

// [m]: how far a contact point may move over its shape between two steps and still replace
// its cached point. A rolling wheel's contact moves over it at that wheel's ground speed, which
// stays under the runaway speed (three times the top rim speed unless set) while a run goes on,
// short of a fast spin about the far caster.
double contact_breaking_threshold(const RunawayLimits& limits, double dt) {
  return limits.speed * dt;
}

// `robot` with each drive wheel's rotor, reflected through the gear, added to the wheel link's
// inertia about its axle. MuJoCo takes it as the joint's armature, which adds the same inertia
// to the wheel's own turning; only the gyroscopic torque of the wheel's spin as the robot yaws
// differs (Bullet's includes the reflected inertia, a real rotor's is gear_ratio times smaller,
// MuJoCo's is none). It moves J x wheel speed x yaw rate / track width of load between the
// wheels: 0.8 % of a shipped wheel's load with a 0.009 kg m^2 rotor at 5 rad/s and 1 rad/s.
RobotDescription with_motor_rotors(RobotDescription robot, const MotorParams& motor) {
  const double reflected = motor.reflected_inertia();
  if (reflected <= 0.0) return robot;
  for (const std::size_t j : {robot.drive.left_joint, robot.drive.right_joint}) {
    LinkDescription& wheel = robot.links[j + 1];  // joints[j] has links[j + 1] as its child
    // The joint axis is in the link's frame; the inertia in its inertial frame.
    const Eigen::Vector3d axis =
        wheel.inertial_origin.linear().transpose() * robot.joints[j].axis.normalized();
    wheel.inertia += reflected * axis * axis.transpose();
  }
  return robot;
}

// Bullet's calls for RigidBodyPlant.
class BulletEngine final : public RigidBodyEngine {
 public:
  // The motor laws come from the robot as described; the engine builds it with the rotors.
  BulletEngine(const RobotDescription& robot, const PhysicsParams& physics)
      : robot_(with_motor_rotors(robot, physics.motor)),
        physics_(physics),
        laws_(motor_laws(robot, physics)) {}

  double step_size() const override { return physics_.dt; }

  void place(const Eigen::Isometry3d& world_from_root) override {
    world_ = std::make_unique<World>(
        physics_, contact_breaking_threshold(runaway_limits(robot_, physics_), physics_.dt));
    World& w = *world_;
    w.build_body(robot_, world_from_root, physics_);
    w.add_colliders(robot_, world_from_root, physics_);
    w.add_ground(robot_.total_mass(), physics_);
    w.add_joint_constraints(robot_, physics_, laws_);
    // The root is the base's COM frame turned by com.inverse(): its z axis there is the COM
    // frame's rotation's last row.
    const Eigen::Isometry3d& com = w.mass_frames[0].com;
    w.up_in_com = to_bt(Eigen::Vector3d(com.linear().row(2).transpose()));
    w.axle_in_com = to_bt(com.inverse() * robot_.drive.axle_midpoint);
  }

  void step() override { world_->step(); }

  void set_motor_target(Wheel wheel, double joint_speed) override {
    world_->motors[static_cast<std::size_t>(wheel)].motor->setVelocityTarget(joint_speed);
  }

  MotorStep motor_step(Wheel wheel) const override {
    const World::Motor& m = world_->motors[static_cast<std::size_t>(wheel)];
    const double impulse = m.motor->getAppliedImpulse(0);
    return {impulse, laws_[static_cast<std::size_t>(wheel)].at_limit(impulse / physics_.dt,
                                                                     m.motor->range())};
  }

  // joints[j] has links[j + 1] as its child, Bullet's link j.
  double joint_position(std::size_t joint) const override {
    return world_->body->getJointPos(static_cast<int>(joint));
  }
  double joint_velocity(std::size_t joint) const override {
    return world_->body->getJointVel(static_cast<int>(joint));
  }

  Eigen::Isometry3d root_pose() const override { return world_->root_pose(); }

  Eigen::Vector3d chassis_com() const override {
    return to_eigen(world_->body->getBaseWorldTransform().getOrigin());
  }

  Eigen::Vector3d point_velocity(const Eigen::Vector3d& point) const override {
    return to_eigen(world_->body->getBaseVel()) + chassis_omega().cross(point - chassis_com());
  }

  // Bullet keeps the base's state at its centre of mass.
  Eigen::Vector3d chassis_com_velocity() const override {
    return to_eigen(world_->body->getBaseVel());
  }

  Eigen::Vector3d chassis_omega() const override { return to_eigen(world_->body->getBaseOmega()); }

  double kinetic_energy() const override { return link_kinetic_energy(*world_->body); }

  bool clearly_sound(const QuickWatchLimits& limits) const override {
    const World& w = *world_;
    const btMultiBody& body = *w.body;
    // Every comparison is false for NaN, which physical_fault() then reports.
    const btMatrix3x3 rotation(body.getWorldToBaseRot().inverse());  // world from base COM
    const btVector3 z_row = rotation.getRow(2);
    const double rise =
        body.getBasePos().z() + z_row.dot(w.axle_in_com) - limits.rest_height;  // [m], of R
    return z_row.dot(w.up_in_com) >= limits.min_up_z && std::abs(rise) <= limits.max_rise &&
           body.getBaseVel().length2() <= limits.max_speed_squared &&
           body.getBaseOmega().length2() <= limits.max_spin_squared;
  }

  // The physics alone, for the benchmark's baseline.
  void step_bare(long long steps) {
    for (long long s = 0; s < steps; ++s) world_->step();
  }

 private:
  RobotDescription robot_;  // with the motors' rotors in the wheels
  PhysicsParams physics_;
  std::array<MotorLaw, 2> laws_;  // by Wheel
  std::unique_ptr<World> world_;
};

}  // namespace

BulletPlant::BulletPlant(const RobotDescription& robot, const PhysicsParams& physics,
                         const DiffDriveGeometry& odometry_geometry, StopToken stop)
    : RigidBodyPlant("bullet", robot, physics, odometry_geometry, stop,
                     std::make_unique<BulletEngine>(robot, physics)) {}

void BulletPlant::step_bullet_only(long long steps) {
  static_cast<BulletEngine&>(engine()).step_bare(steps);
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
