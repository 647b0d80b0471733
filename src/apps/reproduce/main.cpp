// wmr_reproduce: regenerates docs/reproduction.md, docs/comparison.md and docs/figures/ from
// the current code and the templates in docs/templates/. Every number and figure in the
// reports comes from runs made here; nothing is hand-edited.

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>

#include "apps/command_args.hpp"
#include "apps/signals.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/progress.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"
#include "experiment/run.hpp"
#include "git_commit.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"
#include "trajectory/mixed.hpp"
#include "version.hpp"

namespace fs = std::filesystem;
using namespace wmr;
using namespace wmr::reproduce;

namespace {

constexpr std::uintmax_t kMaxTemplateBytes = 1 << 20;
// The stages counted on stderr: the exact form, the paper's form and the claims, the stability
// sections, the sensitivity, the family of paths, past the paper, and the comparison. Each takes
// minutes: a line a minute says how far it is.
constexpr std::size_t kStages = 7;
constexpr double kProgressInterval = 60.0;  // [s]

// The scratch folder of the runs, removed however main() ends. mkdtemp makes a new folder of
// its own, so that no folder or link someone else put at a predictable name is written into.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "wmr_reproduce_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot make a scratch folder in " +
                               fs::temp_directory_path().string());
    }
    path = pattern;
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The line that says which program made a report: wmr's version and commit, and the engines.
std::string provenance() {
  std::string engines;
  for (const PlantEntry& kind : builtin_plants().kinds()) {
    const std::string engine = kind.engine ? kind.engine() : "";
    if (!engine.empty()) engines += (engines.empty() ? "" : ", ") + engine;
  }
  return std::string("Made by wmr ") + kWmrVersion + " at commit " + kGitCommit +
         (engines.empty() ? "" : ", with " + engines) + ".";
}

void add(TemplateValues& values, TemplateValues more) { values.merge(std::move(more)); }

// The figures of Figs. 5 to 8 in both forms, into the staged figures folder.
void draw_paper_figures(const ReportContext& ctx, const FormResults& exact,
                        const FormResults& paper) {
  for (const Variant& v : exact.fig5) figure_pair(ctx, ctx.data / "exact", v, "fig5_" + v.label);
  figure_pair(ctx, ctx.data / "exact", exact.fig6.front(), "fig6");
  sweep_figure(ctx, ctx.data / "exact/fig7", exact.fig7, "controller.k_theta", "fig7");
  sweep_figure(ctx, ctx.data / "exact/fig8", exact.fig8, "controller.k_l", "fig8");
  sweep_figure(ctx, ctx.data / "paper/fig7", paper.fig7, "controller.k_theta", "fig7_paper_form");
  sweep_figure(ctx, ctx.data / "paper/fig8", paper.fig8, "controller.k_l", "fig8_paper_form");
}

void add_thresholds(TemplateValues& values, const ClaimThresholds& th) {
  add(values, {{"tracked_cross_track", format_number(th.tracked_cross_track)},
               {"tracked_final_e_l", format_number(th.tracked_final_e_l)},
               {"decoupled_spread_percent", format_number(100 * th.decoupled_spread)},
               {"decoupled_qualified_percent", format_number(100 * th.decoupled_qualified)},
               {"chatter_run", std::to_string(th.chatter_run)},
               {"visible_e_theta_mrad", format_number(1000 * th.visible_e_theta)},
               {"corner_window", format_number(th.corner_window)},
               {"halved_ratio_percent", format_number(100 * th.halved_ratio)},
               {"marginal_percent", format_number(100 * th.marginal_band)},
               {"convergence_window", format_number(th.convergence_window)},
               {"convergence_duration", format_number(kConvergenceDuration)},
               {"convergence_check_duration", format_number(kConvergenceCheckDuration)},
               {"convergence_straight", format_number(kConvergenceDuration - 35.0)},
               {"scan_gentlest", format_number(kScanGentlest)},
               {"scan_steepest", format_number(kScanSteepest)},
               {"scan_step", format_number(kScanStep)},
               {"settled_e_theta", format_number(th.settled_e_theta)},
               {"visible_e_l_mm", format_number(1000 * th.visible_e_l)}});
}

