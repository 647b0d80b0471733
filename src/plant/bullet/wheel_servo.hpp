#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include "plant/motor_params.hpp"

namespace wmr {

/// A drive wheel's motor in Bullet, by the law both engines share (MotorLaw): a velocity servo
/// whose torque servo_gain (target - w) is implicit in the wheel speed w at the step's end and
/// clamped to the law's range at the step's start.
///
/// Bullet's btMultiBodyJointMotor is a rigid velocity constraint (infinite gain) with a
/// symmetric impulse limit. This one softens its row: with the gain k and step h, the servo's
/// impulse p = k h (target - w_end) is the constraint w_end + p / (k h) = target, which the
/// solver takes as a constraint-force mixing of 1 / (k h) on the row. MuJoCo's velocity
/// actuator applies the same law; under its Euler integrator it takes the torque from the
/// speed at the step's start, which is why its step stays under the servo's time constant.
class WheelServo final : public btMultiBodyJointMotor {
 public:
  WheelServo(btMultiBody* body, int link, const MotorLaw& law, double step);

  /// The torque range for the next step, from the wheel's joint speed [rad/s] now.
  void set_speed(double joint_speed);
  /// The torque range [N m] of the last step.
  const TorqueRange& range() const { return range_; }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  MotorLaw law_;
  double step_;  // [s]
  TorqueRange range_;
};

}  // namespace wmr
