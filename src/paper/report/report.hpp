#pragma once

// The pieces of wmr_reproduce, the generator of docs/reproduction.md and docs/comparison.md.
// The experiments (which runs, which gains) and the tables live here; the reports' prose
// lives in docs/templates/, whose {{placeholders}} these pieces fill.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/stop.hpp"
#include "paper/claims.hpp"
#include "paper/template_text.hpp"
#include "plot/figure_script.hpp"
#include "scenario/load.hpp"
#include "sim/plant_run.hpp"

namespace wmr::reproduce {

/// Where the report's runs and figures go, and the stop token they all watch.
struct ReportContext {
  std::filesystem::path scenarios;  // the repository's scenarios/
  std::filesystem::path data;       // a scratch folder for the runs' files
  std::filesystem::path figures;    // the staged docs/figures/
  StopToken stop;
  PlotFormats formats;  // every figure in each of these (wmr_reproduce --plots)
};

/// The plants every report experiment runs on, the reference first.
inline const std::vector<std::string> kReportPlants{"kinematic", "bullet", "mujoco"};

/// One run of a figure: a scenario with its overrides, on every report plant.
struct Variant {
  std::string label;   // "k_theta = -35", "circle"
  std::string folder;  // its folder under the data folder
  Scenario scenario;
  ScenarioRun run;
};

/// Runs labelled by what differs between them, each with its overrides.
using OverrideSets = std::vector<std::pair<std::string, std::vector<Override>>>;

/// The runs of the paper's Figs. 5 to 8 in one derivative form, with Figs. 7 and 8 again at
/// half the controller period (to tell the hold's errors from the law's), when asked for.
struct FormResults {
  std::vector<Variant> fig5, fig6, fig7, fig8;
  std::vector<Variant> fig7_halved_dt, fig8_halved_dt;
};

/// The runs claim 8 reads: the mixed path at k_theta inside and outside the analytic
/// discrete-time limit, and the reversing carrot.
struct ConvergenceVariants {
  std::vector<Variant> straddling;  // inside, outside
  std::vector<Variant> pushed;
  double limit = 0.0;                     // [1/s]
  double reversal = 0.0;                  // [s]
  std::vector<PlantLimit> limits;         // each report plant's own scan (kReportPlants' order)
  std::vector<PlantLimit> longer_limits;  // the same scans over kConvergenceCheckDuration
};

/// The mixed path's duration [s] in claim 8's runs: 55 s of straight after the last corner,
/// long enough for e_l (time constant 10 s) to settle and for a slow growth to show.
constexpr double kConvergenceDuration = 90.0;
/// The scans again over a longer run [s]: a first failure that is a long transient, not a
/// limit, converges there.
constexpr double kConvergenceCheckDuration = 120.0;

/// Claim 8's scan of each plant's own verdicts: k_theta from kScanGentlest (inside the held
/// step's limit at d = rho, -35 here) to kScanSteepest (past the lagged loop's limit for any
/// servo this robot has) in kScanStep steps [1/s].
constexpr double kScanGentlest = -30.0;
constexpr double kScanSteepest = -50.0;
constexpr double kScanStep = 0.25;

/// Runs claim 8's experiment in `form` ("exact", "paper"), and scans each plant's own
/// verdicts on k_theta with `th`'s convergence reading; with `longer_scans`, over
/// kConvergenceCheckDuration too.
ConvergenceVariants run_convergence(const ReportContext& ctx, const std::filesystem::path& data,
                                    const std::string& form, const ClaimThresholds& th,
                                    bool longer_scans = false);

/// {{claim8_first_failures}}: each plant's scan, its first failure and how long the heading
/// swung after the last corner there, beside the same scan over kConvergenceCheckDuration.
std::string first_failures_table(const ConvergenceVariants& c);

/// Runs `scenario` on `plants` under the context's stop token.
ScenarioRun run_report_scenario(const ReportContext& ctx, const Scenario& scenario,
                                const std::vector<std::string>& plants = kReportPlants);

/// Runs the scenario file once per override set on the report plants and writes each run's
/// files into `data`/<folder>/.
std::vector<Variant> run_variants(const ReportContext& ctx, const std::filesystem::path& data,
                                  const std::filesystem::path& file, const OverrideSets& sets);

/// The runs of one plant (its index in kReportPlants), labelled for the claims, each with its
/// run at dt / 2 from `halved_dt` when that is given (same order).
std::vector<LabelledRun> labelled(const std::vector<Variant>& variants, std::size_t plant,
                                  const std::vector<Variant>* halved_dt = nullptr);

/// Which of a form's runs to make.
struct FormRuns {
  bool figures_5_and_6 = true;
  bool halved_dt = true;  // Figs. 7 and 8 again at dt / 2
};

/// Figs. 5 to 8 in `form` ("exact", "paper") with `extra` overrides on Figs. 7 and 8, into
/// `data`/`form`/.
FormResults run_form(const ReportContext& ctx, const std::filesystem::path& data,
                     const std::string& form, const std::vector<Override>& extra = {},
                     FormRuns which = {});

/// "kinematic", "Bullet" or "MuJoCo", as the report names a plant in its verdicts.
std::string plant_title(std::size_t plant);

/// `value` with `digits` decimals.
std::string fixed(double value, int digits = 4);

/// A channel's mean and maximum of its absolute value over the run, or NaN without it.
double channel_mean(const PlantRun& run, std::string_view channel);
double channel_max(const PlantRun& run, std::string_view channel);

/// The metrics table of a figure's runs, one row per run and plant.
std::string metrics_table(const std::vector<Variant>& variants);

/// The heading's swing after each corner of `corners` [s] in the run `v`, per plant: from
/// kSwingDelay to kSwingDelay + kSwingWindow after the corner, e_theta's RMS about its mean,
/// its frequency (where the swing is visible) and the share of rows with a motor at its
/// torque limit.
inline constexpr double kSwingDelay = 0.5;   // [s], past the corner's own step
inline constexpr double kSwingWindow = 4.0;  // [s], before the next corner's
std::string corner_swing_table(const Variant& v, const std::vector<double>& corners);

/// The paper's claims (its seven of Section 4, eq. (11)'s and the conclusion's) with each
/// plant's verdict and evidence.
std::string claims_table(const FormResults& results, const ConvergenceVariants& convergence,
                         const std::vector<double>& corners, const ClaimThresholds& thresholds);

/// The verdict of claim `claim` (0-based, claims 1 to 7 and 9; not 8) on one plant.
ClaimResult judge_claim(std::size_t claim, const FormResults& r, std::size_t plant,
                        const std::vector<double>& corners, const ClaimThresholds& th);

/// `from`.<format> (a figure gnuplot drew) for each of ctx.formats, copied to
/// figures/`figure`.<format>.
void copy_figure(const ReportContext& ctx, const std::filesystem::path& from,
                 const std::string& figure);

/// Draws one of the report's own figures: gnuplot runs `commands` in `data` (figure.gp) once per
/// format of ctx.formats, on a terminal `width` x `height` px for PNG (the print formats in the
/// same proportions), and each file it draws is copied to figures/`figure`.<format>. The
/// commands may size their own text by `figure_format` and `print_font` (FigureScript).
void draw_figure(const ReportContext& ctx, const std::filesystem::path& data,
                 const std::string& figure, int width, int height, const std::string& commands);

/// Plots a variant's paths and errors as figures/`stem`_paths and _errors, in each format.
void figure_pair(const ReportContext& ctx, const std::filesystem::path& data, const Variant& v,
                 const std::string& stem);

/// Plots a gain sweep's e_l and e_theta as figures/`stem`_<plant>, in each format.
void sweep_figure(const ReportContext& ctx, const std::filesystem::path& data,
                  const std::vector<Variant>& variants, const std::string& param,
                  const std::string& stem);

/// figures/geometry.png: R, the carrot, d, rho, e_l, e_theta and the hitch angle, drawn from
/// one configuration.
void draw_geometry_figure(const ReportContext& ctx);

// The report's sections past the paper. Each runs its own experiment, draws its figures and
// returns the values of its placeholders.

/// {{stability_table}}, {{stability_worst_difference}}, {{stability_limit_mixed}},
/// {{stability_bound_table}}: the held step's k_theta limit bisected on the simulator against
/// -2/dt + V/d, and what bounds the loop past it.
TemplateValues stability_values(const ReportContext& ctx);

/// {{paper_form_onset_table}}, {{paper_form_amplitude_table}}, {{paper_form_limit_e_l}}: when
/// the paper's form crosses the held step's limit, and what sets its chattering's size.
TemplateValues paper_form_values(const ReportContext& ctx);

/// {{attraction_table}}, {{attraction_starts}}, {{attraction_per_angle}}: the sampled region of
/// attraction with and without the cos guard and the wheel limit.
TemplateValues attraction_values(const ReportContext& ctx);

/// {{sensitivity_table}}, {{sensitivity_kinematic}}, {{sensitivity_bullet}},
/// {{sensitivity_mujoco}}: claims 3 to 7 rerun at other carrot speeds.
TemplateValues sensitivity_values(const ReportContext& ctx, const std::vector<double>& corners,
                                  const ClaimThresholds& thresholds);

/// {{statistics_table}}, {{statistics_distribution}}: every claim but 1 and 8 judged on a
/// seeded family of start poses and mixed paths, as shares with confidence intervals.
TemplateValues statistics_values(const ReportContext& ctx, const std::vector<double>& corners,
                                 const ClaimThresholds& thresholds);

/// {{robustness_table}} and the numbers its prose quotes: the mixed path under feedback
/// latency, encoder quantisation and noise, and r and b miscalibration.
TemplateValues robustness_values(const ReportContext& ctx);

/// {{singularity_table}}: starts with the carrot abeam, under two guards and two limits.
TemplateValues singularity_values(const ReportContext& ctx);

/// {{swing_lifetime_table}} and its grid's figures: on a straight carrot, how often a heading
/// kick starts a swing, held by the motors' torque limit, that lasts longer than claim 8's
/// window or to the run's end, per gain and plant.
TemplateValues swing_lifetime_values(const ReportContext& ctx);

/// {{internal_dynamics_table}}: the hitch angle's rates while pulled and pushed.
TemplateValues internal_dynamics_values(const ReportContext& ctx);

/// {{good_enough_cm}}, {{dynamics_tables}}: the gap between the plants against speed, motor
/// effort and friction.
TemplateValues dynamics_values(const ReportContext& ctx);

/// Every placeholder of docs/templates/comparison.md but {{provenance}}: the five controllers,
/// tuned by one procedure, on every trajectory.
TemplateValues comparison_values(const ReportContext& ctx);

}  // namespace wmr::reproduce
