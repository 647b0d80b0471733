#include <stdexcept>

#include "core/process.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"
#include "plot/plots.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

namespace {

void copy_figure(const fs::path& from, const fs::path& to) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

void draw_figure(const ReportContext& ctx, const fs::path& data, const std::string& name,
                 const std::string& script, const std::string& figure) {
  ctx.stop.throw_if_stopped();
  write_file(data / (name + ".gp"), script);
  if (run_program({"gnuplot", name + ".gp"}, data, data / (name + ".log"), ctx.stop) != 0) {
    ctx.stop.throw_if_stopped();  // gnuplot died of the user's Ctrl-C, not of the script
    throw std::runtime_error("gnuplot failed on " + name + ".gp");
  }
  // gnuplot exits with 0 when a full disk cuts its figure short: the figure must be whole.
  const std::string problem = png_file_problem(data / (name + ".png"));
  if (!problem.empty()) throw std::runtime_error("gnuplot on " + name + ".gp: " + problem);
  copy_figure(data / (name + ".png"), ctx.figures / figure);
}

void figure_pair(const ReportContext& ctx, const fs::path& data, const Variant& v,
                 const std::string& stem) {
  const std::string problem = write_run_plots(
      data / v.folder, {v.scenario.name, describe_controller(v.scenario.controller), {}},
      kReportPlants, ctx.stop);
  ctx.stop.throw_if_stopped();
  if (!problem.empty()) throw std::runtime_error(problem);
  copy_figure(data / v.folder / "paths.png", ctx.figures / (stem + "_paths.png"));
  copy_figure(data / v.folder / "errors.png", ctx.figures / (stem + "_errors.png"));
}

void sweep_figure(const ReportContext& ctx, const fs::path& data,
                  const std::vector<Variant>& variants, const std::string& param,
                  const std::string& stem) {
  std::vector<SweepCurve> curves;
  curves.reserve(variants.size());
  // The variant's label is the curve's legend: "k_theta = -35".
  for (const Variant& v : variants) curves.push_back({v.label, v.folder});
  // The title names the derivative form, since the report draws each figure in both.
  const Scenario& first = variants.front().scenario;
  const bool paper_form =
      first.controller.get<CarrotIolParams>().derivative_form == DerivativeForm::kPaper;
  const std::string title =
      first.name + (paper_form ? " (paper's form, e_l for d)" : " (exact form)");
  const std::string problem =
      write_sweep_plots(data, title, param, curves, kReportPlants, ctx.stop);
  ctx.stop.throw_if_stopped();
  if (!problem.empty()) throw std::runtime_error(problem);
  for (const std::string& plant : kReportPlants) {
    std::string figure = stem;
    figure.append("_").append(plant).append(".png");
    copy_figure(data / ("sweep_" + plant + ".png"), ctx.figures / figure);
  }
}

}  // namespace wmr::reproduce
