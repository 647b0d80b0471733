#pragma once

#include <array>

#include "core/params.hpp"

namespace wmr {

/// How MuJoCo integrates velocities.
enum class MujocoIntegrator {
  kEuler,     // semi-implicit Euler: the motors' velocity feedback is explicit
  kImplicit,  // implicit in velocity: stiff velocity feedback stays stable at large steps
};
constexpr auto enum_names(MujocoIntegrator) {
  return std::array{EnumName<MujocoIntegrator>{MujocoIntegrator::kEuler, "euler"},
                    EnumName<MujocoIntegrator>{MujocoIntegrator::kImplicit, "implicit"}};
}

/// The shape of MuJoCo's friction cone.
enum class MujocoCone { kPyramidal, kElliptic };
constexpr auto enum_names(MujocoCone) {
  return std::array{EnumName<MujocoCone>{MujocoCone::kPyramidal, "pyramidal"},
                    EnumName<MujocoCone>{MujocoCone::kElliptic, "elliptic"}};
}

/// Settings of the MuJoCo plant that have no Bullet counterpart (scenario key `mujoco`). The
/// rest (gravity, friction, settling, feedback, fault limits) come from `physics`. The
/// defaults are the measured choices of docs/physics-mujoco.md.
struct MujocoParams {
  double timestep = 0.0025;  // [s], MuJoCo's step; it must divide controller.dt
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;
  // [N m s/rad], gain of the wheels' velocity motors. Euler is stable up to about
  // wheel_kv * timestep = 0.04 on this robot; the lag behind the target is torque / wheel_kv.
  double wheel_kv = 15.0;
  MujocoCone cone = MujocoCone::kElliptic;
  double impratio = 10.0;           // friction-to-normal impedance ratio of the contacts
  double contact_timeconst = 0.01;  // [s], solref: how fast a contact's penetration recovers
  double contact_dampratio = 1.0;   // solref: its damping ratio (1: critical)
  int noslip_iterations = 0;        // of MuJoCo's no-slip solver, after the main one

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.timestep, {.name = "timestep",
                         .unit = "s",
                         .doc = "MuJoCo's step; it must divide controller.dt",
                         .range = positive(),
                         .default_text = "0.0025 s; below 1.5 times the wheels' grip limit "
                                         "in physics.friction, 3/4 of a sliding wheel's servo "
                                         "stability limit 2 I / wheel_kv (0.25 ms on the "
                                         "shipped robot); then the largest step below that "
                                         "divides controller.dt"});
    v.field(s.integrator,
            {.name = "integrator", .doc = "euler (semi-implicit) or implicit in velocity"});
    v.field(s.wheel_kv, {.name = "wheel_kv",
                         .unit = "N m s/rad",
                         .doc = "gain of the wheels' velocity motors, torque-limited to their "
                                "effort",
                         .range = positive()});
    v.field(s.cone, {.name = "cone", .doc = "the friction cone: pyramidal or elliptic"});
    v.field(s.impratio, {.name = "impratio",
                         .doc = "friction-to-normal impedance ratio of the contacts",
                         .range = positive()});
    v.field(s.contact_timeconst,
            {.name = "contact_timeconst",
             .unit = "s",
             .doc = "solref time constant of the contacts; MuJoCo keeps it at least 2 timesteps",
             .range = positive()});
    v.field(s.contact_dampratio, {.name = "contact_dampratio",
                                  .doc = "solref damping ratio of the contacts (1: critical)",
                                  .range = positive()});
    v.field(s.noslip_iterations,
            {.name = "noslip_iterations",
             .doc = "iterations of the no-slip solver, which removes the soft contacts' creep",
             .range = whole(0, 1000)});
  }
};

}  // namespace wmr
