#include "plant/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "model/standing_pose.hpp"
#include "plant/mujoco/mjcf.hpp"
#include "plant/odometry.hpp"
#include "plant/physics_channels.hpp"
#include "plant/runaway.hpp"

namespace wmr {

namespace {

// [m], how far below the standing pose the robot starts (MujocoPlant::reset).
constexpr double kStartOverlap = 1e-9;

// The name of the model's one file in MuJoCo's virtual file system.
constexpr const char* kModelFile = "wmr_robot.xml";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// MuJoCo's own handlers write MUJOCO_LOG.TXT into the working folder and print on stdout, -q
// or not. Its warnings need no text here: a run reads their counters in mjData (diverged()).
extern "C" void drop_mujoco_warning(const char* /*message*/) {}

// An error of MuJoCo's must not return into it (its default handler exits the process): it
// ends the run as an internal fault, in MuJoCo's words.
extern "C" void throw_mujoco_error(const char* message) {
  throw std::runtime_error(std::string("MuJoCo: ") + message);
}

// Puts the handlers in place once, before the first model is built (by any thread).
void quiet_mujoco() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = drop_mujoco_warning;
    mju_user_error = throw_mujoco_error;
  });
}

// MJCF text into a compiled model, through a virtual file system (MuJoCo 2.2 has no API to
// build a model in memory): the model, or nothing with MuJoCo's reason in `error`.
mjModel* compile_mjcf(const std::string& text, std::string& error) {
  // mjVFS holds its file table inline (about 2 MB): never on the stack.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(text.size())) != 0) {
    error = "no room for the model in its virtual file system";
    return nullptr;
  }
  const int file = mj_findFileVFS(vfs.get(), kModelFile);
  std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[file]));
  std::array<char, 1000> reason{};
  // Sweeps build plants on several threads; MuJoCo 2.2 does not promise that its XML parser
  // and compiler may run concurrently, so one model is compiled at a time. Never destroyed: a
  // compile that was given up may still hold it when the process exits.
  static std::mutex& compiling = *new std::mutex;
  const std::lock_guard lock(compiling);
  mjModel* model =
      mj_loadXML(kModelFile, vfs.get(), reason.data(), static_cast<int>(reason.size()));
  if (!model) error = reason.data();
  return model;
}

// A compile on a thread of its own, shared with the caller that waits for it: the caller may
// give it up on a stop, and the compile then deletes what it made.
struct Compile {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  bool given_up = false;
  mjModel* model = nullptr;
  std::string error;
  std::exception_ptr fault;  // one of MuJoCo's errors (throw_mujoco_error)
};

// The compiled model of MJCF `text`. A robot within every stated limit (1,000 links with 60
// shapes each) takes MuJoCo 15 s, in one call that cannot be interrupted: the compile runs on
// a thread of its own and a stop gives it up at once (Interrupted), leaving it to finish alone.
// Throws InputError naming `source` with MuJoCo's reason.
std::unique_ptr<mjModel, ModelDeleter> load_mjcf(const std::string& text, const std::string& source,
                                                 const StopToken& stop) {
  quiet_mujoco();
  const auto compile = std::make_shared<Compile>();
  std::thread([compile, text] {
    std::string error;
    mjModel* model = nullptr;
    std::exception_ptr fault;
    try {
      model = compile_mjcf(text, error);
    } catch (...) {
      fault = std::current_exception();
    }
    const std::lock_guard lock(compile->mutex);
    if (compile->given_up) {
      if (model) mj_deleteModel(model);
      return;
    }
    compile->model = model;
    compile->error = std::move(error);
    compile->fault = fault;
    compile->done = true;
    compile->finished.notify_all();
  }).detach();
  constexpr std::chrono::milliseconds kStopPoll{50};
  std::unique_lock lock(compile->mutex);
  while (!compile->finished.wait_for(lock, kStopPoll, [&] { return compile->done; })) {
    if (stop.stop_requested()) {
      compile->given_up = true;
      throw Interrupted(stop.signal());
    }
  }
  if (compile->fault) std::rethrow_exception(compile->fault);
  std::unique_ptr<mjModel, ModelDeleter> model(compile->model);
  if (!model) {
    // MuJoCo's reasons run over several lines: one line of them, not escaped newlines.
    std::string why = compile->error;
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw InputError(shown(source, 200) + ": MuJoCo cannot build the robot: " + one_line(why));
  }
  return model;
}

