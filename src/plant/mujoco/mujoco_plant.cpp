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
#include "plant/mujoco/mjcf.hpp"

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

// MuJoCo's calls for RigidBodyPlant, on a model compiled once per plant; place() resets its
// state for each run.
class MujocoEngine final : public RigidBodyEngine {
 public:
  // Compiles the robot's MJCF; throws InputError naming the URDF when MuJoCo refuses it.
  MujocoEngine(const RobotDescription& robot, const PhysicsParams& physics,
               const MujocoParams& mujoco, const StopToken& stop)
      : model_(load_mjcf(robot_mjcf(robot, physics, mujoco), robot.source.string(), stop)),
        data_(mj_makeData(model_.get())),
        timestep_(mujoco.timestep),
        axle_(robot.drive.axle_midpoint),
        com_(robot.links[0].inertial_origin.translation()) {
    const mjModel& m = *model_;
    joint_qpos_.assign(robot.joints.size(), -1);
    joint_dof_.assign(robot.joints.size(), -1);
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      if (robot.joints[j].type == JointDescription::Type::kFixed) continue;
      const int id = mj_name2id(&m, mjOBJ_JOINT, robot.joints[j].name.c_str());
      if (id < 0) throw std::logic_error("the MJCF lost joint " + robot.joints[j].name);
      joint_qpos_[j] = m.jnt_qposadr[id];
      joint_dof_[j] = m.jnt_dofadr[id];
    }
    // robot_mjcf writes the left wheel's motor first.
    const std::array<MotorLaw, 2> laws = motor_laws(robot, physics);
    for (const Wheel wheel : {Wheel::kLeft, Wheel::kRight}) {
      const auto index = static_cast<std::size_t>(wheel);
      const std::size_t joint =
          wheel == Wheel::kLeft ? robot.drive.left_joint : robot.drive.right_joint;
      motors_[index] = {static_cast<int>(index), joint_dof_[joint], laws[index],
                        laws[index].range(0.0)};
    }
    gliding_.assign(static_cast<std::size_t>(m.ngeom), false);
    for (int g = 0; g < m.ngeom; ++g) {
      gliding_[static_cast<std::size_t>(g)] =
          m.geom_bodyid[g] != 0 && m.geom_condim[g] == kGlidingCondim;
    }
    jacobian_.resize(3 * static_cast<std::size_t>(m.nv));
    along_.resize(static_cast<std::size_t>(m.nv));
    response_.resize(static_cast<std::size_t>(m.nv));
  }

  double step_size() const override { return timestep_; }

  void place(const Eigen::Isometry3d& world_from_root) override {
    mjData& d = *data_;
    // A reset model and data repeat a run exactly: every run starts from the same state.
    mj_resetData(model_.get(), &d);
    Eigen::Isometry3d root = world_from_root;
    // MuJoCo finds a contact only where the distance is not above zero (the geoms' margin),
    // and the lowest points stand at zero up to the rounding of the turned pose, a little above
    // it at some headings: there the caster touches one step late, and the settled robot ends
    // 4 um (13 um with 2 N m motors) from where it ends at others, which a sliding start then
    // grows to millimetres. A nanometre down puts every contact below zero at any heading.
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
    for (Motor& motor : motors_) set_torque_range(motor);  // at rest
  }

  void step() override {
    apply_gliding_drag();
    for (Motor& motor : motors_) set_torque_range(motor);
    mj_step(model_.get(), data_.get());
  }

  void set_motor_target(Wheel wheel, double joint_speed) override {
    data_->ctrl[motors_[static_cast<std::size_t>(wheel)].actuator] = joint_speed;
  }

  MotorStep motor_step(Wheel wheel) const override {
    const Motor& motor = motors_[static_cast<std::size_t>(wheel)];
    // The torque this step applied: computed from the state it started from, clamped.
    const double torque = data_->actuator_force[motor.actuator];
    return {torque * timestep_, motor.law.at_limit(torque, motor.range)};
  }

  double joint_position(std::size_t joint) const override {
    return data_->qpos[joint_qpos_[joint]];
  }
  double joint_velocity(std::size_t joint) const override { return data_->qvel[joint_dof_[joint]]; }

  Eigen::Isometry3d root_pose() const override {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = quaternion_at(data_->qpos + 3).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(data_->qpos[0], data_->qpos[1], data_->qpos[2]);
    return pose;
  }

  Eigen::Vector3d chassis_com() const override { return root_pose() * com_; }

  Eigen::Vector3d point_velocity(const Eigen::Vector3d& point) const override {
    const mjtNum* qpos = data_->qpos;
    const mjtNum* qvel = data_->qvel;
    const Eigen::Vector3d origin(qpos[0], qpos[1], qpos[2]);
    return Eigen::Vector3d(qvel[0], qvel[1], qvel[2]) + chassis_omega().cross(point - origin);
  }

  Eigen::Vector3d chassis_com_velocity() const override {
    // The free joint's origin velocity plus the turn of the centre of mass about it.
    const mjtNum* qvel = data_->qvel;
    const Eigen::Vector3d com_offset = quaternion_at(data_->qpos + 3).toRotationMatrix() * com_;
    return Eigen::Vector3d(qvel[0], qvel[1], qvel[2]) + chassis_omega().cross(com_offset);
  }

  Eigen::Vector3d chassis_omega() const override {
    // A free joint's angular velocity is in the body's own frame.
    const mjtNum* qvel = data_->qvel;
    return quaternion_at(data_->qpos + 3) * Eigen::Vector3d(qvel[3], qvel[4], qvel[5]);
  }

  double kinetic_energy() const override {
    // With the mass matrix of the last step's start: it moves by a fraction of a millimetre
    // per step, far below what the channel shows.
    std::vector<mjtNum> momentum(static_cast<std::size_t>(model_->nv));
    mj_mulM(model_.get(), data_.get(), momentum.data(), data_->qvel);
    double kinetic = 0.0;
    for (int i = 0; i < model_->nv; ++i) kinetic += 0.5 * data_->qvel[i] * momentum[i];
    return kinetic;
  }

  bool clearly_sound(const QuickWatchLimits& limits) const override {
    if (diverged()) return false;
    // The root's rotation from its unit quaternion, as Eigen's toRotationMatrix() builds it.
    const mjtNum* q = data_->qpos + 3;  // w, x, y, z
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    Eigen::Matrix3d rotation;
    rotation << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
        2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
        2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
    const double rise = data_->qpos[2] + rotation.row(2).dot(axle_) - limits.rest_height;  // [m]
    // The free joint's angular velocity is in the root frame; turning it keeps its length.
    const mjtNum* qvel = data_->qvel;
    const Eigen::Vector3d omega_in_root(qvel[3], qvel[4], qvel[5]);
    const Eigen::Vector3d com_velocity =
        Eigen::Vector3d(qvel[0], qvel[1], qvel[2]) + rotation * omega_in_root.cross(com_);
    // Every comparison is false for NaN, which physical_fault() then reports.
    return rotation(2, 2) >= limits.min_up_z && std::abs(rise) <= limits.max_rise &&
           com_velocity.squaredNorm() <= limits.max_speed_squared &&
           omega_in_root.squaredNorm() <= limits.max_spin_squared;
  }

  std::optional<std::string> engine_fault(double t) const override {
    if (!diverged()) return std::nullopt;
    // MuJoCo resets the state of a simulation that produced bad numbers; the run is void.
    return "the MuJoCo simulation diverged (bad positions, speeds or accelerations; first seen "
           "at t = " +
           format_decimal(t, 3) + " s)";
  }

  // Bare MuJoCo steps, for the benchmark's baseline.
  void step_bare(long long steps) {
    for (long long s = 0; s < steps; ++s) mj_step(model_.get(), data_.get());
  }

 private:
  struct Motor {
    int actuator = 0;
    int dof = 0;  // of the wheel's joint
    MotorLaw law;
    TorqueRange range;  // [N m], of the last step
  };

  // The law's torque range at the wheel's speed at the start of the step, as the Bullet plant
  // takes it; a fixed range (no torque-speed line) stays as the MJCF wrote it.
  void set_torque_range(Motor& motor) {
    if (!motor.law.dc_motor()) return;
    motor.range = motor.law.range(data_->qvel[motor.dof]);
    mjtNum* range = model_->actuator_forcerange + 2 * static_cast<std::ptrdiff_t>(motor.actuator);
    range[0] = motor.range.lower;
    range[1] = motor.range.upper;
  }

  // The robot geom of a contact with the ground, if it glides; -1 otherwise.
  int gliding_geom(const mjContact& contact) const {
    for (const int g : {contact.geom1, contact.geom2}) {
      if (gliding_[static_cast<std::size_t>(g)]) return g;
    }
    return -1;
  }

  // Coulomb's drag on each gliding contact of the last step, as a generalised force for the
  // next: friction x its normal force, against the sliding velocity of the contact point. It
  // never exceeds half the force that stops that point within one step, so that a glider
  // comes to rest instead of chattering about it (two gliders on one body may brake one
  // motion). The drag lags the normal force by a step, as the servo's torque does.
  void apply_gliding_drag() {
    const mjModel& m = *model_;
    mjData& d = *data_;
    mju_zero(d.qfrc_applied, m.nv);
    const auto nv = static_cast<std::size_t>(m.nv);
    for (int c = 0; c < d.ncon; ++c) {
      const mjContact& contact = d.contact[c];
      const int geom = gliding_geom(contact);
      if (geom < 0) continue;
      std::array<mjtNum, 6> wrench{};
      mj_contactForce(&m, &d, c, wrench.data());
      const double normal_force = wrench[0];  // [N]
      if (!(normal_force > 0.0)) continue;
      const int body = m.geom_bodyid[geom];
      mj_jac(&m, &d, jacobian_.data(), nullptr, contact.pos, body);
      Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // of the contact point [m/s]
      for (std::size_t row = 0; row < 3; ++row) {
        for (std::size_t j = 0; j < nv; ++j) velocity[row] += jacobian_[row * nv + j] * d.qvel[j];
      }
      const Eigen::Vector3d normal(contact.frame[0], contact.frame[1], contact.frame[2]);
      const Eigen::Vector3d sliding = velocity - velocity.dot(normal) * normal;
      const double speed = sliding.norm();
      if (!(speed > 0.0)) continue;
      const Eigen::Vector3d direction = sliding / speed;
      // The point's inverse mass along its sliding direction: u' J M^-1 J' u.
      for (std::size_t j = 0; j < nv; ++j) {
        along_[j] = jacobian_[j] * direction.x() + jacobian_[nv + j] * direction.y() +
                    jacobian_[2 * nv + j] * direction.z();
      }
      mj_solveM(&m, &d, response_.data(), along_.data(), 1);
      double inverse_mass = 0.0;  // [1/kg]
      for (std::size_t j = 0; j < nv; ++j) inverse_mass += along_[j] * response_[j];
      const double coulomb =
          m.geom_friction[3 * static_cast<std::ptrdiff_t>(geom)] * normal_force;  // [N]
      const double stopping = 0.5 * speed / (inverse_mass * timestep_);
      const Eigen::Vector3d drag = -std::min(coulomb, stopping) * direction;
      const mjtNum force[3] = {drag.x(), drag.y(), drag.z()};
      const mjtNum torque[3] = {0.0, 0.0, 0.0};
      mj_applyFT(&m, &d, force, torque, contact.pos, body, d.qfrc_applied);
    }
  }

  bool diverged() const {
    return data_->warning[mjWARN_BADQPOS].number > 0 || data_->warning[mjWARN_BADQVEL].number > 0 ||
           data_->warning[mjWARN_BADQACC].number > 0;
  }

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  double timestep_;              // [s]
  std::array<Motor, 2> motors_;  // by Wheel
  std::vector<int> joint_qpos_;  // per URDF joint, its angle's address in qpos (-1: fixed)
  std::vector<int> joint_dof_;   // per URDF joint, its speed's address in qvel (-1: fixed)
  std::vector<bool> gliding_;    // per geom: its contacts take apply_gliding_drag()'s drag
  // Scratch for apply_gliding_drag(): a contact point's 3 x nv Jacobian, its row along the
  // sliding direction, and M^-1 times that row.
  std::vector<mjtNum> jacobian_, along_, response_;
  Eigen::Vector3d axle_;  // R, in the root frame [m]
  Eigen::Vector3d com_;   // the chassis's centre of mass, in the root frame [m]
};

}  // namespace

MujocoPlant::MujocoPlant(const RobotDescription& robot, const PhysicsParams& physics,
                         const MujocoParams& mujoco, const DiffDriveGeometry& odometry_geometry,
                         StopToken stop)
    : RigidBodyPlant("mujoco", robot, physics, odometry_geometry, stop,
                     std::make_unique<MujocoEngine>(robot, physics, mujoco, stop)) {}

void MujocoPlant::step_mujoco_only(long long steps) {
  static_cast<MujocoEngine&>(engine()).step_bare(steps);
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
  const std::string mjcf =
      robot_mjcf(*setup.model, setup.physics, std::get<MujocoParams>(setup.settings));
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
                  return std::make_unique<MujocoPlant>(*setup.model, setup.physics,
                                                       std::get<MujocoParams>(setup.settings),
                                                       setup.believed_geometry, setup.stop);
                },
                [](const PlantSetup& setup) { check_mjcf_builds(setup); }});
}

}  // namespace wmr
