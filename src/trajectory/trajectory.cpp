#include "trajectory/trajectory.hpp"

#include "trajectory/analytic.hpp"
#include "trajectory/mixed.hpp"
#include "trajectory/samples.hpp"

namespace wmr {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
// Clang before 17 does not deduce an aggregate's template arguments by itself.
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace

std::unique_ptr<Trajectory> make_trajectory(const TrajectoryParams& params) {
  return std::visit(Overloaded{
                        [](const LineParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<LineTrajectory>(p);
                        },
                        [](const CircleParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<CircleTrajectory>(p);
                        },
                        [](const SinusoidParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<SinusoidTrajectory>(p);
                        },
                        [](const SpiralParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<SpiralTrajectory>(p);
                        },
                        [](const MixedParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<MixedTrajectory>(p);
                        },
                        [](const SamplesParams& p) -> std::unique_ptr<Trajectory> {
                          return std::make_unique<SamplesTrajectory>(p);
                        },
                    },
                    params);
}

std::string_view trajectory_type_name(const TrajectoryParams& params) {
  return std::visit([](const auto& p) { return std::remove_cvref_t<decltype(p)>::kType; }, params);
}

}  // namespace wmr
