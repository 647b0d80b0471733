#include "plot/plots.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>

#include "core/process.hpp"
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

// Pixels of the whole image, or of the part right of `from_x` and below `from_y` [share of
// the width and height].
Census census(const std::filesystem::path& png, double from_x = 0.0, double from_y = 0.0) {
  Census c;
  int channels = 0;
  unsigned char* data = stbi_load(png.c_str(), &c.width, &c.height, &channels, 3);
  if (!data) return c;
  int busy = 0;
  for (int i = 0; i < c.width * c.height; ++i) {
    if (i % c.width < from_x * c.width || i / c.width < from_y * c.height) continue;
    const int r = data[3 * i], g = data[3 * i + 1], b = data[3 * i + 2];
    busy += r < 250 || g < 250 || b < 250;
    c.red += r > 180 && g < 60 && b < 60;
    c.blue += b > 180 && r < 80 && g < 110;
  }
  stbi_image_free(data);
  c.not_white = static_cast<double>(busy) / (c.width * c.height);
  return c;
}

// Where paths.png's zoom on the largest gap between plants goes: right of the plot, below its key.
constexpr double kInsetLeft = 0.72, kInsetTop = 0.46;

TEST(RunPlots, ExistDecodeAndShowThePaths) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml");
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  test::TempDir dir;
  write_run_files(dir.path(), s, run);
  ASSERT_EQ(
      write_run_plots(dir.path(), {s.name, describe_controller(s.controller), {}}, {"kinematic"}),
      "");
  const Census paths = census(dir / "paths.png");
  EXPECT_EQ(paths.width, 900);  // room for the key beside the plot
  EXPECT_GT(paths.not_white, 0.02);
  EXPECT_GT(paths.red, 500);   // the reference
  EXPECT_GT(paths.blue, 500);  // the robot
  const Census errors = census(dir / "errors.png");
  EXPECT_EQ(errors.height, 700);
  EXPECT_GT(errors.not_white, 0.02);
  EXPECT_GT(errors.blue, 500);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots.gp"));
  // One plant has no gap to zoom on.
  EXPECT_EQ(test::read_file(dir / "plots.gp").find("zoom"), std::string::npos);
}

TEST(SweepPlots, ExistDecodeAndHaveOneCurvePerValue) {
  test::TempDir dir;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-1", "-5", "-10"}}};
  const auto points = prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {}, options);
  run_sweep(points, options, dir.path());
  std::vector<SweepCurve> curves;
  for (const SweepPoint& p : points) curves.push_back({p.label(options), p.folder});
  ASSERT_EQ(write_sweep_plots(dir.path(), points[0].scenario.name, "controller.k_theta", curves,
                              {"kinematic"}),
            "");
  const Census plot = census(dir / "sweep_kinematic.png");
  EXPECT_EQ(plot.width, 900);
  EXPECT_GT(plot.not_white, 0.02);
  // gnuplot's own script names each curve in the legend.
  const std::string script = test::read_file(dir / "sweep_plots.gp");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string& v = options.axes[0].values[i];
    // Each curve in its own colour of the sequential map.
    EXPECT_NE(script.find("lc rgb '" + sequential_colour(i, 3) + "' title 'k_theta = " + v + "'"),
              std::string::npos)
        << v;
  }
}

// Relative luminance (Rec. 709) of "#rrggbb", for the colour map's order.
double luminance(const std::string& colour) {
  const auto channel = [&](std::size_t at) {
    return std::stoi(colour.substr(at, 2), nullptr, 16) / 255.0;
  };
  return 0.2126 * channel(1) + 0.7152 * channel(3) + 0.0722 * channel(5);
}

