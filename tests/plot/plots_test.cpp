#include "plot/plots.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include "experiment/run.hpp"
#include "experiment/sweep.hpp"
#include "output/run_files.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

struct Census {
  int width = 0, height = 0;
  double not_white = 0.0;  // share of pixels that are not the white page
  int red = 0, blue = 0;   // pixels of the reference and the robot curves
};

Census census(const std::filesystem::path& png) {
  Census c;
  int channels = 0;
  unsigned char* data = stbi_load(png.c_str(), &c.width, &c.height, &channels, 3);
  if (!data) return c;
  int busy = 0;
  for (int i = 0; i < c.width * c.height; ++i) {
    const int r = data[3 * i], g = data[3 * i + 1], b = data[3 * i + 2];
    busy += r < 250 || g < 250 || b < 250;
    c.red += r > 180 && g < 60 && b < 60;
    c.blue += b > 180 && r < 80 && g < 110;
  }
  stbi_image_free(data);
  c.not_white = static_cast<double>(busy) / (c.width * c.height);
  return c;
}

TEST(RunPlots, ExistDecodeAndShowThePaths) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  test::TempDir dir;
  write_run_files(dir.path(), s, run);
  ASSERT_EQ(write_run_plots(dir.path(), {s.name, describe_controller(s.controller)}, {"kinematic"}),
            "");
  const Census paths = census(dir / "paths.png");
  EXPECT_EQ(paths.width, 800);
  EXPECT_GT(paths.not_white, 0.02);
  EXPECT_GT(paths.red, 500);   // the reference
  EXPECT_GT(paths.blue, 500);  // the robot
  const Census errors = census(dir / "errors.png");
  EXPECT_EQ(errors.height, 700);
  EXPECT_GT(errors.not_white, 0.02);
  EXPECT_GT(errors.blue, 500);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots.gp"));
}

TEST(SweepPlots, ExistDecodeAndHaveOneCurvePerValue) {
  test::TempDir dir;
  SweepOptions options;
  options.param = "controller.k_theta";
  options.values = {"-1", "-5", "-10"};
  const auto points = prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {}, options);
  run_sweep(points, options, dir.path());
  std::vector<SweepCurve> curves;
  for (const SweepPoint& p : points) curves.push_back({p.value, p.folder});
  ASSERT_EQ(
      write_sweep_plots(dir.path(), points[0].scenario.name, options.param, curves, {"kinematic"}),
      "");
  const Census plot = census(dir / "sweep_kinematic.png");
  EXPECT_EQ(plot.width, 900);
  EXPECT_GT(plot.not_white, 0.02);
  // gnuplot's own script names each curve in the legend.
  const std::string script = test::read_file(dir / "sweep_plots.gp");
  for (const std::string& v : options.values) {
    EXPECT_NE(script.find("title 'k_theta = " + v + "'"), std::string::npos) << v;
  }
}

}  // namespace
}  // namespace wmr