Eigen::Quaterniond quaternion_at(const mjtNum* wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

}  // namespace

// The compiled model, built once per plant, and the state of one run, reset by reset().
struct MujocoPlant::World {
  struct Motor {
    int actuator = 0;
    int qpos = 0;                 // address of the wheel joint's angle in qpos
    int dof = 0;                  // address of its speed in qvel
    double sign = 1.0;            // +1 when positive joint speed drives the robot forward
    double max_speed = 0.0;       // [rad/s], the joint's velocity limit (0: none)
    double effort = 0.0;          // [N m], the motor's torque limit
    double torque_sum = 0.0;      // [N m s], over the current controller period
    double previous_angle = 0.0;  // [rad], forward-positive, for odometry
  };

  World(std::unique_ptr<mjModel, ModelDeleter> compiled, const DiffDriveGeometry& believed)
      : model(std::move(compiled)), data(mj_makeData(model.get())), odometry(believed) {}

  void find_joints(const RobotDescription& robot, const PhysicsParams& physics);
  Eigen::Isometry3d root_pose() const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = quaternion_at(data->qpos + 3).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(data->qpos[0], data->qpos[1], data->qpos[2]);
    return pose;
  }
  // The root frame's origin velocity [m/s] and angular velocity [rad/s], both in the world.
  Eigen::Vector3d root_velocity() const { return {data->qvel[0], data->qvel[1], data->qvel[2]}; }
  Eigen::Vector3d root_omega() const {
    // A free joint's angular velocity is in the body's own frame.
    return quaternion_at(data->qpos + 3) *
           Eigen::Vector3d(data->qvel[3], data->qvel[4], data->qvel[5]);
  }
  bool diverged() const {
    return data->warning[mjWARN_BADQPOS].number > 0 || data->warning[mjWARN_BADQVEL].number > 0 ||
           data->warning[mjWARN_BADQACC].number > 0;
  }

  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  Motor left, right;
  std::vector<int> joint_qpos;  // per URDF joint, its angle's address in qpos (-1: fixed)
  int period_steps = 0;
  int saturated_steps = 0;  // physics steps of the period in which a motor hit its limit
  Odometry odometry;
  double rest_height = 0.0;  // [m], R's height once settled
  RunawayLimits runaway;
  // Faults are looked for after every physics step from t = 0 on; the first one is kept.
  bool watching = false;
  long long steps_since_start = 0;
  std::optional<std::string> fault;

  // After settling: the resting height and the limits; faults are watched from now on.
  void start_watch(const RobotDescription& robot, const PhysicsParams& physics);
  // The state clearly within every fault limit, by a margin far above the rounding in which
  // this test and physical_fault() differ; otherwise physical_fault() decides alone. It runs
  // after every step, so it reads MuJoCo's state as it is and compares the chassis's up axis
  // with a precomputed cosine and squared speeds with squared limits: no isometry, acos, square
  // root or message.
  bool clearly_sound() const;
  struct QuickWatch {
    Eigen::Vector3d axle;            // R, in the root frame [m]
    Eigen::Vector3d com;             // the chassis's centre of mass, in the root frame [m]
    double min_up_z = 0.0;           // of the root's z axis in the world: cos(max_tilt), margin
    double max_rise = 0.0;           // [m], of R above or below its resting height
    double max_speed_squared = 0.0;  // [m^2/s^2]
    double max_spin_squared = 0.0;   // [rad^2/s^2]
  } quick;
};