// gnuplot's eight default colours repeat from the ninth curve; the map never does, and it
// runs from dark to light so that the order of the values shows.
TEST(Colours, EveryCurveOfASweepHasItsOwnColourInOrder) {
  EXPECT_EQ(sequential_colour(0, 1), "#440154");  // viridis' first colour
  EXPECT_EQ(sequential_colour(0, 12), "#440154");
  for (std::size_t count = 2; count <= 64; ++count) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string colour = sequential_colour(i, count);
      ASSERT_EQ(colour.size(), 7u);
      EXPECT_TRUE(seen.insert(colour).second) << count << " curves: " << i << " repeats " << colour;
      if (i > 0 && count <= 12) {
        EXPECT_GT(luminance(colour), luminance(sequential_colour(i - 1, count)))
            << count << " " << i;
      }
    }
  }
}

TEST(MetricPlots, OneKeyDrawsTheMetricAgainstItsValuesWithTheBestCircled) {
  test::TempDir dir;
  MetricGrid grid;
  grid.metric = "rms_e_l";
  grid.unit = "mm";
  grid.axes = {{"k_theta", {"-1", "-35", "-5"}}};
  grid.plants = {"kinematic", "bullet"};
  grid.values = {{3.0, 1.0, 2.0}, {4.0, std::nan(""), 0.5}};
  ASSERT_EQ(write_metric_plots(dir.path(), "mixed", grid), "");
  // Sorted by the value for a numeric axis; the absent cell as NaN, which gnuplot skips.
  EXPECT_EQ(test::read_file(dir / "metric_vs_k_theta.csv"),
            "value,kinematic,bullet\n-35,1,NaN\n-5,2,0.5\n-1,3,4\n");
  const std::string script = test::read_file(dir / "metric_plots.gp");
  EXPECT_NE(script.find("set object circle at first -35, first 1 "), std::string::npos) << script;
  EXPECT_NE(script.find("set object circle at first -5, first 0.5 "), std::string::npos) << script;
  const Census plot = census(dir / "metric_vs_k_theta.png");
  EXPECT_EQ(plot.width, 800);
  EXPECT_GT(plot.not_white, 0.02);
}

TEST(MetricPlots, TwoKeysDrawAHeatMapPerPlant) {
  test::TempDir dir;
  MetricGrid grid;
  grid.metric = "rms_e_l";
  grid.unit = "mm";
  grid.axes = {{"k_theta", {"-1", "-5"}}, {"k_l", {"a", "b", "c"}}};
  grid.plants = {"kinematic"};
  grid.values = {{1, 2, 3, 4, 5, 6}};
  ASSERT_EQ(write_metric_plots(dir.path(), "mixed", grid), "");
  const auto lines = test::lines_of(test::read_file(dir / "heatmap_kinematic.csv"));
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[6], "1,2,6");  // k_theta = -5 (row 1), k_l = c (column 2)
  EXPECT_GT(census(dir / "heatmap_kinematic.png").not_white, 0.3);
}

// The texts that a plot script's figures show, as gnuplot draws them: the script run again
// for SVG alone (its `formats` line edited, as a user would), whose files hold each text as
// it is drawn.
std::string drawn_texts(const std::filesystem::path& dir, const std::string& script_name,
                        const std::vector<std::string>& figures) {
  std::string script = test::read_file(dir / script_name);
  const std::size_t at = script.find("formats = 'png'\n");
  EXPECT_NE(at, std::string::npos) << script;
  if (at != std::string::npos) script.replace(at, 16, "formats = 'svg'\n");
  test::write_text(dir / ("svg_" + script_name), script);
  EXPECT_EQ(run_program({"gnuplot", "svg_" + script_name}, dir, dir / "svg.log"), 0)
      << test::read_file(dir / "svg.log");
  std::string texts;
  for (const std::string& figure : figures) {
    texts += test::read_file(dir / std::filesystem::path(figure).replace_extension(".svg"));
  }
  return texts;
}

