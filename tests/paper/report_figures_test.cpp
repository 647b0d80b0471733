// The report's own figures in each format wmr_reproduce --plots asks for.
#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>
#include <utility>

#include "core/process.hpp"
#include "paper/report/report.hpp"
#include "test_support.hpp"

namespace wmr::reproduce {
namespace {

constexpr double kPointsPerCm = 72.0 / 2.54;
// [pt] pdfcairo writes its page in whole points.
constexpr double kPageRounding = 1.0;

struct Folders {
  test::TempDir data, figures;
  ReportContext context(const PlotFormats& formats) const {
    return {test::source_dir() / "scenarios", data.path(), figures.path(), {}, formats};
  }
};

// The page size [pt] of a PDF from its first MediaBox.
std::pair<double, double> media_box(const std::string& pdf) {
  static const std::regex kBox(
      R"(/MediaBox\s*\[\s*([-0-9.]+)\s+([-0-9.]+)\s+([-0-9.]+)\s+([-0-9.]+))");
  std::smatch m;
  if (!std::regex_search(pdf, m, kBox)) return {0.0, 0.0};
  return {std::stod(m[3]) - std::stod(m[1]), std::stod(m[4]) - std::stod(m[2])};
}

TEST(ReportFigures, TheGeometryIsDrawnInEveryFormatAskedForAtItsSize) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "no gnuplot";
  const Folders f;
  draw_geometry_figure(f.context({.png = true, .pdf = true, .svg = true}));
  for (const char* file : {"geometry.png", "geometry.pdf", "geometry.svg"}) {
    EXPECT_EQ(figure_file_problem(f.figures / file), "") << file;
  }
  const auto [width, height] = test::png_size(f.figures / "geometry.png");
  EXPECT_EQ(width, 900u);
  EXPECT_EQ(height, 620u);
  // One column of a paper wide, 900:620 as the PNG.
  const auto [page_width, page_height] = media_box(test::read_file(f.figures / "geometry.pdf"));
  EXPECT_NEAR(page_width, kColumnWidthCm * kPointsPerCm, kPageRounding);
  EXPECT_NEAR(page_height, kColumnWidthCm * kPointsPerCm * 620.0 / 900.0, kPageRounding);
  // Symbols, not their ASCII names.
  const std::string script = test::read_file(f.data / "geometry.gp");
  EXPECT_NE(script.find("e_{θ}"), std::string::npos);
  EXPECT_EQ(script.find("e_theta"), std::string::npos);
}

TEST(ReportFigures, PngAloneByDefaultAndAPageWideWhenAsked) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "no gnuplot";
  const Folders by_default;
  draw_geometry_figure(by_default.context({}));
  EXPECT_TRUE(std::filesystem::exists(by_default.figures / "geometry.png"));
  EXPECT_FALSE(std::filesystem::exists(by_default.figures / "geometry.pdf"));
  EXPECT_FALSE(std::filesystem::exists(by_default.figures / "geometry.svg"));

  const Folders page;
  draw_geometry_figure(page.context({.png = false, .pdf = true, .page_width = true}));
  EXPECT_FALSE(std::filesystem::exists(page.figures / "geometry.png"));
  const auto [page_width, page_height] = media_box(test::read_file(page.figures / "geometry.pdf"));
  EXPECT_NEAR(page_width, kPageWidthCm * kPointsPerCm, kPageRounding);
}

TEST(ReportFigures, AFigureGnuplotCannotDrawFailsTheReportByItsScript) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "no gnuplot";
  const Folders f;
  const ReportContext ctx = f.context({.png = true, .svg = true});
  try {
    draw_figure(ctx, ctx.data, "broken", 400, 300, "plot 'no_such_file.dat' using 1:2\n");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.gp"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(f.figures / "broken.png"));
  EXPECT_FALSE(std::filesystem::exists(f.figures / "broken.svg"));
}

}  // namespace
}  // namespace wmr::reproduce
