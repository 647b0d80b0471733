#include "scenario/load.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "core/read_file.hpp"
#include "model/robot_description.hpp"
#include "scenario/samples_csv.hpp"
#include "scenario/yaml_fields.hpp"

namespace wmr {

namespace {

// Scenario files are small; anything bigger is a mistake, not a scenario.
constexpr std::uintmax_t kMaxScenarioBytes = 1u << 20;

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
  const std::vector<std::string> parts = split_key(o.key);
  for (const std::string& part : parts) {
    if (part.empty()) throw InputError(where + "empty part in the key path");
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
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

void require_positive(YamlFields& fields, std::string_view key, double value) {
  if (!(value > 0.0)) fields.fail(key, "must be positive, got " + format_number(value));
}

void require_negative_gain(YamlFields& fields, std::string_view key, double value,
                           bool allow_unstable) {
  if (!allow_unstable && !(value < 0.0)) {
    fields.fail(key, "must be negative for the error dynamics de/dt = K e to converge (got " +
                         format_number(value) +
                         "); set controller.allow_unstable_gains: true to allow it");
  }
}

// A relative model path is looked up beside the scenario, then from the working folder,
// then from the project root, so that `models/diff_drive.urdf` works from anywhere.
std::filesystem::path resolve_model(const std::string& model,
                                    const std::filesystem::path& base_dir) {
  const std::filesystem::path path = model;
  if (path.is_absolute()) return path;
  for (const std::filesystem::path& root :
       {base_dir, std::filesystem::current_path(), std::filesystem::path(WMR_PROJECT_DIR)}) {
    std::error_code ec;
    if (std::filesystem::exists(root / path, ec)) return root / path;
  }
  return base_dir / path;
}

void read_robot(YamlFields fields, const std::filesystem::path& base_dir, Scenario& scenario) {
  const std::string model = fields.text("model", "models/diff_drive.urdf");
  DriveJointNames joints;
  joints.left = fields.text("left_wheel_joint", joints.left);
  joints.right = fields.text("right_wheel_joint", joints.right);
  try {
    scenario.model = std::make_shared<const RobotDescription>(
        load_robot_description(resolve_model(model, base_dir), joints));
  } catch (const InputError& e) {
    if (!fields.has("model")) throw;  // the default model: its own message says it all
    fields.fail("model", e.what());
  }
  const DriveDescription& drive = scenario.model->drive;
  scenario.robot = {drive.wheel_radius, drive.track_width};
  // r and b have one source, the model; a scenario may restate them but not contradict it.
  auto check_agrees = [&](const char* key, double model_value) {
    const auto stated = fields.optional_number(key);
    if (stated && std::abs(*stated - model_value) > 1e-9 * model_value) {
      fields.fail(key, format_number(*stated) + " disagrees with the model's " +
                           format_number(model_value) + " (" + scenario.model->source.string() +
                           "); for a deliberately miscalibrated controller set "
                           "robot.calibration instead");
    }
  };
  check_agrees("wheel_radius", drive.wheel_radius);
  check_agrees("track_width", drive.track_width);
  YamlFields calibration = fields.map("calibration");
  const double r_scale = calibration.number("wheel_radius_scale", 1.0);
  require_positive(calibration, "wheel_radius_scale", r_scale);
  const double b_scale = calibration.number("track_width_scale", 1.0);
  require_positive(calibration, "track_width_scale", b_scale);
  calibration.finish();
  scenario.controller_geometry = {drive.wheel_radius * r_scale, drive.track_width * b_scale};
  fields.finish();
}

PhysicsParams read_physics(YamlFields fields) {
  PhysicsParams p;
  p.dt = fields.number("dt", p.dt);
  require_positive(fields, "dt", p.dt);
  p.gravity = fields.number("gravity", p.gravity);
  require_positive(fields, "gravity", p.gravity);
  auto non_negative = [&](const char* key, double fallback) {
    const double value = fields.number(key, fallback);
    if (value < 0.0) fields.fail(key, "must not be negative, got " + format_number(value));
    return value;
  };
  p.friction = non_negative("friction", p.friction);
  p.rolling_friction = non_negative("rolling_friction", p.rolling_friction);
  p.spinning_friction = non_negative("spinning_friction", p.spinning_friction);
  p.caster_friction = non_negative("caster_friction", p.caster_friction);
  const double iterations = fields.number("solver_iterations", p.solver_iterations);
  if (iterations != std::floor(iterations) || iterations < 1 || iterations > 10000) {
    fields.fail("solver_iterations", "must be a whole number from 1 to 10000");
  }
  p.solver_iterations = static_cast<int>(iterations);
  p.settle_time = non_negative("settle_time", p.settle_time);
  p.wheel_effort = fields.optional_number("wheel_effort");
  if (p.wheel_effort) require_positive(fields, "wheel_effort", *p.wheel_effort);
  p.feedback = fields.choice("feedback", "ground_truth", {"ground_truth", "odometry"}) == "odometry"
                   ? Feedback::kOdometry
                   : Feedback::kGroundTruth;
  p.max_tilt = fields.number("max_tilt", p.max_tilt);
  if (!(p.max_tilt > 0.0 && p.max_tilt <= std::numbers::pi)) {
    fields.fail("max_tilt", "must lie in (0, pi] rad, got " + format_number(p.max_tilt));
  }
  p.max_height_change = fields.number("max_height_change", p.max_height_change);
  require_positive(fields, "max_height_change", p.max_height_change);
  p.max_speed = fields.optional_number("max_speed");
  if (p.max_speed) require_positive(fields, "max_speed", *p.max_speed);
  p.max_spin = fields.optional_number("max_spin");
  if (p.max_spin) require_positive(fields, "max_spin", *p.max_spin);
  fields.finish();
  return p;
}

// A classic controller's gain: positive, unless unstable gains are allowed.
double positive_gain(YamlFields& fields, std::string_view key, double fallback,
                     bool allow_unstable) {
  const double value = fields.number(key, fallback);
  if (!allow_unstable && !(value > 0.0)) {
    fields.fail(key, "must be positive for this controller to converge (got " +
                         format_number(value) +
                         "); set controller.allow_unstable_gains: true to allow it");
  }
  return value;
}

CarrotClassicParams read_carrot_classic(YamlFields fields, bool allow_unstable) {
  CarrotClassicParams p;
  p.k_heading = positive_gain(fields, "k_heading", p.k_heading, allow_unstable);
  p.speed = fields.choice("speed", "distance", {"distance", "reference"}) == "reference"
                ? CarrotSpeed::kReference
                : CarrotSpeed::kDistance;
  p.k_distance = positive_gain(fields, "k_distance", p.k_distance, allow_unstable);
  fields.finish();
  return p;
}

PurePursuitParams read_pure_pursuit(YamlFields fields, bool allow_unstable) {
  PurePursuitParams p;
  p.lookahead = fields.number("lookahead", p.lookahead);
  require_positive(fields, "lookahead", p.lookahead);
  p.k_speed = fields.number("k_speed", p.k_speed);
  if (!allow_unstable && p.k_speed < 0.0) {
    fields.fail("k_speed", "must not be negative (got " + format_number(p.k_speed) +
                               "); set controller.allow_unstable_gains: true to allow it");
  }
  fields.finish();
  return p;
}

PointOffsetIolParams read_point_offset_iol(YamlFields fields, bool allow_unstable) {
  PointOffsetIolParams p;
  p.b_offset = fields.number("b_offset", p.b_offset);
  require_positive(fields, "b_offset", p.b_offset);
  p.k_x = positive_gain(fields, "k_x", p.k_x, allow_unstable);
  p.k_y = positive_gain(fields, "k_y", p.k_y, allow_unstable);
  fields.finish();
  return p;
}

KanayamaParams read_kanayama(YamlFields fields, bool allow_unstable) {
  KanayamaParams p;
  p.k_x = positive_gain(fields, "k_x", p.k_x, allow_unstable);
  p.k_y = positive_gain(fields, "k_y", p.k_y, allow_unstable);
  p.k_theta = positive_gain(fields, "k_theta", p.k_theta, allow_unstable);
  fields.finish();
  return p;
}

// The paper's parameters sit directly under `controller:` (they came first, and every sweep
// and scenario names them so); each other controller has its own section. Every section is
// validated whatever the type, so that `wmr compare` can run any of them.
void read_controller(YamlFields fields, Scenario& scenario) {
  ControllerSpec& spec = scenario.controller;
  std::vector<std::string_view> type_names;
  for (const ControllerType type : controller_types()) {
    type_names.push_back(controller_type_name(type));
  }
  spec.type = *parse_controller_type(fields.choice("type", "carrot_iol", type_names));
  CarrotIolParams& c = spec.carrot_iol;
  c.dt = fields.number("dt", c.dt);
  require_positive(fields, "dt", c.dt);
  c.rho = fields.number("rho", c.rho);
  require_positive(fields, "rho", c.rho);
  scenario.allow_unstable_gains = fields.boolean("allow_unstable_gains", false);
  c.k_l = fields.number("k_l", c.k_l);
  require_negative_gain(fields, "k_l", c.k_l, scenario.allow_unstable_gains);
  c.k_theta = fields.number("k_theta", c.k_theta);
  require_negative_gain(fields, "k_theta", c.k_theta, scenario.allow_unstable_gains);
  c.max_wheel_speed = fields.optional_number("max_wheel_speed");
  if (c.max_wheel_speed) require_positive(fields, "max_wheel_speed", *c.max_wheel_speed);
  c.derivative_form = fields.choice("derivative_form", "exact", {"exact", "paper"}) == "paper"
                          ? DerivativeForm::kPaper
                          : DerivativeForm::kExact;
  c.guard_min_cos = fields.number("guard_min_cos", c.guard_min_cos);
  if (!(c.guard_min_cos > 0.0 && c.guard_min_cos < 1.0)) {
    fields.fail("guard_min_cos", "must lie in (0, 1)");
  }
  c.guard_min_distance = fields.number("guard_min_distance", c.guard_min_distance);
  require_positive(fields, "guard_min_distance", c.guard_min_distance);
  const bool allow = scenario.allow_unstable_gains;
  spec.carrot_classic = read_carrot_classic(fields.map("carrot_classic"), allow);
  spec.pure_pursuit = read_pure_pursuit(fields.map("pure_pursuit"), allow);
  spec.point_offset_iol = read_point_offset_iol(fields.map("point_offset_iol"), allow);
  spec.kanayama = read_kanayama(fields.map("kanayama"), allow);
  fields.finish();
  scenario.timing.dt = c.dt;
}

std::vector<MixedSegment> read_segments(const YamlSource& source, const YAML::Node& list,
                                        const std::string& path) {
  std::vector<MixedSegment> segments;
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlFields fields(source, list[i], path + "[" + std::to_string(i) + "]");
    MixedSegment segment;
    if (!fields.has("type")) fields.fail("type", "required key is missing");
    const std::string kind = fields.choice("type", "", {"straight", "arc", "corner"});
    if (kind == "corner") {
      segment.kind = MixedSegment::Kind::kCorner;
      segment.angle = fields.required_number("angle");
    } else {
      segment.kind = kind == "arc" ? MixedSegment::Kind::kArc : MixedSegment::Kind::kStraight;
      segment.duration = fields.required_number("duration");
      require_positive(fields, "duration", segment.duration);
      if (segment.kind == MixedSegment::Kind::kArc) {
        segment.turn_rate = fields.required_number("turn_rate");
      }
    }
    fields.finish();
    segments.push_back(segment);
  }
  return segments;
}

TrajectoryParams read_trajectory(YamlFields fields, const std::filesystem::path& base_dir) {
  if (!fields.has("type")) fields.fail("type", "required key is missing");
  const std::string type =
      fields.choice("type", "", {"line", "circle", "sinusoid", "spiral", "mixed", "samples"});
  TrajectoryParams params;
  if (type == "line") {
    LineParams p;
    p.start = fields.vec2("start", p.start);
    p.velocity = fields.vec2("velocity", p.velocity);
    params = p;
  } else if (type == "circle") {
    CircleParams p;
    p.center = fields.vec2("center", p.center);
    p.radius = fields.required_number("radius");
    require_positive(fields, "radius", p.radius);
    p.angular_speed = fields.required_number("angular_speed");
    p.phase = fields.number("phase", 0.0);
    params = p;
  } else if (type == "sinusoid") {
    SinusoidParams p;
    p.origin = fields.vec2("origin", p.origin);
    p.amplitude = fields.required_number("amplitude");
    p.angular_frequency = fields.required_number("angular_frequency");
    p.speed_y = fields.required_number("speed_y");
    params = p;
  } else if (type == "spiral") {
    SpiralParams p;
    p.scale = fields.required_number("scale");
    require_positive(fields, "scale", p.scale);
    p.growth = fields.required_number("growth");
    p.angular_speed = fields.required_number("angular_speed");
    params = p;
  } else if (type == "mixed") {
    MixedParams p;
    p.start = fields.vec2("start", p.start);
    p.heading = fields.number("heading", p.heading);
    p.speed = fields.required_number("speed");
    require_positive(fields, "speed", p.speed);
    p.segments =
        read_segments(fields.source(), fields.sequence("segments"), fields.path() + ".segments");
    params = p;
  } else {
    const std::string file = fields.required_text("file");
    std::filesystem::path resolved = file;
    if (resolved.is_relative()) resolved = base_dir / resolved;
    try {
      params = read_samples_csv(resolved);
    } catch (const InputError& e) {
      fields.fail("file", e.what());
    }
  }
  fields.finish();
  return params;
}

MetricsParams read_metrics(YamlFields fields) {
  MetricsParams m;
  m.transient = fields.number("transient", m.transient);
  if (fields.has("transient") && m.transient < 0.0)
    fields.fail("transient", "must not be negative");
  m.settle_band = fields.number("settle_band", m.settle_band);
  require_positive(fields, "settle_band", m.settle_band);
  fields.finish();
  return m;
}

RenderParams read_render(YamlFields fields, bool present) {
  RenderParams r;
  r.enabled = fields.boolean("enabled", present);
  r.fps = fields.number("fps", r.fps);
  require_positive(fields, "fps", r.fps);
  auto whole = [&](const char* key, int fallback, int low, int high) {
    const double value = fields.number(key, fallback);
    if (value != std::floor(value) || value < low || value > high) {
      fields.fail(key, "must be a whole number from " + std::to_string(low) + " to " +
                           std::to_string(high));
    }
    return static_cast<int>(value);
  };
  r.width = whole("width", r.width, 16, 4096);
  r.height = whole("height", r.height, 16, 4096);
  r.supersample = whole("supersample", r.supersample, 1, 4);
  r.camera = fields.choice("camera", "top", {"top", "chase"}) == "chase" ? CameraKind::kChase
                                                                         : CameraKind::kTop;
  r.video = fields.boolean("video", r.video);
  fields.finish();
  return r;
}

constexpr double kMaxFrames = 100'000;

bool frame_count_limit_exceeded(double duration, double fps) {
  return duration * fps + 1 > kMaxFrames;
}

// Each cap of the frames holds alone, but their product is the work: bound it up front.
void check_render_work(YamlFields& top, const Scenario& scenario) {
  constexpr double kMaxDrawnSide = 8192;   // [px], of the supersampled frame
  constexpr double kMaxSamples = 2e11;     // pixels drawn over all frames, about 15 minutes
  const RenderParams& r = scenario.render;
  if (r.width * r.supersample > kMaxDrawnSide || r.height * r.supersample > kMaxDrawnSide) {
    top.fail("render", "draws " + std::to_string(r.width * r.supersample) + " x " +
                           std::to_string(r.height * r.supersample) +
                           " pixels a frame (size times supersample); the limit is 8192 a side");
  }
  const double samples = (scenario.timing.duration * r.fps + 1) * r.width * r.height *
                         r.supersample * r.supersample;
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
      top.fail("render", "the reference reaches " + format_fixed(far, 0) +
                             " m from the origin; frames can show at most " +
                             format_fixed(kMaxRenderExtent, 0) + " m");
    }
  }
}

}  // namespace