// A quote at the start of a text or two in a row (a sweep value `''`) ended gnuplot's string
// early, so that no plot was made; each label must be drawn as it was written.
TEST(SweepPlots, DrawLabelsWithQuotesAsTheyAreWritten) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  test::TempDir dir;
  SweepOptions options;
  options.axes = {{"controller.k_theta", {"-1", "-5"}}};
  const auto points =
      prepare_sweep(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "4"}}, options);
  run_sweep(points, options, dir.path());
  const std::vector<SweepCurve> curves{{"k = '' -1 ''", points[0].folder},
                                       {"'quoted' 50%", points[1].folder}};
  ASSERT_EQ(write_sweep_plots(dir.path(), "it''s", "''k''", curves, {"kinematic"}), "")
      << test::read_file(dir / "sweep_plots.gp.log");
  EXPECT_GT(census(dir / "sweep_kinematic.png").not_white, 0.02);
  const std::string texts = drawn_texts(dir.path(), "sweep_plots.gp", {"sweep_kinematic.png"});
  for (const char* text :
       {"k = '' -1 ''", "'quoted' 50%", "it''s on the kinematic plant: sweep of ''k''"}) {
    EXPECT_NE(texts.find(">" + std::string(text) + "<"), std::string::npos) << text;
  }
}

// gnuplot reads the labels of `set xtics ("label" position)` as formats, where a `%` of the
// value (`50%`) broke the plot; quotes broke it as above.
TEST(MetricPlots, DrawValuesWithQuotesAndPercentSignsAsTheyAreWritten) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  test::TempDir dir;
  MetricGrid grid;
  grid.metric = "rms_e_l";
  grid.unit = "mm";
  grid.axes = {{"model", {"a''b", "50%", "'x'", "%d%s"}}};
  grid.plants = {"kinematic"};
  grid.values = {{3.0, 1.0, 2.0, 4.0}};
  ASSERT_EQ(write_metric_plots(dir.path(), "mixed", grid), "")
      << test::read_file(dir / "metric_plots.gp.log");
  EXPECT_GT(census(dir / "metric_vs_model.png").not_white, 0.02);
  const std::string texts = drawn_texts(dir.path(), "metric_plots.gp", {"metric_vs_model.png"});
  for (const std::string& value : grid.axes[0].values) {
    EXPECT_NE(texts.find(">" + value + "<"), std::string::npos) << value;
  }
}

// The check of gnuplot's figures, on one that the real gnuplot drew: whole, it passes; cut
// anywhere, or with a byte more, it fails.
TEST(PngCheck, PassesAWholeFigureAndFailsCutOnes) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  test::TempDir dir;
  MetricGrid grid;
  grid.metric = "rms_e_l";
  grid.unit = "mm";
  grid.axes = {{"k", {"1", "2"}}};
  grid.plants = {"kinematic"};
  grid.values = {{1.0, 2.0}};
  ASSERT_EQ(write_metric_plots(dir.path(), "mixed", grid), "");
  EXPECT_EQ(png_file_problem(dir / "metric_vs_k.png"), "");
  const std::string bytes = test::read_file(dir / "metric_vs_k.png");
  const std::size_t step = std::max<std::size_t>(1, bytes.size() / 300);
  for (std::size_t length = 0; length < bytes.size(); length += step) {
    test::write_text(dir / "cut.png", bytes.substr(0, length));
    EXPECT_NE(png_file_problem(dir / "cut.png"), "") << "cut to " << length;
  }
  test::write_text(dir / "cut.png", bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(png_file_problem(dir / "cut.png"), "");
  test::write_text(dir / "cut.png", bytes + '\0');
  EXPECT_EQ(png_file_problem(dir / "cut.png"), "it goes on after its IEND chunk");
  EXPECT_EQ(png_file_problem(dir / "absent.png"), "it is not there");
}