// Every placeholder of docs/templates/reproduction.md.
TemplateValues reproduction_values(const ReportContext& ctx, const Progress& progress) {
  std::cerr << "reproduce: exact form\n";
  const FormResults exact = run_form(ctx, ctx.data, "exact");
  progress.advance();
  std::cerr << "reproduce: the paper's form\n";
  const FormResults paper = run_form(ctx, ctx.data, "paper");
  const std::vector<double> corners =
      MixedTrajectory(std::get<MixedParams>(exact.fig6.front().scenario.trajectory)).corner_times();
  const ClaimThresholds th;
  draw_paper_figures(ctx, exact, paper);
  draw_geometry_figure(ctx);

  const ConvergenceVariants exact_convergence = run_convergence(ctx, ctx.data, "exact", th, true);
  const ConvergenceVariants paper_convergence = run_convergence(ctx, ctx.data, "paper", th);
  TemplateValues values{{"claims_exact", claims_table(exact, exact_convergence, corners, th)},
                        {"claims_paper", claims_table(paper, paper_convergence, corners, th)},
                        {"metrics_fig5", metrics_table(exact.fig5)},
                        {"metrics_fig6", metrics_table(exact.fig6)},
                        {"metrics_fig7", metrics_table(exact.fig7)},
                        {"fig7_corner_swing", corner_swing_table(exact.fig7.back(), corners)},
                        {"claim8_first_failures", first_failures_table(exact_convergence)},
                        {"fig7_swing_label", exact.fig7.back().label},
                        {"metrics_fig8", metrics_table(exact.fig8)},
                        {"metrics_fig7_paper", metrics_table(paper.fig7)},
                        {"metrics_fig8_paper", metrics_table(paper.fig8)}};
  add_thresholds(values, th);
  progress.advance();
  std::cerr << "reproduce: stability limit\n";
  add(values, stability_values(ctx));
  add(values, paper_form_values(ctx));
  add(values, attraction_values(ctx));
  add(values, swing_lifetime_values(ctx));
  progress.advance();
  std::cerr << "reproduce: sensitivity to the mixed path\n";
  add(values, sensitivity_values(ctx, corners, th));
  progress.advance();
  std::cerr << "reproduce: the claims on a family of paths\n";
  add(values, statistics_values(ctx, corners, th));
  progress.advance();
  std::cerr << "reproduce: past the paper\n";
  add(values, robustness_values(ctx));
  add(values, singularity_values(ctx));
  add(values, internal_dynamics_values(ctx));
  add(values, dynamics_values(ctx));
  progress.advance();
  return values;
}

// The report `name` from its template, with its provenance line.
std::string fill_report(const fs::path& root, const std::string& name, TemplateValues values) {
  const fs::path file = root / "docs/templates" / name;
  values["provenance"] = provenance();
  return fill_template(read_text_file(file, kMaxTemplateBytes), values, file.string());
}

// docs/`name` and the temporary name it is written under first.
fs::path report_path(const fs::path& root, const std::string& name) { return root / "docs" / name; }
fs::path partial_path(const fs::path& root, const std::string& name) {
  fs::path partial = report_path(root, name);
  partial += ".partial";
  return partial;
}

// Refuses (InputError) what would keep the reports from being put in place after the runs: a
// report's path that is not a file (a folder), or anything at its temporary name, which this
// run did not write and must not replace.
void check_report_paths(const fs::path& root) {
  for (const char* name : {"reproduction.md", "comparison.md"}) {
    std::error_code ec;
    const fs::file_status report = fs::symlink_status(report_path(root, name), ec);
    if (fs::exists(report) && !fs::is_regular_file(report)) {
      throw InputError(report_path(root, name).string() + ": not a file; the report replaces it");
    }
    if (fs::exists(fs::symlink_status(partial_path(root, name), ec))) {
      throw InputError(partial_path(root, name).string() +
                       ": in the way of the report's temporary file; wmr_reproduce did not "
                       "write it: move it away");
    }
  }
}

