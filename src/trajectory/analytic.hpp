#pragma once

#include "trajectory/trajectory.hpp"

namespace wmr {

/// The closed-form trajectories: each gives position and velocity analytically.
class LineTrajectory final : public Trajectory {
 public:
  explicit LineTrajectory(const LineParams& params) : params_(params) {}
  ReferenceSample at(double t) const override;

 private:
  LineParams params_;
};

class CircleTrajectory final : public Trajectory {
 public:
  explicit CircleTrajectory(const CircleParams& params) : params_(params) {}
  ReferenceSample at(double t) const override;
  std::optional<double> period() const override;

 private:
  CircleParams params_;
};

class SinusoidTrajectory final : public Trajectory {
 public:
  explicit SinusoidTrajectory(const SinusoidParams& params) : params_(params) {}
  ReferenceSample at(double t) const override;
  std::optional<double> period() const override;

 private:
  SinusoidParams params_;
};

class SpiralTrajectory final : public Trajectory {
 public:
  explicit SpiralTrajectory(const SpiralParams& params) : params_(params) {}
  ReferenceSample at(double t) const override;

 private:
  SpiralParams params_;
};

}  // namespace wmr