void MujocoPlant::World::start_watch(const RobotDescription& robot, const PhysicsParams& physics) {
  rest_height = (root_pose() * robot.drive.axle_midpoint).z();
  runaway = runaway_limits(robot, physics);
  quick.axle = robot.drive.axle_midpoint;
  quick.com = robot.links[0].inertial_origin.translation();
  // 1e-9 (as a cosine, in metres and as a fraction of the limits) is millions of times the
  // rounding of either computation, or of the root quaternion's norm; within it of a limit,
  // physical_fault() decides.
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

bool MujocoPlant::World::clearly_sound() const {
  if (diverged()) return false;
  // The root's rotation from its unit quaternion, as Eigen's toRotationMatrix() builds it.
  const mjtNum* q = data->qpos + 3;  // w, x, y, z
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d rotation;
  rotation << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
  const double rise = data->qpos[2] + rotation.row(2).dot(quick.axle) - rest_height;  // [m]
  // The free joint's angular velocity is in the root frame; turning it keeps its length.
  const Eigen::Vector3d omega_in_root(data->qvel[3], data->qvel[4], data->qvel[5]);
  const Eigen::Vector3d com_velocity =
      Eigen::Vector3d(data->qvel[0], data->qvel[1], data->qvel[2]) +
      rotation * omega_in_root.cross(quick.com);
  // Every comparison is false for NaN, which physical_fault() then reports.
  return rotation(2, 2) >= quick.min_up_z && std::abs(rise) <= quick.max_rise &&
         com_velocity.squaredNorm() <= quick.max_speed_squared &&
         omega_in_root.squaredNorm() <= quick.max_spin_squared;
}

void MujocoPlant::World::find_joints(const RobotDescription& robot, const PhysicsParams& physics) {
  const mjModel& m = *model;
  joint_qpos.assign(robot.joints.size(), -1);
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    if (robot.joints[j].type == JointDescription::Type::kFixed) continue;
    const int id = mj_name2id(&m, mjOBJ_JOINT, robot.joints[j].name.c_str());
    if (id < 0) throw std::logic_error("the MJCF lost joint " + robot.joints[j].name);
    joint_qpos[j] = m.jnt_qposadr[id];
  }
  const auto setup = [&](Motor& motor, std::size_t joint_index, int actuator) {
    const JointDescription& joint = robot.joints[joint_index];
    const int id = mj_name2id(&m, mjOBJ_JOINT, joint.name.c_str());
    motor.actuator = actuator;
    motor.qpos = m.jnt_qposadr[id];
    motor.dof = m.jnt_dofadr[id];
    motor.sign = (joint.origin.linear() * joint.axis).y() > 0.0 ? 1.0 : -1.0;
    motor.max_speed = joint.max_velocity;
    motor.effort = physics.wheel_effort.value_or(joint.effort);
  };
  // robot_mjcf writes the left wheel's motor first.
  setup(left, robot.drive.left_joint, 0);
  setup(right, robot.drive.right_joint, 1);
}

MujocoPlant::MujocoPlant(const RobotDescription& robot, const PhysicsParams& physics,
                         const MujocoParams& mujoco, const DiffDriveGeometry& odometry_geometry,
                         StopToken stop)
    : robot_(robot), physics_(physics), mujoco_(mujoco), stop_(stop) {
  world_ = std::make_unique<World>(
      load_mjcf(robot_mjcf(robot_, physics_, mujoco_), robot_.source.string(), stop_),
      odometry_geometry);
  world_->find_joints(robot_, physics_);
  reset({});
}

MujocoPlant::~MujocoPlant() = default;

void MujocoPlant::reset(const Pose2& pose) {
  World& w = *world_;
  mjData& d = *w.data;
  // A reset model and data repeat a run exactly: every run starts from the same state.
  mj_resetData(w.model.get(), &d);
  Eigen::Isometry3d root = standing_pose(robot_, pose);
  // MuJoCo finds a contact only where the distance is not above zero (the geoms' margin), and
  // the lowest points stand at zero up to the rounding of the turned pose, a little above it at
  // some headings: there the caster touches one step late, and the settled robot ends 4 um
  // (13 um with 2 N m motors) from where it ends at others, which a sliding start then grows to
  // millimetres. A nanometre down puts every contact below zero at any heading.
  root.translation().z() -= kStartOverlap;
  const Eigen::Quaterniond q(root.linear());
  const double placement[] = {root.translation().x(),
                              root.translation().y(),
                              root.translation().z(),
                              q.w(),
                              q.x(),
                              q.y(),
                              q.z()};
  std::copy(std::begin(placement), std::end(placement), d.qpos);
  w.odometry.reset(pose);
  w.watching = false;
  w.steps_since_start = 0;
  w.fault.reset();
  apply({0.0, 0.0});

  // Settle on the wheels with the motors holding still, then start the clock, the odometry
  // and the fault watch.
  step_physics(std::llround(physics_.settle_time / mujoco_.timestep));
  w.odometry.reset(this->pose());
  w.start_watch(robot_, physics_);
  for (World::Motor* m : {&w.left, &w.right}) {
    m->previous_angle = m->sign * d.qpos[m->qpos];
    m->torque_sum = 0.0;
  }
  w.period_steps = 0;
  w.saturated_steps = 0;
}

