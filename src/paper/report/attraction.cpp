#include "paper/attraction.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"

namespace wmr::reproduce {

namespace {

// The four loops compared: the cos e_theta guard at its default or nearly off, the 30 rad/s
// wheel limit on or off.
struct Configuration {
  const char* label;
  double guard_min_cos;
  bool wheel_limit;
};
constexpr std::array<Configuration, 4> kConfigurations{
    {{"guard 0.1, wheel limit 30 rad/s", 0.1, true},
     {"guard 0.1, no wheel limit", 0.1, false},
     {"guard 1e-9, wheel limit 30 rad/s", 1e-9, true},
     {"guard 1e-9, no wheel limit", 1e-9, false}}};
constexpr double kScenarioWheelLimit = 30.0;                 // [rad/s], the scenarios'
const std::vector<double> kStartDistances{-0.03, 0.1, 0.5};  // e_l0 [m]
constexpr std::size_t kPerAngle = 24;
// The gains compared: the mixed path's k_theta, and one just inside the held step's limit
// (-2/dt + V/rho = -35 1/s at V = 0.25 m/s, dt = 0.05 s); k_l = -1 1/s settles e_l within the
// run.
constexpr std::array<double, 2> kHeadingGains{-10.0, -34.0};
constexpr double kDistanceGain = -1.0;
// The figure's slice: the gain near the limit, at e_l0 = -0.03 m.
constexpr double kSliceGain = -34.0;
constexpr std::size_t kSliceDistance = 0;

// The slice of one configuration, as gnuplot rows e_theta0 phi0 converged, then two blank
// lines to end the data block.
constexpr const char* kAttractionScript =
    "set multiplot layout 2,2 title 'Starts that converge (blue; orange: do not) at e_{l,0} = "
    "-0.03 m, straight carrot at 0.25 m/s, K = diag(-1, -34), dt = 0.05 s'\n"
    "set xlabel 'e_{θ,0} [rad]'\nset ylabel 'hitch angle φ_{0} [rad]'\n"
    "set xrange [-3.2:3.2]\nset yrange [-3.2:3.2]\nset cbrange [0:1]\nunset colorbox\n"
    "set palette defined (0 '#e66101', 1 '#2166ac')\nset arrow from -1.5708,-3.2 to "
    "-1.5708,3.2 nohead dt 2\nset arrow from 1.5708,-3.2 to 1.5708,3.2 nohead dt 2\n"
    "set title 'guard 0.1, wheel limit 30 rad/s' noenhanced\n"
    "plot 'attraction.dat' index 0 using 1:2:3 with points pt 5 ps 1.2 palette notitle\n"
    "set title 'guard 0.1, no wheel limit' noenhanced\n"
    "plot 'attraction.dat' index 1 using 1:2:3 with points pt 5 ps 1.2 palette notitle\n"
    "set title 'guard 1e-9, wheel limit 30 rad/s' noenhanced\n"
    "plot 'attraction.dat' index 2 using 1:2:3 with points pt 5 ps 1.2 palette notitle\n"
    "set title 'guard 1e-9, no wheel limit' noenhanced\n"
    "plot 'attraction.dat' index 3 using 1:2:3 with points pt 5 ps 1.2 palette notitle\n"
    "unset multiplot\n";

std::string share(std::size_t count, std::size_t of) {
  return of == 0 ? "-" : fixed(100.0 * static_cast<double>(count) / static_cast<double>(of), 1);
}

}  // namespace

TemplateValues attraction_values(const ReportContext& ctx) {
  const std::vector<AttractionStart> starts = attraction_grid(kStartDistances, kPerAngle);
  std::ostringstream table, slice;
  table << "| k_theta [1/s] | configuration | all starts [%] | abs(e_theta0) < pi/2 [%] | "
           "abs(e_theta0) > pi/2 "
           "[%]";
  for (const double e_l0 : kStartDistances)
    table << " | e_l0 = " << format_number(e_l0) << " m [%]";
  table << " |\n|---|---|---|---|---";
  for (std::size_t i = 0; i < kStartDistances.size(); ++i) table << "|---";
  table << "|\n";
  for (const double k_theta : kHeadingGains) {
    for (const Configuration& c : kConfigurations) {
      AttractionSetup setup;
      setup.params.k_l = kDistanceGain;
      setup.params.k_theta = k_theta;
      setup.params.guard_min_cos = c.guard_min_cos;
      if (c.wheel_limit) setup.max_wheel_speed = kScenarioWheelLimit;
      const std::vector<bool> converged = converged_starts(setup, starts, 0, ctx.stop);
      std::size_t all = 0, inside = 0, inside_count = 0, outside = 0, outside_count = 0;
      std::vector<std::size_t> by_distance(kStartDistances.size(), 0);
      const std::size_t per_distance = kPerAngle * kPerAngle;
      for (std::size_t i = 0; i < starts.size(); ++i) {
        const bool ok = converged[i];
        const bool facing = std::abs(starts[i].e_theta0) < std::numbers::pi / 2.0;
        all += ok;
        (facing ? inside : outside) += ok;
        ++(facing ? inside_count : outside_count);
        by_distance[i / per_distance] += ok;
        if (k_theta == kSliceGain && i / per_distance == kSliceDistance) {
          slice << starts[i].e_theta0 << " " << starts[i].hitch0 << " " << (ok ? 1 : 0) << "\n";
        }
      }
      if (k_theta == kSliceGain) slice << "\n\n";
      table << "| " << format_number(k_theta) << " | " << c.label << " | "
            << share(all, starts.size()) << " | " << share(inside, inside_count) << " | "
            << share(outside, outside_count);
      for (const std::size_t n : by_distance) table << " | " << share(n, per_distance);
      table << " |\n";
    }
  }
  write_file(ctx.data / "attraction.dat", slice.str());
  draw_figure(ctx, ctx.data, "attraction", 900, 800, kAttractionScript);
  return {{"attraction_table", as_block(table.str())},
          {"attraction_starts", std::to_string(starts.size())},
          {"attraction_per_angle", std::to_string(kPerAngle)}};
}

}  // namespace wmr::reproduce
