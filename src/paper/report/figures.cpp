#include <stdexcept>
#include <utility>

#include "paper/report/report.hpp"
#include "plot/plots.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

void copy_figure(const ReportContext& ctx, const fs::path& from, const std::string& figure) {
  for (const auto& [format, wanted] :
       {std::pair{".png", ctx.formats.png}, {".pdf", ctx.formats.pdf}, {".svg", ctx.formats.svg}}) {
    if (!wanted) continue;
    fs::path file = from;
    file += format;
    fs::copy_file(file, ctx.figures / (figure + format), fs::copy_options::overwrite_existing);
  }
}

void draw_figure(const ReportContext& ctx, const fs::path& data, const std::string& figure,
                 int width, int height, const std::string& commands) {
  ctx.stop.throw_if_stopped();
  FigureScript script(ctx.formats);
  script << "reset\neval terminal(" << width << ", " << height << ")\n";
  script.output(figure);
  script << commands;
  // The report's figures are its results: one that is not drawn fails the report.
  const std::string problem = run_figure_script(data, figure + ".gp", script, ctx.stop);
  if (!problem.empty()) throw std::runtime_error(figure + ".gp: " + problem);
  copy_figure(ctx, data / figure, figure);
}

void figure_pair(const ReportContext& ctx, const fs::path& data, const Variant& v,
                 const std::string& stem) {
  const std::string problem = write_run_plots(
      data / v.folder, {v.scenario.name, describe_controller(v.scenario.controller), {}},
      kReportPlants, ctx.stop, ctx.formats);
  ctx.stop.throw_if_stopped();
  if (!problem.empty()) throw std::runtime_error(problem);
  copy_figure(ctx, data / v.folder / "paths", stem + "_paths");
  copy_figure(ctx, data / v.folder / "errors", stem + "_errors");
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
      write_sweep_plots(data, title, param, curves, kReportPlants, ctx.stop, ctx.formats);
  ctx.stop.throw_if_stopped();
  if (!problem.empty()) throw std::runtime_error(problem);
  for (const std::string& plant : kReportPlants) {
    std::string figure = stem;
    figure.append("_").append(plant);
    copy_figure(ctx, data / ("sweep_" + plant), figure);
  }
}

}  // namespace wmr::reproduce
