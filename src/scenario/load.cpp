#include "scenario/load.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/paths.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"
#include "core/utf8.hpp"
#include "model/mesh_paths.hpp"
#include "model/robot_description.hpp"
#include "model/static_load.hpp"
#include "plant/plant_steps.hpp"
#include "scenario/samples_csv.hpp"
#include "scenario/yaml_fields.hpp"
#include "scenario/yaml_reader.hpp"

namespace wmr {

namespace {

// Scenario files are small; anything bigger is a mistake, not a scenario.
constexpr std::uintmax_t kMaxScenarioBytes = 1u << 20;

// yaml-cpp's parser recurses once per level of nesting and stops itself at a fixed depth
// (DepthGuard<500> in 0.7), with the message "bad file"; say what it found instead.
std::string nested_too_deep(const YAML::DeepRecursion& e) {
  return "nested deeper than " + std::to_string(e.depth() - 1) + " levels, the most yaml-cpp reads";
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

void apply_override(YAML::Node& root, const Override& o, YamlSource& source) {
  const std::string where = source.file() + ": " + o.origin + " " + shown(o.key) + ": ";
  if (o.value.empty()) throw InputError(where + "the value is empty");
  if (has_control_character(o.value)) {
    throw InputError(where + "the value holds a control character: \"" + shown(o.value) + "\"");
  }
  for (const auto& [text, what] : {std::pair{&o.key, "key"}, std::pair{&o.value, "value"}}) {
    if (const auto bad = first_invalid_utf8(*text)) {
      throw InputError(where + "the " + what + " is " + not_utf8_text(*text, *bad));
    }
  }
  const std::vector<std::string> parts = split_key(o.key);
  for (const std::string& part : parts) {
    if (part.empty()) throw InputError(where + "empty part in the key path");
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(where + "the value is " + nested_too_deep(e));
  } catch (const YAML::Exception& e) {
    throw InputError(where + "YAML syntax error in the value: " + e.msg);
  }
  if (value.IsMap()) throw InputError(where + "the value must be a scalar or a sequence");
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(where + "the scenario is not a map of keys");
  // reset() rebinds the handle; operator= would overwrite the node it points to.
  YAML::Node current;
  current.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = current[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      current[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child.reset(current[parts[i]]);
    }
    if (!child.IsMap()) throw InputError(where + shown(parts[i]) + " is not a map");
    current.reset(child);
  }
  const YAML::Node existing = current[parts.back()];
  if (existing.IsDefined() && existing.IsMap()) {
    throw InputError(where + "cannot replace a whole map; set one of its keys");
  }
  current[parts.back()] = value;
  source.mark_overridden(o.key, o.origin);
}

// A relative model path is looked up beside the scenario, then beside its folder (a project of
// scenarios/ and models/, as wmr's own), then from the working folder, then among wmr's own
// files (core/paths.hpp), so that `models/diff_drive.urdf` works from anywhere.
std::filesystem::path resolve_model(const std::string& model,
                                    const std::filesystem::path& base_dir) {
  std::filesystem::path path = model;
  if (path.is_absolute()) return path;
  for (const std::filesystem::path& root :
       {base_dir, base_dir.parent_path(), std::filesystem::current_path(), data_dir()}) {
    if (root.empty()) continue;
    std::error_code ec;
    if (std::filesystem::exists(root / path, ec)) return root / path;
  }
  return base_dir / path;
}

// The robot of the scenario: its model loaded, r and b from it (a scenario may restate them but
// not contradict them), and what the controller believes of them.
void load_robot(YamlFields robot_fields, const std::filesystem::path& base_dir,
                Scenario& scenario) {
  const RobotParams& params = scenario.robot_params;
  const auto named = [](const std::string& name) {
    return name.empty() ? std::nullopt : std::optional<std::string>(name);
  };
  UrdfOptions options;
  options.drive = {named(params.left_wheel_joint), named(params.right_wheel_joint)};
  // The resolved scenario names the folders absolutely, so that its copy finds them anywhere.
  std::string absolute_folders;
  for (const std::filesystem::path& folder : split_search_path(params.mesh_path)) {
    const std::filesystem::path full = folder.is_absolute() ? folder : base_dir / folder;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(full, ec);
    options.package_path.push_back((ec ? full : absolute).lexically_normal());
    absolute_folders +=
        (absolute_folders.empty() ? "" : ":") + options.package_path.back().string();
  }
  scenario.robot_params.mesh_path = absolute_folders;
  for (const std::filesystem::path& folder : ros_package_path()) {
    options.package_path.push_back(folder);
  }
  try {
    scenario.model = std::make_shared<const RobotDescription>(
        load_robot_description(resolve_model(params.model, base_dir), options));
  } catch (const InputError& e) {
    if (!robot_fields.has("model")) throw;  // the default model: its own message says it all
    robot_fields.fail("model", e.what());
  }
  const DriveDescription& drive = scenario.model->drive;
  scenario.robot = {drive.wheel_radius, drive.track_width};
  // The resolved scenario names the wheels it drives, found or named.
  scenario.robot_params.left_wheel_joint = scenario.model->joints[drive.left_joint].name;
  scenario.robot_params.right_wheel_joint = scenario.model->joints[drive.right_joint].name;
  // From here on the scenario names the file it loaded, so that its resolved copy runs anywhere.
  std::error_code ec;
  const std::filesystem::path loaded = std::filesystem::absolute(scenario.model->source, ec);
  scenario.robot_params.model = (ec ? scenario.model->source : loaded).lexically_normal().string();
  auto check_agrees = [&](const char* key, const std::optional<double>& stated, double model) {
    if (stated && std::abs(*stated - model) > 1e-9 * model) {
      robot_fields.fail(key, format_number(*stated) + " disagrees with the model's " +
                                 format_number(model) + " (" +
                                 shown(scenario.model->source.string(), 200) +
                                 "); for a deliberately miscalibrated controller set "
                                 "robot.calibration instead");
    }
  };
  check_agrees("wheel_radius", params.wheel_radius, drive.wheel_radius);
  check_agrees("track_width", params.track_width, drive.track_width);
  scenario.controller_geometry = {drive.wheel_radius * params.calibration.wheel_radius_scale,
                                  drive.track_width * params.calibration.track_width_scale};
}

// A `samples` trajectory's CSV, read from beside the scenario.
void load_samples(const YamlFields& trajectory_fields, const std::filesystem::path& base_dir,
                  Scenario& scenario) {
  auto* samples = std::get_if<SamplesParams>(&scenario.trajectory);
  if (!samples) return;
  std::filesystem::path resolved = samples->file;
  if (resolved.is_relative()) resolved = base_dir / resolved;
  try {
    const SamplesParams read = read_samples_csv(resolved, {samples->speed, samples->closed});
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(resolved, ec);
    samples->file = (ec ? resolved : absolute).lexically_normal().string();
    samples->t = read.t;
    samples->x = read.x;
    samples->y = read.y;
  } catch (const InputError& e) {
    trajectory_fields.fail("file", e.what());
  }
}

constexpr double kMaxFrames = 100'000;

bool frame_count_limit_exceeded(double duration, double fps) {
  return duration * fps + 1 > kMaxFrames;
}

// Whether `period` [s] holds a whole number (at least one) of steps of `step` [s].
bool divides(double period, double step) {
  const double ratio = period / step;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio && ratio >= 1.0;
}

// The controller periods must hold a whole number of physics steps, of each engine: physics.dt,
// and the step of each plant that has its own.
void check_physics_steps(YamlFields& top, const Scenario& scenario) {
  const auto check_step = [&](std::string_view section, std::string_view key, double step) {
    if (!divides(scenario.timing.dt, step)) {
      top.fail(section, std::string(section) + "." + std::string(key) + " (" + format_number(step) +
                            " s) must divide controller.dt (" + format_number(scenario.timing.dt) +
                            " s) a whole number of times");
    }
  };
  check_step("physics", "dt", scenario.physics.dt);
  for_each_stepped_plant(scenario.plants, [&](const auto& settings) {
    using Settings = std::decay_t<decltype(settings)>;
    check_step(Settings::kName, Settings::kStepKey, settings.step());
  });
}

// Each cap of the frames holds alone, but their product is the work: bound it up front.
void check_render_work(YamlFields& top, const Scenario& scenario) {
  constexpr double kMaxDrawnSide = 8192;  // [px], of the supersampled frame
  constexpr double kMaxSamples = 2e11;    // pixels drawn over all frames, about 15 minutes
  const RenderParams& r = scenario.render;
  if (r.width * r.supersample > kMaxDrawnSide || r.height * r.supersample > kMaxDrawnSide) {
    top.fail("render", "draws " + std::to_string(r.width * r.supersample) + " x " +
                           std::to_string(r.height * r.supersample) +
                           " pixels a frame (size times supersample); the limit is 8192 a side");
  }
  // A video frame must last less than the container's clock can count: ffmpeg refuses one of
  // 10^6 s (a rate of 1e-6) and takes one of 10^4 s. A rate of a frame a minute is slow enough.
  constexpr double kSlowestVideoRate = 1.0 / 60.0;  // [frames per second of video]
  if (r.video && !(r.fps * r.speed >= kSlowestVideoRate)) {
    top.fail("render", "the video would play " + format_number(r.fps * r.speed) +
                           " frames a second (render.fps x render.speed); the least is one a "
                           "minute");
  }
  const double samples =
      (scenario.timing.duration * r.fps + 1) * r.width * r.height * r.supersample * r.supersample;
  if (!(samples <= kMaxSamples)) {
    top.fail("render", "would draw " + describe_count(samples) +
                           " pixels over its frames (frames x size x supersample^2); the limit "
                           "is 200000000000");
  }
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// The reference must be finite over the whole run; a spiral that overflows is caught here,
// where it enters, rather than as NaN in a log. Frames need it within kMaxRenderExtent of the
// origin too: past that, GL's single-precision coordinates cannot place a robot to the
// millimetre, and the frame would show nothing useful.
void check_reference(YamlFields& top, const Scenario& scenario, const StopToken& stop) {
  constexpr double kMaxRenderExtent = 1e6;  // [m]
  const auto trajectory = make_trajectory(scenario.trajectory);
  const std::size_t steps = step_count(scenario.timing);
  Vec2 low = trajectory->at(0.0).position;
  Vec2 high = low;
  for (std::size_t k = 0; k <= steps; ++k) {
    if (k % 4096 == 0) stop.throw_if_stopped();
    const double t = static_cast<double>(k) * scenario.timing.dt;
    const ReferenceSample s = trajectory->at(t);
    if (!s.position.allFinite() || !s.velocity.allFinite()) {
      top.fail("trajectory", "the reference is not finite at t = " + format_number(t) +
                                 " s; shorten the duration or change the parameters");
    }
    low = low.cwiseMin(s.position);
    high = high.cwiseMax(s.position);
  }
  if (scenario.render.enabled) {
    const double far = std::max(low.cwiseAbs().maxCoeff(), high.cwiseAbs().maxCoeff());
    if (!(far <= kMaxRenderExtent)) {
      top.fail("render", "the reference reaches " + format_decimal(far, 0) +
                             " m from the origin; frames can show at most " +
                             format_fixed(kMaxRenderExtent, 0) + " m");
    }
    // The robot starts where the scenario puts it, which may be far from its reference.
    const Pose2& start = scenario.initial_pose;
    const double start_far = std::max(std::abs(start.x), std::abs(start.y));
    if (!(start_far <= kMaxRenderExtent)) {
      top.fail("initial_pose", "the robot starts " + format_decimal(start_far, 0) +
                                   " m from the origin; frames can show at most " +
                                   format_fixed(kMaxRenderExtent, 0) + " m");
    }
  }
}

}  // namespace

// The value of `key` in the map `node`, or an undefined node: unlike yaml-cpp's operator[],
// neither inserts nor throws.
YAML::Node member(const YAML::Node& node, std::string_view key) {
  if (!node.IsDefined() || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& entry : node) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// yaml-cpp's Load reads the first document and ignores the rest, and its LoadAll never ends on
// some malformed text (", 0[0, 0, 0# " made it loop, found by fuzzing). Document markers
// can only stand at the start of a line, outside any scalar, so the lines tell: a `---` after
// content, or content after a `...`, starts a second document.
void refuse_second_document(std::string_view text, const YamlSource& source) {
  bool content = false;
  bool ended = false;
  std::size_t line = 0;
  for (std::size_t start = 0; start <= text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(start, end - start);
    start = end + 1;
    const auto marker = [&](std::string_view m) {
      return row.starts_with(m) &&
             (row.size() == 3 || row[3] == ' ' || row[3] == '\t' || row[3] == '\r');
    };
    const std::size_t first = row.find_first_not_of(" \t\r");
    const bool blank = first == std::string_view::npos || row[first] == '#';
    YAML::Mark mark;
    mark.line = static_cast<int>(line);
    if (marker("---")) {
      if (content || ended) {
        source.fail(mark, "", "a second YAML document (after ---); a scenario is one document");
      }
      const std::size_t rest = row.find_first_not_of(" \t\r", 3);
      content = rest != std::string_view::npos && row[rest] != '#';
    } else if (marker("...")) {
      ended = true;
    } else if (!blank && row[0] != '%') {
      if (ended) {
        source.fail(mark, "", "a second YAML document (after ...); a scenario is one document");
      }
      content = true;
    }
  }
}

Override parse_override(std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw InputError("--set " + shown(assignment) + ": expected KEY=VALUE");
  }
  return {std::string(assignment.substr(0, equals)), std::string(assignment.substr(equals + 1))};
}

namespace {

// yaml-cpp reads a NUL as the end of a scalar and control bytes as text; either way a binary
// file would surface as some odd key. It stops at a byte that is not UTF-8 and keeps what came
// before, so that a file with one in its first value was "empty", and one with it later lost
// its keys from there on. Say what it is instead.
void refuse_binary(std::string_view yaml_text, const YamlSource& source) {
  for (std::size_t i = 0, line = 1; i < yaml_text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(yaml_text[i]);
    if (byte == '\n') ++line;
    if (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t') {
      throw InputError(source.file() + ":" + std::to_string(line) + ": binary data (byte " +
                       hex_byte(byte) + "), not a YAML scenario");
    }
  }
  if (const auto bad = first_invalid_utf8(yaml_text)) {
    throw InputError(source.file() + ":" + std::to_string(line_of(yaml_text, *bad)) + ": " +
                     not_utf8_text(yaml_text, *bad));
  }
}

// The document with the overrides applied; syntax errors name the file, line and column.
YAML::Node parse_document(std::string_view yaml_text, const std::vector<Override>& overrides,
                          YamlSource& source) {
  refuse_binary(yaml_text, source);
  refuse_second_document(yaml_text, source);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp marks where its scanner had read ahead to, which in a flow collection lies up to
    // a line's worth past the place, even past the end: name the line only, within the text.
    const auto lines =
        std::count(yaml_text.begin(), yaml_text.end(), '\n') + (yaml_text.ends_with('\n') ? 0 : 1);
    const auto line =
        std::clamp<std::ptrdiff_t>(e.mark.line + 1, 1, std::max<std::ptrdiff_t>(lines, 1));
    throw InputError(source.file() + ":" + std::to_string(line) + ": YAML " + nested_too_deep(e));
  } catch (const YAML::ParserException& e) {
    source.fail(e.mark, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    source.fail(e.mark, "", "YAML error: " + e.msg);
  }
  for (const Override& o : overrides) apply_override(root, o, source);
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(source.file() + ": the scenario is empty");
  }
  return root;
}

// Gains are checked against their converging sign unless the scenario allows otherwise,
// which it says in the same section: that flag is read before the rest (its type is checked
// with the rest).
ReadContext read_context(const YAML::Node& root) {
  ReadContext context;
  const YAML::Node controller = member(root, "controller");
  if (controller.IsDefined() && controller.IsMap()) {
    const YAML::Node allow = member(controller, "allow_unstable_gains");
    context.allow_unstable_gains =
        allow.IsDefined() && allow.IsScalar() && allow.Tag() != "!" && allow.Scalar() == "true";
  }
  return context;
}

// An MP4 video's frames are kVideoWidth x kVideoHeight (720p, for a talk's screen) where the
// scenario sizes neither width nor height. PNG frames alone keep RenderParams' 640 x 480, which
// a run of hundreds of them writes four times faster, and so does a GIF, for which ffmpeg holds
// every frame in memory (a 40 s run's 201 frames: 180 MB at 640 x 480, 560 MB at 720p).
void video_frame_size(const YAML::Node& render, RenderParams& params) {
  if (!params.video || params.video_format != VideoFormat::kMp4 || !render.IsMap()) return;
  if (member(render, "width").IsDefined() || member(render, "height").IsDefined()) return;
  params.width = RenderParams::kVideoWidth;
  params.height = RenderParams::kVideoHeight;
}

// An engine step that the scenario leaves to its default becomes the largest step, at most
// the default, that divides controller.dt: a 0.01 s controller period gets Bullet steps of
// 1/300 s instead of a refusal. A step the scenario gives is checked, never changed.
void fit_default_steps(const YAML::Node& root, Scenario& scenario) {
  const auto given = [&](const char* section, const char* key) {
    const YAML::Node node = member(root, section);
    return node.IsDefined() && node.IsMap() && member(node, key).IsDefined();
  };
  const auto fitted = [&](double preferred) {
    if (divides(scenario.timing.dt, preferred)) return preferred;
    return scenario.timing.dt / std::ceil(scenario.timing.dt / preferred);
  };
  if (!given("physics", "dt")) {
    scenario.physics.dt = fitted(scenario.physics.dt);
    scenario.default_step_keys.emplace_back("physics.dt");
  }
  // The servo gain that follows the robot, written out so that the resolved scenario shows it.
  MotorParams& motor = scenario.physics.motor;
  if (scenario.model && !motor.servo_gain) motor.servo_gain = servo_gain(*scenario.model, motor);
  // A plant with a step of its own (plant/<name>/<name>_params.hpp) chooses its default.
  std::apply(
      [&](auto&... own) {
        const auto fit = [&](auto& settings) {
          using Settings = std::decay_t<decltype(settings)>;
          const auto own_given = [&](const char* key) {
            return given(Settings::kName.data(), key);
          };
          if constexpr (requires {
                          settings.follow_robot(*scenario.model, scenario.physics, own_given);
                        }) {
            if (scenario.model) settings.follow_robot(*scenario.model, scenario.physics, own_given);
          }
          if constexpr (requires { Settings::kStepKey; }) {
            if (!given(Settings::kName.data(), Settings::kStepKey.data())) {
              settings.step() =
                  fitted(settings.default_step(scenario.model.get(), scenario.physics));
              scenario.default_step_keys.push_back(std::string(Settings::kName) + "." +
                                                   std::string(Settings::kStepKey));
            }
          }
        };
        (fit(own), ...);
      },
      scenario.plants);
}

// The name and the start pose, checked before the robot and the trajectory are loaded.
void check_name_and_pose(YamlFields& top, const Scenario& scenario) {
  if (!valid_name(scenario.name)) {
    top.fail("name", "must be 1-100 letters, digits, '_', '-' or '.', not starting with '.'");
  }
  // A heading of 1e16 rad has no digits left below a turn: the plants would read it apart.
  constexpr double kMaxHeading = 1000.0;  // [rad]
  if (!(std::abs(scenario.initial_pose.theta) <= kMaxHeading)) {
    top.fail("initial_pose", "the heading (third number) must lie within +-1000 rad, got " +
                                 format_number(scenario.initial_pose.theta));
  }
}

// The DC line needs both of its ends, and the rolling resistance each drive wheel's load.
void check_motor(YamlFields& top, const Scenario& scenario) {
  const MotorParams& motor = scenario.physics.motor;
  if (motor.stall_torque.has_value() != motor.no_load_speed.has_value()) {
    top.fail("physics", std::string("physics.motor.") +
                            (motor.stall_torque ? "stall_torque" : "no_load_speed") +
                            " needs physics.motor." +
                            (motor.stall_torque ? "no_load_speed" : "stall_torque") +
                            ": the DC motor's torque-speed line takes both");
  }
  if (!std::isfinite(motor.reflected_inertia())) {
    top.fail("physics",
             "physics.motor.rotor_inertia x gear_ratio^2, the rotor's inertia at the "
             "wheel, is not a finite number");
  }
  if (motor.rolling_resistance > 0.0 && scenario.model) {
    try {
      static_wheel_load(*scenario.model, scenario.physics.gravity,
                        scenario.model->drive.left_joint);
    } catch (const std::logic_error& e) {
      top.fail("physics", std::string("physics.motor.rolling_resistance needs each drive "
                                      "wheel's load at rest, and there is none: ") +
                              e.what());
    }
  }
}

// The checks that span several keys, once every key has been read.
void check_whole_scenario(YamlFields& top, const Scenario& scenario, const StopToken& stop) {
  // Step counts are worked out in floating point and bounded before any becomes an integer,
  // so that no duration or step size can overflow them.
  const double steps = std::round(scenario.timing.duration / scenario.timing.dt);
  if (scenario.timing.dt > scenario.timing.duration) {
    top.fail("duration", "is shorter than one controller period (controller.dt = " +
                             format_number(scenario.timing.dt) + " s)");
  }
  if (!(steps <= static_cast<double>(kMaxSteps))) {
    top.fail("duration", "needs " + describe_count(steps) + " controller steps; the limit is " +
                             std::to_string(kMaxSteps) + " (duration over controller.dt)");
  }
  if (scenario.render.enabled &&
      frame_count_limit_exceeded(scenario.timing.duration, scenario.render.fps)) {
    top.fail("render", "asks for more than " + format_number(kMaxFrames) + " frames");
  }
  if (scenario.render.enabled) check_render_work(top, scenario);
  check_reference(top, scenario, stop);
  check_physics_steps(top, scenario);
  check_motor(top, scenario);
}

}  // namespace

Scenario parse_scenario(std::string_view yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir,
                        const std::vector<Override>& overrides, const StopToken& stop) {
  YamlSource source(display_name);
  const YAML::Node root = parse_document(yaml_text, overrides, source);

  Scenario scenario;
  scenario.source = display_name;
  scenario.overrides = overrides;
  scenario.name = std::filesystem::path(display_name).stem().string();
  YamlFields top(source, root, "");
  const ReadContext context = read_context(root);
  YamlReader reader(top, context);
  Scenario::fields(scenario, reader);
  top.finish();
  check_name_and_pose(top, scenario);

  // A `render:` section turns frames on unless it says otherwise.
  if (top.has("render")) {
    const YAML::Node render = member(root, "render");
    if (!(render.IsMap() && member(render, "enabled").IsDefined())) scenario.render.enabled = true;
    video_frame_size(render, scenario.render);
  }
  load_robot(top.map("robot"), base_dir, scenario);
  load_samples(top.map("trajectory"), base_dir, scenario);
  fit_default_steps(root, scenario);
  check_whole_scenario(top, scenario, stop);
  return scenario;
}

std::filesystem::path find_scenario(const std::filesystem::path& file) {
  std::error_code ec;
  if (file.is_absolute() || std::filesystem::exists(file, ec)) return file;
  const std::filesystem::path shipped = data_dir();
  if (shipped.empty()) return file;
  for (const std::filesystem::path& candidate : {shipped / file, shipped / "scenarios" / file}) {
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return file;
}

std::string read_scenario_text(const std::filesystem::path& file) {
  return read_text_file(file, kMaxScenarioBytes);
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides,
                       const StopToken& stop) {
  const std::filesystem::path found = find_scenario(file);
  return parse_scenario(read_scenario_text(found), found.string(), found.parent_path(), overrides,
                        stop);
}

double drive_wheel_effort(const Scenario& scenario) {
  const RobotDescription& robot = *scenario.model;
  return drive_wheel_effort(robot, scenario.physics);
}

double wheels_grip_limit(const Scenario& scenario) {
  return grip_limit_friction(*scenario.model, scenario.physics.gravity,
                             drive_wheel_effort(scenario));
}

}  // namespace wmr