// The report written under its temporary name, created here (never a file or a link that was
// there: "x" opens with O_EXCL), then renamed over docs/`name`.
void write_report(const fs::path& root, const std::string& name, const std::string& text) {
  const fs::path partial = partial_path(root, name);
  std::FILE* out = std::fopen(partial.c_str(), "wx");
  if (out == nullptr) {
    throw std::runtime_error(partial.string() + ": cannot create it: " + std::strerror(errno));
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  if (std::fclose(out) != 0 || !written) {
    std::remove(partial.c_str());
    throw std::runtime_error(partial.string() + ": cannot write it: " + std::strerror(errno));
  }
  fs::rename(partial, report_path(root, name));
  std::cerr << "reproduce: wrote " << report_path(root, name).string() << "\n";
}

int regenerate_reports(const fs::path& root, const PlotFormats& formats, const StopToken& stop) {
  // Both templates are read, and the reports' paths checked, before hours of runs, so that a
  // missing template or a report that could not be put in place fails at once (a template's
  // placeholders are checked when it is filled, after the runs).
  for (const char* name : {"reproduction.md", "comparison.md"}) {
    read_text_file(root / "docs/templates" / name, kMaxTemplateBytes);
  }
  check_report_paths(root);
  const ScratchFolder scratch;
  StagedDirectory figures_dir(root / "docs/figures", "reproduce");
  const ReportContext ctx{root / "scenarios", scratch.path, figures_dir.path(), stop, formats};
  // Plain lines, never a bar: the stage names are written between them.
  const Progress progress(std::cerr, ProgressStyle::lines, steady_seconds, kProgressInterval);
  progress.start(kStages, "reproduce: stages");
  const std::string reproduction =
      fill_report(root, "reproduction.md", reproduction_values(ctx, progress));
  std::cerr << "reproduce: comparison\n";
  const std::string comparison = fill_report(root, "comparison.md", comparison_values(ctx));
  progress.advance();
  progress.finish();
  write_file(ctx.figures / "index.txt",
             "Figures of docs/reproduction.md and docs/comparison.md, made by "
             "scripts/reproduce.sh.\n");
  figures_dir.commit();
  write_report(root, "reproduction.md", reproduction);
  write_report(root, "comparison.md", comparison);
  return 0;
}

// What the command line asks for: the repository's root, and the figures' formats.
struct Arguments {
  fs::path root = fs::current_path();
  PlotFormats formats;
};

constexpr const char* kUsage =
    "usage: wmr_reproduce [ROOT] [--plots png,pdf,svg] [--print-width column|page]";

// The arguments, or an InputError that names the one it cannot read.
Arguments parse_arguments(int argc, char** argv) {
  Arguments args;
  bool root_given = false;
  std::set<std::string> given;  // the options seen
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--plots" || arg == "--print-width") {
      if (i + 1 == argc) throw InputError(arg + ": give a value; " + kUsage);
      if (!given.insert(arg).second) throw InputError(arg + " is given more than once");
      const std::string value = argv[++i];
      if (arg == "--print-width") {
        if (value != "column" && value != "page") {
          throw InputError("--print-width: \"" + shown(value) + "\" is not column or page");
        }
        args.formats.page_width = value == "page";
        continue;
      }
      for (const auto& [format, wanted] : plot_formats_of(value)) {
        (format == "png"   ? args.formats.png
         : format == "pdf" ? args.formats.pdf
                           : args.formats.svg) = wanted;
      }
    } else if (arg.starts_with("-") || root_given) {
      throw InputError("\"" + shown(arg) + "\" is not an argument wmr_reproduce takes; " + kUsage);
    } else {
      if (arg.empty()) throw InputError("the repository's root is empty; " + std::string(kUsage));
      args.root = arg;
      root_given = true;
    }
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  StopSource stop;
  install_signal_handlers(stop);
  try {
    const Arguments args = parse_arguments(argc, argv);
    return regenerate_reports(args.root, args.formats, stop.token());
  } catch (const InputError& e) {
    std::cerr << "wmr_reproduce: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << "wmr_reproduce: " << e.what() << "; nothing was written\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "wmr_reproduce: " << e.what() << "\n";
    return 1;
  }
}