namespace {

std::string format_hex_byte(unsigned char byte) {
  constexpr char kDigits[] = "0123456789abcdef";
  return {kDigits[byte >> 4], kDigits[byte & 15]};
}

}  // namespace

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
      return row.starts_with(m) && (row.size() == 3 || row[3] == ' ' || row[3] == '\t' ||
                                    row[3] == '\r');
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

Scenario parse_scenario(std::string_view yaml_text, const std::string& display_name,
                        const std::filesystem::path& base_dir,
                        const std::vector<Override>& overrides, const StopToken& stop) {
  YamlSource source(display_name);
  // yaml-cpp reads a NUL as the end of a scalar and control bytes as text; either way a
  // binary file would surface as some odd key. Say what it is instead.
  for (std::size_t i = 0, line = 1; i < yaml_text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(yaml_text[i]);
    if (byte == '\n') ++line;
    if (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t') {
      throw InputError(source.file() + ":" + std::to_string(line) + ": binary data (byte 0x" +
                       format_hex_byte(byte) + "), not a YAML scenario");
    }
  }
  refuse_second_document(yaml_text, source);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    source.fail(e.mark, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    source.fail(e.mark, "", "YAML error: " + e.msg);
  }
  for (const Override& o : overrides) apply_override(root, o, source);
  if (!root.IsDefined() || root.IsNull())
    throw InputError(source.file() + ": the scenario is empty");

  Scenario scenario;
  scenario.source = display_name;
  YamlFields top(source, root, "");
  scenario.name = top.text("name", std::filesystem::path(display_name).stem().string());
  if (!valid_name(scenario.name)) {
    top.fail("name", "must be 1-100 letters, digits, '_', '-' or '.', not starting with '.'");
  }
  scenario.timing.duration = top.required_number("duration");
  require_positive(top, "duration", scenario.timing.duration);
  const std::vector<double> pose = top.numbers("initial_pose", 3);
  scenario.initial_pose = {pose[0], pose[1], pose[2]};
  // A heading of 1e16 rad has no digits left below a turn: the plants would read it apart.
  constexpr double kMaxHeading = 1000.0;  // [rad]
  if (!(std::abs(pose[2]) <= kMaxHeading)) {
    top.fail("initial_pose", "the heading (third number) must lie within +-1000 rad, got " +
                                 format_number(pose[2]));
  }
  read_robot(top.map("robot"), base_dir, scenario);
  read_controller(top.map("controller"), scenario);
  scenario.physics = read_physics(top.map("physics"));
  if (!top.has("trajectory")) top.fail("trajectory", "required key is missing");
  scenario.trajectory = read_trajectory(top.map("trajectory"), base_dir);
  scenario.metrics = read_metrics(top.map("metrics"));
  const bool has_render = top.has("render");
  scenario.render = read_render(top.map("render"), has_render);
  top.finish();

  // Step counts are worked out in floating point and bounded before any becomes an integer,
  // so that no duration or step size can overflow them.
  const double steps = std::round(scenario.timing.duration / scenario.timing.dt);
  if (steps < 1.0) top.fail("duration", "is shorter than one controller period (controller.dt)");
  if (!(steps <= static_cast<double>(kMaxSteps))) {
    top.fail("duration", "needs " + describe_count(steps) + " controller steps; the limit is " +
                             std::to_string(kMaxSteps));
  }

  if (scenario.render.enabled &&
      frame_count_limit_exceeded(scenario.timing.duration, scenario.render.fps)) {
    top.fail("render", "asks for more than " + format_number(kMaxFrames) + " frames");
  }
  if (scenario.render.enabled) check_render_work(top, scenario);
  check_reference(top, scenario, stop);
  // The controller periods must hold a whole number of physics steps.
  const double ratio = scenario.timing.dt / scenario.physics.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0) {
    top.fail("physics", "physics.dt (" + format_number(scenario.physics.dt) +
                            " s) must divide controller.dt (" + format_number(scenario.timing.dt) +
                            " s) a whole number of times");
  }
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides,
                       const StopToken& stop) {
  const std::string text = read_text_file(file, kMaxScenarioBytes);
  return parse_scenario(text, file.string(), file.parent_path(), overrides, stop);
}

}  // namespace wmr