void MujocoPlant::apply(const WheelSpeeds& target) {
  World& w = *world_;
  auto set = [&](World::Motor& m, double speed) {
    if (m.max_speed > 0.0) speed = std::clamp(speed, -m.max_speed, m.max_speed);
    w.data->ctrl[m.actuator] = m.sign * speed;
  };
  set(w.left, target.left);
  set(w.right, target.right);
  w.period_steps = 0;
  w.saturated_steps = 0;
  w.left.torque_sum = 0.0;
  w.right.torque_sum = 0.0;
}

void MujocoPlant::step_physics(long long steps) {
  World& w = *world_;
  const mjModel* m = w.model.get();
  mjData& d = *w.data;
  for (long long s = 0; s < steps; ++s) {
    stop_.throw_if_stopped();
    mj_step(m, &d);
    ++w.period_steps;
    if (w.watching) {
      ++w.steps_since_start;
      if (!w.fault && !w.clearly_sound()) w.fault = physical_fault();
    }
    double travel[2];  // forward wheel travel over the step [rad]
    int side = 0;
    bool saturated = false;
    for (World::Motor* motor : {&w.left, &w.right}) {
      // The torque this step applied: computed from the state it started from, clamped.
      const double torque = d.actuator_force[motor->actuator];
      motor->torque_sum += motor->sign * torque * mujoco_.timestep;
      saturated |= std::abs(torque) >= motor->effort * (1.0 - 1e-9);
      const double angle = motor->sign * d.qpos[motor->qpos];
      travel[side++] = angle - motor->previous_angle;
      motor->previous_angle = angle;
    }
    w.saturated_steps += saturated;
    // Dead reckoning with the robot's believed geometry, at the encoder rate.
    w.odometry.update(travel[1], travel[0]);
  }
}

void MujocoPlant::step_mujoco_only(long long steps) {
  for (long long s = 0; s < steps; ++s) mj_step(world_->model.get(), world_->data.get());
}

void MujocoPlant::advance(double dt) { step_physics(std::llround(dt / mujoco_.timestep)); }

Pose2 MujocoPlant::pose() const {
  const Eigen::Isometry3d root = world_->root_pose();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Matrix3d& rot = root.linear();
  return {r.x(), r.y(), std::atan2(rot(1, 0), rot(0, 0))};
}

std::optional<WheelAngles> MujocoPlant::wheel_angles() const {
  // The angles of the last physics step, as its odometry read them.
  return WheelAngles{world_->right.previous_angle, world_->left.previous_angle};
}

Pose2 MujocoPlant::feedback_pose() const {
  return physics_.feedback == Feedback::kOdometry ? world_->odometry.pose() : pose();
}

RobotSnapshot MujocoPlant::snapshot() const {
  RobotSnapshot s;
  s.root = world_->root_pose();
  s.joints.assign(robot_.joints.size(), 0.0);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    const int address = world_->joint_qpos[j];
    if (address >= 0) s.joints[j] = world_->data->qpos[address];
  }
  return s;
}

std::optional<std::string> MujocoPlant::fault() const { return world_->fault; }

std::optional<std::string> MujocoPlant::physical_fault() const {
  const World& w = *world_;
  const double t = static_cast<double>(w.steps_since_start) * mujoco_.timestep;  // [s]
  if (w.diverged()) {
    // MuJoCo resets the state of a simulation that produced bad numbers; the run is void.
    return "the MuJoCo simulation diverged (bad positions, speeds or accelerations; first seen "
           "at t = " +
           format_decimal(t, 3) + " s)";
  }
  const Eigen::Isometry3d root = w.root_pose();
  // The chassis's up axis against the world's: the tilt whatever the heading.
  const double tilt = std::acos(std::clamp(root.linear()(2, 2), -1.0, 1.0));
  const double rise = (root * robot_.drive.axle_midpoint).z() - w.rest_height;
  if (auto fault = posture_fault(tilt, rise, physics_, t)) return fault;
  // The chassis's centre of mass, as the Bullet plant measures it.
  const Eigen::Vector3d com_offset = root.linear() * robot_.links[0].inertial_origin.translation();
  const Eigen::Vector3d omega = w.root_omega();
  return runaway_fault(w.runaway, (w.root_velocity() + omega.cross(com_offset)).norm(),
                       omega.norm(), t);
}