// gnuplot exits with 0 when a full disk cuts its figures short, so that a run kept a broken
// paths.png. Here the disk has room for the script but not for the figures: the run must say
// so, naming the figure, and keep no broken one. It pointed at plots.gp.log, empty for want of
// room: it says that the disk is full instead, and keeps no empty log.
TEST(RunPlots, AFigureCutShortByAFullDiskIsReportedAndRemoved) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const test::SmallFileSystem disk("1m");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "4"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  write_run_files(disk.path(), s, run);
  struct statvfs room {};
  ASSERT_EQ(::statvfs(disk.path().c_str(), &room), 0);
  const std::size_t free_bytes = room.f_bavail * room.f_frsize;
  constexpr std::size_t kLeft = std::size_t{16} << 10;  // the script and a cut figure
  ASSERT_GT(free_bytes, kLeft);
  test::write_text(disk.path() / "filler", std::string(free_bytes - kLeft, 'x'));
  const std::string problem =
      write_run_plots(disk.path(), {s.name, describe_controller(s.controller), {}}, {"kinematic"});
  EXPECT_NE(problem.find("gnuplot did not write a whole paths.png"), std::string::npos) << problem;
  EXPECT_NE(problem.find("; the disk holding it has no room left); the figures that are not "
                         "whole were removed"),
            std::string::npos)
      << problem;
  EXPECT_EQ(problem.find("see plots.gp.log"), std::string::npos) << problem;
  EXPECT_FALSE(std::filesystem::exists(disk.path() / "plots.gp.log"));
  EXPECT_FALSE(std::filesystem::exists(disk.path() / "paths.png"));
  EXPECT_FALSE(std::filesystem::exists(disk.path() / "errors.png"));
}

// The first 12 s of the mixed path on the ideal robot and on Bullet, their files in `dir`.
Scenario mixed_on_both(const std::filesystem::path& dir) {
  Scenario s = load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "12"}});
  write_run_files(dir, s, run_scenario(s, {"kinematic", "bullet"}));
  return s;
}

