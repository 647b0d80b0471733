#include "plant/bullet/wheel_servo.hpp"

namespace wmr {

WheelServo::WheelServo(btMultiBody* body, int link, const MotorLaw& law, double step)
    : btMultiBodyJointMotor(body, link, 0.0, law.effort * step), law_(law), step_(step) {
  set_speed(0.0);
}

void WheelServo::set_speed(double joint_speed) { range_ = law_.range(joint_speed); }

void WheelServo::createConstraintRows(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  const int first = rows.size();
  btMultiBodyJointMotor::createConstraintRows(rows, data, info);
  // Compliance [(rad/s) per N m s]: the speed error per unit of the servo's impulse.
  const double compliance = 1.0 / (law_.servo_gain * step_);
  for (int i = first; i < rows.size(); ++i) {
    btMultiBodySolverConstraint& row = rows[i];
    // The rigid row's rhs is its speed error times m_jacDiagABInv, the inverse of the row's
    // inverse effective mass; the soft row takes the inverse of that plus the compliance.
    const double inverse_mass = 1.0 / row.m_jacDiagABInv;  // [1 / (kg m^2)]
    const double speed_error = row.m_rhs * inverse_mass;   // [rad/s]
    const double soft = 1.0 / (inverse_mass + compliance);
    row.m_jacDiagABInv = soft;
    row.m_rhs = speed_error * soft;
    row.m_cfm = compliance * soft;
    // The impulse limits are per step: torque times the step.
    row.m_lowerLimit = range_.lower * step_;
    row.m_upperLimit = range_.upper * step_;
  }
}

}  // namespace wmr