std::vector<std::string> MujocoPlant::extra_channel_names() const {
  return physics_channel_names();
}

void MujocoPlant::extra_channels(std::span<double> out) const {
  const World& w = *world_;
  const mjData& d = *w.data;
  const Eigen::Isometry3d root = w.root_pose();
  const Eigen::Matrix3d& rot = root.linear();
  const Eigen::Vector3d r = root * robot_.drive.axle_midpoint;
  const Eigen::Vector3d forward = Eigen::Vector3d(rot(0, 0), rot(1, 0), 0.0).normalized();
  const Eigen::Vector3d left{-forward.y(), forward.x(), 0.0};
  const Eigen::Vector3d origin_velocity = w.root_velocity();
  const Eigen::Vector3d omega = w.root_omega();
  auto point_velocity = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return origin_velocity + omega.cross(p - root.translation());
  };
  auto wheel = [&](const World::Motor& m, std::size_t joint) {
    const double speed = m.sign * d.qvel[m.dof];
    const Eigen::Vector3d centre = root * robot_.joints[joint].origin.translation();
    // Slip [m/s]: how much faster the tread turns than the wheel centre moves forward.
    const double slip = robot_.drive.wheel_radius * speed - point_velocity(centre).dot(forward);
    const double torque = w.period_steps ? m.torque_sum / (w.period_steps * mujoco_.timestep) : 0.0;
    return std::array<double, 3>{speed, torque, slip};
  };
  const auto right_wheel = wheel(w.right, robot_.drive.right_joint);
  const auto left_wheel = wheel(w.left, robot_.drive.left_joint);
  const Pose2 truth = pose();
  const Eigen::Vector3d com = root * robot_.links[0].inertial_origin.translation();
  // The kinetic energy [J] with the mass matrix of the last step's start: it moves by a
  // fraction of a millimetre per step, far below what the channel shows.
  std::vector<mjtNum> momentum(static_cast<std::size_t>(w.model->nv));
  mj_mulM(w.model.get(), &d, momentum.data(), d.qvel);
  double kinetic = 0.0;
  for (int i = 0; i < w.model->nv; ++i) kinetic += 0.5 * d.qvel[i] * momentum[i];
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
      point_velocity(r).dot(left),
      w.odometry.pose().x,
      w.odometry.pose().y,
      w.odometry.pose().theta,
      std::hypot(w.odometry.pose().x - truth.x, w.odometry.pose().y - truth.y),
      point_velocity(com).norm(),
      kinetic};
  std::copy(std::begin(values), std::end(values), out.begin());
}

std::string mujoco_engine_version() { return std::string("MuJoCo ") + mj_versionString(); }

namespace {

// MuJoCo's compiler has rules of its own (its XML parser's nesting limit): compiling the model
// is the only sure check. A sweep checks every value's model, most of them alike: each text
// that compiled is remembered (by its hash; a few thousand at most) and not compiled again.
void check_mjcf_builds(const PlantSetup& setup) {
  constexpr std::size_t kRemembered = 4096;
  static std::mutex mutex;
  static std::set<std::size_t> compiled;
  const std::string mjcf = robot_mjcf(*setup.model, setup.physics, setup.mujoco);
  const std::size_t key = std::hash<std::string>{}(mjcf);
  {
    const std::lock_guard lock(mutex);
    if (compiled.count(key) != 0) return;
  }
  load_mjcf(mjcf, setup.model->source.string(), setup.stop);
  const std::lock_guard lock(mutex);
  if (compiled.size() < kRemembered) compiled.insert(key);
}

}  // namespace

void register_mujoco_plant(PlantRegistry& registry) {
  registry.add({"mujoco", true, [] { return mujoco_engine_version(); },
                [](const PlantSetup& setup) -> std::unique_ptr<Plant> {
                  return std::make_unique<MujocoPlant>(*setup.model, setup.physics, setup.mujoco,
                                                       setup.believed_geometry, setup.stop);
                },
                [](const PlantSetup& setup) { check_mjcf_builds(setup); }});
}

}  // namespace wmr