TEST(RunPlots, TwoPlantsAddTheGapOverTimeAndShareTheErrorAxes) {
  WMR_NEEDS_BULLET();
  test::TempDir dir;
  const Scenario s = mixed_on_both(dir.path());
  ASSERT_EQ(write_run_plots(dir.path(), {s.name, describe_controller(s.controller), {5.0, 10.0}},
                            {"kinematic", "bullet"}),
            "");
  // The zoom on the largest gap (at the start here): the robot's path and its dot.
  EXPECT_GT(census(dir / "paths.png", kInsetLeft, kInsetTop).blue, 100);
  const Census gaps = census(dir / "gaps.png");
  EXPECT_EQ(gaps.height, 700);
  EXPECT_GT(gaps.not_white, 0.02);
  const std::string script = test::read_file(dir / "plots.gp");
  EXPECT_NE(script.find("'comparison.csv' skip 1 using 1:(1000 * column(2))"), std::string::npos);
  EXPECT_NE(script.find("title 'start'"), std::string::npos);
  EXPECT_NE(script.find("title 'end'"), std::string::npos);
  EXPECT_NE(script.find("abs(column(1) - 5) < run_dt / 2 || abs(column(1) - 10) < run_dt / 2"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("set arrow from 10, graph 0 to 10, graph 1"), std::string::npos);
  EXPECT_NE(script.find("set object 1 rect from zoom_x - zoom_half"), std::string::npos);
}

// With three or more plants, one whose run stopped early has fewer rows than the others, and
// the largest gap of another pair can lie past its end: the zoom's reading of that row once
// aborted the script, and every run plot was lost. Here the third plant stops after 5 rows,
// and the largest gap is later.
TEST(RunPlots, APlantThatStoppedEarlyKeepsThePathsZoom) {
  WMR_NEEDS_BULLET();
  test::TempDir dir;
  const Scenario s = mixed_on_both(dir.path());
  const auto first_rows = [](const std::string& text, std::size_t rows) {
    std::string out;
    std::size_t at = 0;
    for (std::size_t line = 0; line <= rows && at < text.size(); ++line) {
      const std::size_t end = text.find('\n', at);
      out += text.substr(at, end - at + 1);
      at = end + 1;
    }
    return out;
  };
  const std::string comparison = test::read_file(dir / "comparison.csv");
  test::write_text(dir / "comparison_kinematic_bullet.csv", comparison);
  test::write_text(dir / "stopped.csv", first_rows(test::read_file(dir / "kinematic.csv"), 5));
  test::write_text(dir / "comparison_kinematic_stopped.csv", first_rows(comparison, 5));
  test::write_text(dir / "comparison_bullet_stopped.csv", first_rows(comparison, 5));
  EXPECT_EQ(write_run_plots(dir.path(), {s.name, describe_controller(s.controller), {}},
                            {"kinematic", "bullet", "stopped"}),
            "");
  EXPECT_EQ(png_file_problem(dir / "paths.png"), "");
  // Beside others, a plant is drawn in its frames' colour (bullet's plant.cmake: 0.10 0.25
  // 0.95, so #1a40f2), and one that declares none in the sequential map's.
  const std::string script = test::read_file(dir / "plots.gp");
  EXPECT_NE(script.find("lc rgb '#1a40f2' title 'bullet' noenhanced"), std::string::npos);
  EXPECT_NE(script.find("lc rgb '" + sequential_colour(1, 2) + "' title 'stopped' noenhanced"),
            std::string::npos);
}

// A gnuplot that could not be started (here its log cannot be made, as on a disk without a
// free inode) was reported as "gnuplot failed (see plots.gp.log ...)", a log that is not there.
// The plots say why they were not drawn, and the run goes on.
TEST(RunPlots, AGnuplotThatCannotStartSaysWhy) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const Scenario s = load_scenario(test::source_dir() / "scenarios/line.yaml", {{"duration", "4"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  test::TempDir dir;
  write_run_files(dir.path(), s, run);
  std::filesystem::create_directory(dir / "plots.gp.log");
  EXPECT_EQ(
      write_run_plots(dir.path(), {s.name, describe_controller(s.controller), {}}, {"kinematic"}),
      "gnuplot: cannot start it: cannot make its log file plots.gp.log: Is a directory; no plots");
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// Every figure in every format of the three, each a whole file of its kind; and the labels'
// symbols are gnuplot's markup, never the ASCII names.
TEST(RunPlots, DrawEveryFigureInEveryFormatWithSymbolsInTheLabels) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const Scenario s =
      load_scenario(test::source_dir() / "scenarios/mixed.yaml", {{"duration", "6"}});
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  test::TempDir dir;
  write_run_files(dir.path(), s, run);
  const PlotFormats all{.png = true, .pdf = true, .svg = true};
  ASSERT_EQ(write_run_plots(dir.path(), {s.name, describe_controller(s.controller), {}},
                            {"kinematic"}, {}, all),
            "")
      << test::read_file(dir / "plots.gp.log");
  for (const char* figure : {"paths", "errors", "lag"}) {
    for (const char* format : {".png", ".pdf", ".svg"}) {
      const std::filesystem::path file = dir / (std::string(figure) + format);
      EXPECT_EQ(figure_file_problem(file), "") << file;
    }
  }
  EXPECT_EQ(census(dir / "errors.png").width, 800);
  const std::string svg = test::read_file(dir / "errors.svg");
  // 8.5 cm at 96 px per inch.
  EXPECT_NE(svg.find("width=\"321\" height=\"281\""), std::string::npos) << svg.substr(0, 400);
  const std::string script = test::read_file(dir / "plots.gp");
  EXPECT_NE(script.find("formats = 'png pdf svg'"), std::string::npos);
  EXPECT_NE(script.find("e_{θ} [rad]"), std::string::npos);
  EXPECT_EQ(script.find("e_theta ["), std::string::npos);
  EXPECT_EQ(script.find("'e_l"), std::string::npos);
}

TEST(FigureCheck, KnowsAWholePdfAndSvgFromACutOne) {
  test::TempDir dir;
  test::write_text(dir / "a.pdf", "%PDF-1.5\n...\n%%EOF\n");
  test::write_text(dir / "b.pdf", "%PDF-1.5\n...\n");
  test::write_text(dir / "c.svg", "<?xml version=\"1.0\"?>\n<svg>\n</svg>\n\n");
  test::write_text(dir / "d.svg", "<?xml version=\"1.0\"?>\n<svg>\n<g>");
  test::write_text(dir / "e.eps", "%!PS");
  EXPECT_EQ(figure_file_problem(dir / "a.pdf"), "");
  EXPECT_NE(figure_file_problem(dir / "b.pdf"), "");
  EXPECT_EQ(figure_file_problem(dir / "c.svg"), "");
  EXPECT_NE(figure_file_problem(dir / "d.svg"), "");
  EXPECT_NE(figure_file_problem(dir / "e.eps"), "");
  EXPECT_NE(figure_file_problem(dir / "missing.pdf"), "");
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

TEST(MetricLabel, SaysTheMetricInWordsWithSymbolsAndEscapesANameItDoesNotKnow) {
  EXPECT_EQ(metric_label("rms_cross_track_settled", "mm"), "RMS cross-track error, settled [mm]");
  EXPECT_EQ(metric_label("max_abs_e_theta", "rad"), "largest |e_{θ}| [rad]");
  EXPECT_EQ(metric_label("limited_fraction", ""), "share of steps at the wheel-speed limit");
  EXPECT_EQ(metric_label("gap.rms_position", "mm"), "gap.rms\\_position [mm]");
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// One 400 mm outlier among values near 3 mm gave every other cell one colour: a span of more
// than a decade goes to a log colour scale by itself, and plots.log_colours sets it either way.
TEST(MetricPlots, AHeatMapTakesLogColoursWhereItsValuesSpanADecadeOrWhenAsked) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  MetricGrid grid;
  grid.metric = "rms_cross_track_settled";
  grid.unit = "mm";
  grid.axes = {{"k_theta", {"-1", "-5"}}, {"k_l", {"a", "b"}}};
  grid.plants = {"kinematic"};
  const auto script_for = [&](std::vector<double> values, std::optional<bool> log_colours) {
    grid.values = {std::move(values)};
    test::TempDir dir;
    PlotFormats formats;
    formats.log_colours = log_colours;
    EXPECT_EQ(write_metric_plots(dir.path(), "mixed", grid, {}, formats), "");
    EXPECT_EQ(figure_file_problem(dir / "heatmap_kinematic.png"), "");
    return test::read_file(dir / "metric_plots.gp");
  };
  const std::string logged = "set logscale cb";
  EXPECT_NE(script_for({3.1, 3.4, 2.9, 400.0}, std::nullopt).find(logged), std::string::npos);
  EXPECT_EQ(script_for({3.1, 3.4, 2.9, 4.0}, std::nullopt).find(logged), std::string::npos);
  EXPECT_NE(script_for({3.1, 3.4, 2.9, 4.0}, true).find(logged), std::string::npos);
  EXPECT_EQ(script_for({3.1, 3.4, 2.9, 400.0}, false).find(logged), std::string::npos);
  // Never for a value that is not positive, which has no logarithm.
  EXPECT_EQ(script_for({0.0, 3.4, 2.9, 400.0}, true).find(logged), std::string::npos);
  // Each cell's value is written in it, and the smallest is boxed.
  const std::string script = script_for({3.1, 3.4, 2.9, 400.0}, std::nullopt);
  EXPECT_NE(script.find("with labels tc rgb variable"), std::string::npos);
  EXPECT_NE(script.find("set object rectangle from -0.5,0.5 to 0.5,1.5"), std::string::npos)
      << script;
}

}  // namespace
}  // namespace wmr
