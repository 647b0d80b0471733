#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"

namespace wmr::reproduce {

namespace {

// One configuration, chosen so that every quantity is visibly non-zero: R, its heading, the
// carrot and the carrot's direction of motion. [m], [rad]
constexpr double kRobotX = 0.0, kRobotY = 0.0, kRobotHeading = 0.15;
constexpr double kCarrotX = 1.6, kCarrotY = 0.9;
constexpr double kCarrotDirection = -0.25;  // the path's tangent at the carrot
constexpr double kRho = 0.6;                // drawn larger than the scenarios' 0.05 m, to be seen

struct Point {
  double x, y;
};

Point along(Point from, double angle, double length) {
  return {from.x + length * std::cos(angle), from.y + length * std::sin(angle)};
}

std::string xy(Point p) { return format_number(p.x) + "," + format_number(p.y); }

// An arc of radius `radius` around `centre` from angle `from` to `to` [rad], as gnuplot's
// `set object circle ... arc [deg:deg]`.
std::string arc(Point centre, double radius, double from, double to, const char* colour) {
  const double start = std::min(from, to) * 180 / std::numbers::pi;  // [deg]
  const double end = std::max(from, to) * 180 / std::numbers::pi;    // [deg]
  return "set object circle at " + xy(centre) + " size " + format_number(radius) + " arc [" +
         format_number(start) + ":" + format_number(end) + "] nowedge fs empty border lc rgb '" +
         colour + "' lw 2 front\n";
}

// A label of the figure's own, in gnuplot's enhanced text (subscripts and Greek letters).
std::string label(const std::string& text, Point at, const char* colour) {
  // 13 pt on the screen's 10 pt text; two points over the text in print.
  return "set label '" + text + "' at " + xy(at) + " tc rgb '" + colour +
         "' font sprintf('Sans,%d', figure_format eq 'png' ? 13 : print_font + 2) center front\n";
}

// `head` is gnuplot's arrow head ("head filled", "heads", "nohead"); `dashes` its dash type.
std::string arrow(Point from, Point to, const char* colour, const char* head, int dashes = 1) {
  return "set arrow from " + xy(from) + " to " + xy(to) + " " + head + " lc rgb '" + colour +
         "' lw 2 dt " + std::to_string(dashes) + " front\n";
}

}  // namespace

void draw_geometry_figure(const ReportContext& ctx) {
  const Point robot{kRobotX, kRobotY};
  const Point carrot{kCarrotX, kCarrotY};
  const double bearing = std::atan2(carrot.y - robot.y, carrot.x - robot.x);   // R to carrot
  const double distance = std::hypot(carrot.x - robot.x, carrot.y - robot.y);  // d
  // The hitch angle: from the direction opposite to the carrot's motion to (R - carrot).
  const double behind = kCarrotDirection + std::numbers::pi;
  const double carrot_to_robot = bearing + std::numbers::pi;
  const Point on_circle = along(carrot, carrot_to_robot, kRho);  // where e_l ends

  std::ostringstream gp;
  gp << "set title 'The carrot controller''s geometry' noenhanced\n"
        "set size ratio -1\nset xrange [-0.7:3.0]\nset yrange [-0.7:1.8]\n"
        "unset xtics\nunset ytics\nunset border\nunset key\n";
  gp << "set object circle at " << xy(carrot) << " size " << format_number(kRho)
     << " fs empty border lc rgb '#999999' dt 2 lw 1\n";
  // Each label beside what it names: at the tip of its arrow, beside the middle of its
  // dimension line, or just outside the middle of its arc.
  gp << arrow(robot, along(robot, kRobotHeading, 0.9), "#1a40f2", "head filled")
     << label("heading θ", along(robot, kRobotHeading - 0.12, 1.1), "#1a40f2");
  // Dimension lines beside the line from R to the carrot: e_l above it, d below it.
  const double normal = bearing + std::numbers::pi / 2;
  const auto beside = [&](Point p, double offset) { return along(p, normal, offset); };
  gp << arrow(beside(robot, 0.1), beside(on_circle, 0.1), "#d73027", "heads")
     << label("e_{l} = d - ρ", beside(along(robot, bearing, (distance - kRho) / 2), 0.22),
              "#d73027");
  gp << arrow(beside(robot, -0.2), beside(carrot, -0.2), "#000000", "heads")
     << label("d", beside(along(robot, bearing, 0.7 * distance), -0.32), "#000000");
  gp << arrow(robot, carrot, "#999999", "nohead", 2)
     << label("ρ", beside(along(carrot, carrot_to_robot, 0.6 * kRho), -0.1), "#666666");
  constexpr double kThetaArc = 0.45;  // [m], the radii of the two angles' arcs
  constexpr double kHitchArc = 0.25;
  gp << arc(robot, kThetaArc, kRobotHeading, bearing, "#1a9850")
     << label("e_{θ}", along(robot, (kRobotHeading + bearing) / 2, kThetaArc + 0.13), "#1a9850");
  gp << arrow(carrot, along(carrot, kCarrotDirection, 0.8), "#e08214", "head filled")
     << label("carrot velocity", along(carrot, kCarrotDirection - 0.18, 0.95), "#e08214");
  gp << arrow(carrot, along(carrot, behind, 0.7), "#e08214", "nohead", 3);
  gp << arc(carrot, kHitchArc, behind, carrot_to_robot, "#9a4dcc")
     << label("hitch φ", along(carrot, (behind + carrot_to_robot) / 2, kHitchArc + 0.36),
              "#9a4dcc");
  gp << label("R", {robot.x - 0.12, robot.y - 0.1}, "#000000")
     << label("carrot r(t)", {carrot.x + 0.2, carrot.y + 0.13}, "#000000");
  // The two points from a file: inline data ('-') is not read inside the formats' loop.
  write_file(ctx.data / "geometry.dat", xy(robot) + "\n" + xy(carrot) + "\n");
  gp << "set datafile separator ','\n"
        "plot 'geometry.dat' using 1:2 with points pt 7 ps 2 lc rgb 'black'\n";
  draw_figure(ctx, ctx.data, "geometry", 900, 620, gp.str());
}

}  // namespace wmr::reproduce
