#include "core/format.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"
#include "experiment/parallel.hpp"
#include "experiment/run.hpp"
#include "output/run_files.hpp"
#include "paper/delayed_loop.hpp"
#include "paper/report/report.hpp"
#include "paper/sampled_data.hpp"
#include "paper/stability_limit.hpp"
#include "plant/motor_params.hpp"
#include "trajectory/mixed.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

ScenarioRun run_report_scenario(const ReportContext& ctx, const Scenario& scenario,
                                const std::vector<std::string>& plants) {
  return run_scenario(scenario, plants, false, ctx.stop);
}

std::vector<Variant> run_variants(const ReportContext& ctx, const fs::path& data,
                                  const fs::path& file, const OverrideSets& sets) {
  // Each set is a run of its own, into a folder of its own: on every core, in the sets' order.
  std::vector<Variant> out(sets.size());
  const int signal = parallel_for(sets.size(), 0, [&](std::size_t i) {
    const auto& [label, overrides] = sets[i];
    Variant& v = out[i];
    v.label = label;
    v.scenario = load_scenario(file, overrides);
    v.folder = v.scenario.name;
    for (const Override& o : overrides) v.folder += "_" + leaf_key(o.key) + "=" + o.value;
    v.run = run_report_scenario(ctx, v.scenario);
    fs::create_directories(data / v.folder);
    write_run_files(data / v.folder, v.scenario, v.run, ctx.stop);
  });
  if (signal != 0) throw Interrupted(signal);
  return out;
}

std::vector<LabelledRun> labelled(const std::vector<Variant>& variants, std::size_t plant,
                                  const std::vector<Variant>* halved_dt) {
  std::vector<LabelledRun> out;
  out.reserve(variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const Variant& v = variants[i];
    const RunLog* halved = halved_dt != nullptr && i < halved_dt->size()
                               ? &(*halved_dt)[i].run.plants[plant].log
                               : nullptr;
    out.push_back({v.label, &v.run.plants[plant].log, &v.run.plants[plant].metrics, halved});
  }
  return out;
}

namespace {

// The paper's Fig. 7 (k_theta varied at k_l = -0.1) or Fig. 8 (k_l varied at k_theta = -10).
OverrideSets gain_sweep(const Override& form, const char* varied, const char* held,
                        const char* held_value, const std::vector<const char*>& values,
                        const std::vector<Override>& extra) {
  OverrideSets sets;
  for (const char* k : values) {
    std::vector<Override> o{form,
                            {std::string("controller.") + held, held_value},
                            {std::string("controller.") + varied, k}};
    o.insert(o.end(), extra.begin(), extra.end());
    sets.emplace_back(std::string(varied) + " = " + k, std::move(o));
  }
  return sets;
}

}  // namespace

FormResults run_form(const ReportContext& ctx, const fs::path& data, const std::string& form,
                     const std::vector<Override>& extra, FormRuns which) {
  const Override f{"controller.derivative_form", form};
  const fs::path& scenarios = ctx.scenarios;
  FormResults r;
  if (which.figures_5_and_6) {
    for (const char* name : {"line", "circle", "sinusoid", "spiral"}) {
      r.fig5.push_back(
          run_variants(ctx, data / form, scenarios / (std::string(name) + ".yaml"), {{name, {f}}})
              .front());
    }
    r.fig6 = run_variants(ctx, data / form, scenarios / "mixed.yaml", {{"mixed", {f}}});
  }
  r.fig7 = run_variants(ctx, data / form / "fig7", scenarios / "mixed.yaml",
                        gain_sweep(f, "k_theta", "k_l", "-0.1", {"-1", "-5", "-10", "-35"}, extra));
  r.fig8 =
      run_variants(ctx, data / form / "fig8", scenarios / "mixed.yaml",
                   gain_sweep(f, "k_l", "k_theta", "-10", {"-0.1", "-0.2", "-0.5", "-1.0"}, extra));
  if (which.halved_dt) {
    const Scenario mixed = load_scenario(scenarios / "mixed.yaml", extra);
    std::vector<Override> halved = extra;
    halved.push_back({"controller.dt", format_number(mixed.timing.dt / 2)});
    r.fig7_halved_dt =
        run_variants(ctx, data / form / "fig7_halved_dt", scenarios / "mixed.yaml",
                     gain_sweep(f, "k_theta", "k_l", "-0.1", {"-1", "-5", "-10", "-35"}, halved));
    r.fig8_halved_dt = run_variants(
        ctx, data / form / "fig8_halved_dt", scenarios / "mixed.yaml",
        gain_sweep(f, "k_l", "k_theta", "-10", {"-0.1", "-0.2", "-0.5", "-1.0"}, halved));
  }
  return r;
}

namespace {

// The plant's own verdicts on claim 8's mixed path, judged by claim 8's convergence reading
// on the scan of k_theta that report.hpp states, the runs on every core.
PlantLimit plant_limit(const ReportContext& ctx, const fs::path& mixed_file,
                       const std::vector<Override>& base, const std::string& plant,
                       const ClaimThresholds& th) {
  const auto run_at = [&](double k_theta) {
    std::vector<Override> o = base;
    o.push_back({"controller.k_theta", format_number(k_theta)});
    return std::move(
        run_report_scenario(ctx, load_scenario(mixed_file, o), {plant}).plants.at(0).log);
  };
  const auto gain = [](std::size_t i) {
    return kScanGentlest - kScanStep * static_cast<double>(i);
  };
  const auto count =
      static_cast<std::size_t>(std::llround((kScanGentlest - kScanSteepest) / kScanStep)) + 1;
  PlantLimit limit;
  limit.gentlest = kScanGentlest;
  limit.step = kScanStep;
  limit.first_failing = std::nan("");
  const Scenario s = load_scenario(mixed_file, base);
  limit.duration = s.timing.duration;
  const RunLog gentlest = run_at(kScanGentlest);
  const ConvergenceReading gentle = read_convergence(gentlest, th);
  if (!gentle.converged(th)) {
    limit.scanned = 1;
    limit.failing = 1;
    limit.gentle_gain_fails = true;
    limit.first_failing = kScanGentlest;
    limit.failing_run = gentle;
    return limit;
  }
  // Each gain's reading and settled distance, kept from the scan: on a chaotic band a rerun
  // need not read the same.
  std::vector<ConvergenceReading> readings(count);
  std::vector<double> distances(count, std::nan(""));
  std::vector<double> swings(count, std::nan(""));
  const MixedTrajectory path(std::get<MixedParams>(s.trajectory));
  const double last_corner = path.corner_times().empty() ? 0.0 : path.corner_times().back();
  const auto swing_after_last_corner = [&](const RunLog& log) {
    return swing_end(log, last_corner, last_corner, th.visible_e_theta) - last_corner;
  };
  readings[0] = gentle;
  const double window_from = gentlest.rows.back().t - th.convergence_window;
  distances[0] = mean_distance_from(gentlest, window_from);
  swings[0] = swing_after_last_corner(gentlest);
  const int signal = parallel_for(count - 1, 0, [&](std::size_t i) {
    const RunLog log = run_at(gain(i + 1));
    readings[i + 1] = read_convergence(log, th);
    distances[i + 1] = mean_distance_from(log, window_from);
    swings[i + 1] = swing_after_last_corner(log);
  });
  if (signal != 0) throw Interrupted(signal);
  limit.scanned = count;
  std::size_t first = count;
  for (std::size_t i = 0; i < count; ++i) {
    if (readings[i].converged(th)) {
      limit.steepest_converging = gain(i);
    } else {
      ++limit.failing;
      first = std::min(first, i);
    }
  }
  limit.last_converging = gain(first == count ? count - 1 : first - 1);
  if (first == count) return limit;
  limit.first_failing = gain(first);
  limit.failing_run = readings[first];
  limit.failing_swing = swings[first];
  limit.settled_distance = distances[first - 1];
  const double speed = std::get<MixedParams>(s.trajectory).speed;
  const double dt = s.timing.dt;
  limit.pulled_limit = held_step_gain_bounds(speed, limit.settled_distance, dt).k_theta_lower;
  // The ideal robot's wheels lag only if the scenario says so; a physics robot's follow its
  // servo, whose time constant on a gripping wheel is J / gain (plant/motor_params.hpp).
  limit.wheel_lag = plant == "kinematic" ? s.robot_params.motor_time_constant.value_or(0.0)
                                         : gripping_inertia(*s.model, s.physics.motor) /
                                               servo_gain(*s.model, s.physics.motor);
  limit.lagged_limit =
      lagged_k_theta_limit(0, speed, limit.settled_distance, dt, limit.wheel_lag).k_theta;
  return limit;
}

}  // namespace

ConvergenceVariants run_convergence(const ReportContext& ctx, const fs::path& data,
                                    const std::string& form, const ClaimThresholds& th,
                                    bool longer_scans) {
  const Override f{"controller.derivative_form", form};
  const Override longer{"duration", format_number(kConvergenceDuration)};
  // The scans' runs at the default physics steps: past the first failure the verdicts interleave
  // and a run's outcome depends on its step, which no refinement converges (the report says so).
  const Override unrefined{"physics.step_refinement", "off"};
  const fs::path mixed_file = ctx.scenarios / "mixed.yaml";
  const Scenario mixed = load_scenario(mixed_file, {f});
  const double speed = std::get<MixedParams>(mixed.trajectory).speed;  // [m/s]
  const double rho = mixed.controller.get<CarrotIolParams>().rho;      // [m]
  ConvergenceVariants c;
  // The pulled equilibrium's limit, at d = rho.
  c.limit = held_step_gain_bounds(speed, rho, mixed.timing.dt).k_theta_lower;
  const std::string inside = format_number(c.limit + 5.0);
  const std::string outside = format_number(c.limit - 5.0);
  c.straddling =
      run_variants(ctx, data / form / "convergence", mixed_file,
                   {{"k_theta = " + inside, {f, longer, {"controller.k_theta", inside}}},
                    {"k_theta = " + outside, {f, longer, {"controller.k_theta", outside}}}});
  const Override longest{"duration", format_number(kConvergenceCheckDuration)};
  for (const std::string& plant : kReportPlants) {
    c.limits.push_back(plant_limit(ctx, mixed_file, {f, longer, unrefined}, plant, th));
    if (longer_scans) {
      c.longer_limits.push_back(plant_limit(ctx, mixed_file, {f, longest, unrefined}, plant, th));
    }
  }
  const fs::path reversing = ctx.scenarios / "reversing.yaml";
  c.pushed = run_variants(ctx, data / form / "convergence", reversing, {{"reversing", {f}}});
  const MixedTrajectory path(std::get<MixedParams>(c.pushed.front().scenario.trajectory));
  c.reversal = path.corner_times().empty() ? 0.0 : path.corner_times().front();
  return c;
}

}  // namespace wmr::reproduce
