// Hostile inputs, end to end through the command line: each must exit with code 2, print one
// line that names the problem, and write nothing, neither to the output folder nor beside
// the inputs.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <random>
#include <sstream>

#include "apps/cli.hpp"
#include "core/text.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

const std::string kBase = "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n";

std::string with(const std::string& extra) { return kBase + extra; }

// A scenario whose trajectory is `samples` from `csv`.
std::string samples_scenario(const std::string& csv) {
  return "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: samples, file: " + csv +
         " }\n";
}

std::string model_scenario(const std::string& urdf) {
  return with("robot: { model: " + urdf + " }\n");
}

// The shipped model with one piece replaced.
std::string shipped_model_with(const std::string& from, const std::string& to) {
  std::string urdf = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  const std::size_t at = urdf.find(from);
  if (at == std::string::npos) throw std::logic_error("not in the model: " + from);
  return urdf.replace(at, from.size(), to);
}

// Every hostile file, made once per test process.
class HostileFiles {
 public:
  static const HostileFiles& get() {
    static const HostileFiles files;
    return files;
  }
  const fs::path& dir() const { return dir_.path(); }
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir())) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  HostileFiles() {
    const auto put = [&](const std::string& name, const std::string& text) {
      test::write_text(dir_ / name, text);
    };
    put("empty.yaml", "");
    put("blank.yaml", "\n   \n\t\n");
    put("comment.yaml", "# nothing but a comment\n");
    std::mt19937 bytes(12345);
    std::string garbage(512, '\0');
    for (char& c : garbage) c = static_cast<char>(bytes() & 0xff);
    put("garbage.yaml", garbage);
    put("list.yaml", "- 1\n- 2\n");
    put("scalar.yaml", "hello\n");
    put("syntax.yaml", "duration: [1, 2\n");
    put("duplicate.yaml", with("duration: 20\n"));
    put("alias_cycle_map.yaml", with("controller: &c { k_l: *c }\n"));
    put("alias_cycle_list.yaml",
        "duration: 10\ninitial_pose: &p [0, 0, *p]\ntrajectory: { type: line }\n");
    std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i < 9; ++i) {
      laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
      for (int j = 0; j < 10; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(i - 1);
      laughs += "]\n";
    }
    put("laughs_key.yaml", with(laughs));
    put("laughs_value.yaml",
        laughs + "duration: 10\ninitial_pose: *a8\ntrajectory: { type: line }\n");
    put("huge_number.yaml", with("physics: { dt: 1e400 }\n"));
    put("nan_word.yaml", with("controller: { k_l: .nan }\n"));
    put("nan_string.yaml", with("controller: { k_l: \"nan\" }\n"));
    put("inf_string.yaml", with("controller: { k_theta: \"-inf\" }\n"));
    put("inf_word.yaml", with("controller: { rho: .inf }\n"));
    put("hex_number.yaml", with("controller: { rho: 0x10 }\n"));
    put("negative_duration.yaml",
        "duration: -5\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n");
    put("zero_duration.yaml", "duration: 0\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n");
    put("long_duration.yaml",
        "duration: 1e12\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n");
    put("zero_dt.yaml", with("controller: { dt: 0 }\n"));
    put("negative_rho.yaml", with("controller: { rho: -0.05 }\n"));
    put("zero_radius.yaml",
        "duration: 10\ninitial_pose: [0, 0, 0]\n"
        "trajectory: { type: circle, radius: 0, angular_speed: 0.2 }\n");
    put("negative_width.yaml", with("render: { width: -640 }\n"));
    put("zero_fps.yaml", with("render: { fps: 0 }\n"));
    put("huge_frames.yaml", with("render: { fps: 1e6 }\n"));
    put("negative_effort.yaml", with("physics: { wheel_effort: -1 }\n"));
    put("zero_iterations.yaml", with("physics: { solver_iterations: 0 }\n"));
    put("no_trajectory.yaml", "duration: 10\ninitial_pose: [0, 0, 0]\n");
    put("short_pose.yaml", "duration: 10\ninitial_pose: [0, 0]\ntrajectory: { type: line }\n");
    put("too_large.yaml", kBase + "# " + std::string(2u << 20, 'x') + "\n");

    // Trajectory CSVs.
    std::string million = "t,x,y\n";
    million.reserve(24'000'000);
    for (int i = 0; i <= 1'000'000; ++i) {
      million += std::to_string(i) + ".0,0.1,0\n";
    }
    put("million.csv", million);
    put("million.yaml", samples_scenario("million.csv"));
    put("repeated.csv", "t,x,y\n0,0,0\n1,1,0\n1,2,0\n");
    put("repeated.yaml", samples_scenario("repeated.csv"));
    put("empty.csv", "");
    put("empty_csv.yaml", samples_scenario("empty.csv"));
    put("binary.csv", std::string("t,x,y\n0,0,0\n1,\0\0\x01,0\n", 20));
    put("binary_csv.yaml", samples_scenario("binary.csv"));
    put("nan.csv", "t,x,y\n0,0,0\n1,nan,0\n");
    put("nan_csv.yaml", samples_scenario("nan.csv"));
    put("one_row.csv", "t,x,y\n0,0,0\n");
    put("one_row.yaml", samples_scenario("one_row.csv"));
    fs::create_directory(dir_ / "folder.csv");
    put("folder_csv.yaml", samples_scenario("folder.csv"));

    // Robot models.
    put("no_links.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"r\"/>\n");
    put("no_links.yaml", model_scenario("no_links.urdf"));
    put("cycle.urdf", shipped_model_with("</robot>",
                                         "  <joint name=\"loop\" type=\"fixed\"><parent "
                                         "link=\"left_wheel\"/><child link=\"base_link\"/>"
                                         "</joint>\n</robot>"));
    put("cycle.yaml", model_scenario("cycle.urdf"));
    put("mesh.urdf",
        shipped_model_with("<geometry><box size=\"0.42 0.22 0.10\"/></geometry>",
                           "<geometry><mesh filename=\"base.stl\" scale=\"0 1 1\"/></geometry>"));
    put("mesh.yaml", model_scenario("mesh.urdf"));
    put("massless_wheel.urdf", shipped_model_with("<mass value=\"0.5\"/>", "<mass value=\"0\"/>"));
    put("massless_wheel.yaml", model_scenario("massless_wheel.urdf"));
    put("wrong_axis.urdf", shipped_model_with("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>"));
    put("wrong_axis.yaml", model_scenario("wrong_axis.urdf"));
    put("empty.urdf", "");
    put("empty_urdf.yaml", model_scenario("empty.urdf"));
    put("missing_model.yaml", model_scenario("nowhere.urdf"));

    // Inputs of issue 11: tags, documents, unbounded work, deep models.
    put("tag.yaml", with("controller: { k_l: !!str 10 }\n"));
    put("tag_on_a_map.yaml", with("physics: !!map { dt: 0.001 }\n"));
    put("two_documents.yaml", kBase + "---\nduration: 5\n");
    put("content_after_the_end.yaml", kBase + "...\nduration: 5\n");
    put("load_all_never_ends.yaml", ", 0[0, 0, 0# ");
    put("tiny_physics_dt.yaml", with("physics: { dt: 1e-12 }\n"));
    put("tinier_physics_dt.yaml", with("physics: { dt: 1e-22 }\n"));
    put("long_settle.yaml", with("physics: { settle_time: 1e9 }\n"));
    put("duration_1e308.yaml",
        "duration: 1e308\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n");
    put("far_render.yaml",
        "duration: 10\ninitial_pose: [0, 0, 0]\n"
        "trajectory: { type: line, start: [1e16, 0] }\nrender: {}\n");
    put("farther_render.yaml",
        "duration: 10\ninitial_pose: [0, 0, 0]\n"
        "trajectory: { type: line, start: [1e100, 0] }\nrender: {}\n");
    put("far_start.yaml",
        "duration: 10\ninitial_pose: [2e6, 0, 0]\ntrajectory: { type: line }\nrender: {}\n");
    put("null_segment.yaml",
        "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: mixed, speed: 1, segments: [~] "
        "}\n");
    put("null_duration.yaml", "duration:\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n");
    put("null_velocity.yaml",
        "duration: 10\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line, velocity: null }\n");
    put("null_section.yaml", with("physics: ~\n"));
    put("slow_video.yaml", with("render: { video: true, speed: 5e-324 }\n"));
    put("many_iterations.yaml",
        "duration: 1000\ninitial_pose: [0, 0, 0]\ntrajectory: { type: line }\n"
        "physics: { solver_iterations: 10000 }\n");
    put("mimic.urdf",
        shipped_model_with("<limit effort=\"1.0\" velocity=\"30.0\"/>",
                           "<limit effort=\"1.0\" velocity=\"30.0\"/><mimic joint=\"x\"/>"));
    put("mimic.yaml", model_scenario("mimic.urdf"));
    put("xacro.urdf", shipped_model_with("<mass value=\"3.9\"/>", "<mass value=\"${m}\"/>"));
    put("xacro.yaml", model_scenario("xacro.urdf"));
    put("two_parents.urdf",
        shipped_model_with("</robot>",
                           "<joint name=\"z_again\" type=\"fixed\"><parent link=\"left_wheel\"/>"
                           "<child link=\"right_wheel\"/></joint></robot>"));
    put("two_parents.yaml", model_scenario("two_parents.urdf"));
    {
      std::string nest = "<?xml version=\"1.0\"?>\n<robot name=\"deep\">";
      for (int i = 0; i < 50000; ++i) nest += "<a>";
      for (int i = 0; i < 50000; ++i) nest += "</a>";
      put("deep_xml.urdf", nest + "</robot>\n");
    }
    put("deep_xml.yaml", model_scenario("deep_xml.urdf"));
    // Nests that once hid from the scan of the nesting and overflowed TinyXML's stack.
    const auto hidden_nest = [&](const std::string& name, const std::string& before,
                                 const std::string& open, const std::string& close,
                                 const std::string& after) {
      std::string nest = before;
      for (int i = 0; i < 50000; ++i) nest += open;
      for (int i = 0; i < 50000; ++i) nest += close;
      put(name + ".urdf", nest + after);
      put(name + ".yaml", model_scenario(name + ".urdf"));
    };
    hidden_nest("nest_behind_the_declaration", "<?xml version=\"><!--\" ?>\n<robot name=\"r\">",
                "<a>", "</a>", "</robot>\n<!-- -->\n");
    hidden_nest("nest_of_0x7f", "<?xml version=\"1.0\"?>\n<robot name=\"r\">", "<\x7f>", "</\x7f>",
                "</robot>\n");
    hidden_nest("nest_behind_a_reference", "<?xml version=\"1.0\"?>\n<robot name=\"r\">&#x<!--x;",
                "<a>", "</a>", "</robot>\n<!-- -->\n");
    put("byte_order_mark.urdf", shipped_model_with("<robot", "<robot\xef\xbb\xbf"));
    put("byte_order_mark.yaml", model_scenario("byte_order_mark.urdf"));
    put("not_utf8_value.yaml", "name: a\xff\n" + kBase);
    put("not_utf8_later.yaml",
        test::read_file(test::source_dir() /
                        "tests/fuzz/regressions/scenario/not_utf8_read_as_empty"));
    put("nested_2000_deep.yaml", with("a: " + std::string(2000, '[') + "\n"));
    put("nested_499_deep.yaml", with("a: " + std::string(498, '[') + std::string(498, ']') + "\n"));
    put("nested_500_deep.yaml", with("a: " + std::string(499, '[') + std::string(499, ']') + "\n"));
    put("chain.urdf", test::read_file(test::source_dir() /
                                      "tests/fuzz/regressions/urdf/chain_of_12000_links.urdf"));
    put("chain.yaml", model_scenario("chain.urdf"));
    put("nan_mass.urdf", shipped_model_with("<mass value=\"0.5\"/>", "<mass value=\"nan\"/>"));
    put("nan_mass.yaml", model_scenario("nan_mass.urdf"));
    put("huge_heading.yaml",
        "duration: 10\ninitial_pose: [0, 0, 1e16]\ntrajectory: { type: line }\n");
    put("huge_pixels.yaml", with("render: { width: 4096, height: 4096, supersample: 4 }\n"));

    // Paths that are not readable files.
    fs::create_directory(dir_ / "a_folder.yaml");
    ::mkfifo((dir_ / "fifo.yaml").c_str(), 0644);
    fs::create_symlink(dir_ / "gone.yaml", dir_ / "dangling.yaml");
    put("a_file", "x");
    fs::create_directory(dir_ / "a_real_folder");
    fs::create_directory_symlink(dir_ / "a_real_folder", dir_ / "link_to_a_folder");
  }

  test::TempDir dir_;
};

struct Hostile {
  const char* label;
  std::vector<std::string> args;  // "@in/" is the hostile files, "@out/" a fresh folder
  std::string message;
};

void PrintTo(const Hostile& h, std::ostream* os) { *os << h.label; }

class HostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(HostileInput, ExitsTwoWithOneLineAndWritesNothing) {
  if (GetParam().message.find("bullet run") != std::string::npos) WMR_NEEDS_BULLET();
  const HostileFiles& files = HostileFiles::get();
  const std::vector<std::string> before = files.listing();
  test::TempDir out;
  std::vector<std::string> args{"wmr"};
  for (std::string a : GetParam().args) {
    if (a.rfind("@in/", 0) == 0) a = (files.dir() / a.substr(4)).string();
    if (a.rfind("@out/", 0) == 0) a = (out.path() / a.substr(5)).string();
    args.push_back(a);
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream stdout_text, stderr_text;
  const int code = run_cli(static_cast<int>(argv.size()), argv.data(), stdout_text, stderr_text);
  const std::string err = stderr_text.str();
  EXPECT_EQ(code, 2) << err;
  EXPECT_NE(err.find(GetParam().message), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "not one line: " << err;
  EXPECT_LE(err.size(), std::string("wmr: \n").size() + kMaxMessageLength) << err;
  EXPECT_TRUE(fs::is_empty(out.path()));
  EXPECT_EQ(files.listing(), before);
}

std::vector<Hostile> run_of(const char* label, const std::string& file, std::string message) {
  return {{label, {"run", "@in/" + file, "--out", "@out/r"}, std::move(message)}};
}

std::vector<Hostile> hostile_inputs() {
  const std::vector<std::pair<const char*, std::pair<std::string, std::string>>> files = {
      {"empty_file", {"empty.yaml", "empty.yaml: the scenario is empty"}},
      {"blank_file", {"blank.yaml", "blank.yaml: the scenario is empty"}},
      {"comment_only", {"comment.yaml", "comment.yaml: the scenario is empty"}},
      {"binary_garbage", {"garbage.yaml", "garbage.yaml:1: binary data (byte 0x"}},
      {"top_level_list", {"list.yaml", "list.yaml:1:1: scenario: expected a map of keys"}},
      {"top_level_scalar", {"scalar.yaml", "scalar.yaml:1:1: scenario: expected a map of keys"}},
      {"yaml_syntax", {"syntax.yaml", "syntax.yaml:2:1: YAML syntax error"}},
      {"duplicate_key", {"duplicate.yaml", "duplicate.yaml:4:1: duration: duplicate key"}},
      {"alias_cycle_in_a_map",
       {"alias_cycle_map.yaml", "controller.k_l: expected a number, got a map"}},
      {"alias_cycle_in_a_list",
       {"alias_cycle_list.yaml", "initial_pose[2]: expected a number, got a sequence"}},
      {"billion_laughs_under_unknown_key", {"laughs_key.yaml", ":4:1: a0: unknown key"}},
      {"billion_laughs_as_a_value",
       {"laughs_value.yaml", "initial_pose: expected a sequence of 3 numbers, got 10 items"}},
      {"huge_number", {"huge_number.yaml", "physics.dt: number out of range: \"1e400\""}},
      {"nan", {"nan_word.yaml", "controller.k_l: expected a finite number, got \".nan\""}},
      {"nan_as_string",
       {"nan_string.yaml", "controller.k_l: expected a number, got the quoted string \"nan\""}},
      {"infinity_as_string",
       {"inf_string.yaml",
        "controller.k_theta: expected a number, got the quoted string \"-inf\""}},
      {"infinity", {"inf_word.yaml", "controller.rho: expected a finite number, got \".inf\""}},
      {"hex_number", {"hex_number.yaml", "controller.rho: expected a number, got \"0x10\""}},
      {"negative_duration", {"negative_duration.yaml", "duration: must be positive, got -5"}},
      {"zero_duration", {"zero_duration.yaml", "duration: must be positive, got 0"}},
      {"duration_1e12",
       {"long_duration.yaml",
        "duration: needs 20000000000000 controller steps; the limit is 1000000"}},
      {"zero_dt", {"zero_dt.yaml", "controller.dt: must be positive, got 0"}},
      {"negative_rho", {"negative_rho.yaml", "controller.rho: must be positive, got -0.05"}},
      {"zero_radius", {"zero_radius.yaml", "trajectory.radius: must be positive, got 0"}},
      {"negative_frame_width",
       {"negative_width.yaml", "render.width: must be a whole number from 16 to 4096"}},
      {"zero_fps", {"zero_fps.yaml", "render.fps: must be positive, got 0"}},
      {"too_many_frames", {"huge_frames.yaml", "render: asks for more than"}},
      {"negative_motor_effort",
       {"negative_effort.yaml", "physics.wheel_effort: must be positive, got -1"}},
      {"zero_solver_iterations",
       {"zero_iterations.yaml",
        "physics.solver_iterations: must be a whole number from 1 to 10000"}},
      {"missing_trajectory", {"no_trajectory.yaml", "trajectory: required key is missing"}},
      {"short_initial_pose",
       {"short_pose.yaml", "initial_pose: expected a sequence of 3 numbers, got 2 items"}},
      {"scenario_too_large", {"too_large.yaml", "file is too large"}},
      {"csv_with_a_million_rows", {"million.yaml", "too many rows (the limit is 1000000)"}},
      {"csv_with_repeated_times",
       {"repeated.yaml", "repeated.csv:4: t: times must strictly increase"}},
      {"empty_csv",
       {"empty_csv.yaml",
        "empty.csv: empty file, expected a header naming the columns x and y (or x_m, y_m), "
        "and t unless trajectory.speed is given, e.g. \"t,x,y\""}},
      {"binary_csv", {"binary_csv.yaml", "binary.csv:3: binary data in a text file"}},
      {"csv_with_nan", {"nan_csv.yaml", "nan.csv:3: x: expected a finite number, got \"nan\""}},
      {"csv_with_one_row", {"one_row.yaml", "one_row.csv: needs at least two samples, got 1"}},
      {"csv_is_a_folder", {"folder_csv.yaml", "folder.csv: is a directory, expected a file"}},
      {"urdf_without_links",
       {"no_links.yaml", "no_links.urdf: URDF error: No link elements found"}},
      {"urdf_with_a_cycle", {"cycle.yaml", "cycle.urdf: URDF error: "}},
      {"urdf_with_a_flat_mesh",
       {"mesh.yaml", "link \"base_link\": visual mesh scale must be between 1e-6 and 1e3 in size"}},
      {"urdf_with_a_massless_wheel",
       {"massless_wheel.yaml", "link \"left_wheel\": mass must be positive, got 0"}},
      {"urdf_with_a_wheel_on_the_wrong_axis",
       {"wrong_axis.yaml",
        "joint \"left_wheel_joint\": a driven wheel must turn about the chassis y axis"}},
      {"empty_urdf", {"empty_urdf.yaml", "empty.urdf:1: XML error: Error document empty."}},
      {"missing_urdf", {"missing_model.yaml", "nowhere.urdf: no such file"}},
      {"scenario_is_a_folder", {"a_folder.yaml", "a_folder.yaml: is a directory, expected a file"}},
      {"scenario_is_a_fifo", {"fifo.yaml", "fifo.yaml: not a regular file"}},
      {"scenario_is_a_dangling_link", {"dangling.yaml", "dangling.yaml: no such file"}},
      {"yaml_tag_on_a_number",
       {"tag.yaml", "tag.yaml:4:20: controller.k_l: YAML tags are not allowed (got !!str)"}},
      {"yaml_tag_on_a_map",
       {"tag_on_a_map.yaml", "physics: YAML tags are not allowed (got !!map)"}},
      {"second_yaml_document",
       {"two_documents.yaml", "a second YAML document (after ---); a scenario is one document"}},
      {"content_after_the_end_marker",
       {"content_after_the_end.yaml",
        "content_after_the_end.yaml:5:1: a second YAML document (after ...)"}},
      {"yaml_that_made_load_all_loop", {"load_all_never_ends.yaml", "the scenario is empty"}},
      {"physics_dt_1e_minus_12",
       {"tiny_physics_dt.yaml",
        "physics.dt: the bullet run needs 10200000000000 physics steps (physics.settle_time and "
        "duration over physics.dt); the limit is 50000200"}},
      {"physics_dt_1e_minus_22_would_overflow_the_count",
       {"tinier_physics_dt.yaml", "the bullet run needs about 1.02e+23 physics steps"}},
      {"settle_time_1e9", {"long_settle.yaml", "the bullet run needs 240000002400 physics steps"}},
      {"duration_1e308",
       {"duration_1e308.yaml",
        "duration: needs more than can be counted controller steps; the limit is 1000000"}},
      {"render_beyond_a_million_metres",
       {"far_render.yaml", "render: the reference reaches 1.00e+16 m from the origin"}},
      {"render_1e100_metres_away",
       {"farther_render.yaml", "render: the reference reaches 1.00e+100 m from the origin"}},
      {"render_of_a_robot_that_starts_2e6_metres_away",
       {"far_start.yaml",
        "far_start.yaml:2:15: initial_pose: the robot starts 2000000 m from the origin; frames "
        "can show at most 1000000 m"}},
      {"null_list_item",
       {"null_segment.yaml",
        "null_segment.yaml:3:49: trajectory.segments[0]: is empty (null); give it a value"}},
      {"null_duration",
       {"null_duration.yaml",
        "null_duration.yaml:1:1: duration: is empty (null); give it a value (the key is "
        "required)"}},
      {"null_trajectory_key",
       {"null_velocity.yaml", "trajectory.velocity: is empty (null); give it a value"}},
      {"null_section", {"null_section.yaml", "physics: is empty (null); give it a value"}},
      {"video_at_5e_324_times_real_time",
       {"slow_video.yaml",
        "slow_video.yaml:4:9: render: the video would play 1e-322 frames a second (render.fps "
        "x render.speed); the least is one a minute"}},
      // 1000 s at 240 steps a second and the 0.2 s settle (48 steps), 10,000 iterations each,
      // against 30 iterations of the 50,000,200-step limit.
      {"ten_thousand_solver_iterations",
       {"many_iterations.yaml",
        "physics.solver_iterations: the bullet run needs 2400480000 solver iterations (240048 "
        "physics steps of 10000); the limit is 1500006000"}},
      {"urdf_with_a_mimic_joint", {"mimic.yaml", "<mimic> is not simulated"}},
      {"urdf_that_is_xacro",
       {"xacro.yaml", "the value \"${m}\" is xacro, not URDF: expand it first"}},
      {"urdf_link_with_two_parents",
       {"two_parents.yaml",
        "joint \"z_again\": its child link \"right_wheel\" already hangs from joint "
        "\"right_wheel_joint\"; a link has one parent"}},
      {"urdf_nested_50000_deep",
       {"deep_xml.yaml", "deep_xml.urdf:2: XML nested deeper than 64 elements"}},
      {"urdf_nest_behind_a_quoted_gt_in_the_declaration",
       {"nest_behind_the_declaration.yaml",
        "nest_behind_the_declaration.urdf:2: XML nested deeper than 64 elements"}},
      {"urdf_nest_of_names_0x7f",
       {"nest_of_0x7f.yaml", "nest_of_0x7f.urdf:2: XML nested deeper than 64 elements"}},
      {"urdf_nest_behind_a_character_reference",
       {"nest_behind_a_reference.yaml",
        "nest_behind_a_reference.urdf:2: XML nested deeper than 64 elements"}},
      {"urdf_byte_order_mark_inside",
       {"byte_order_mark.yaml",
        "byte_order_mark.urdf:24: U+FEFF past the start of the text (TinyXML misreads it)"}},
      {"scenario_not_utf8",
       {"not_utf8_value.yaml", "not_utf8_value.yaml:1: not UTF-8 text (byte 0xff)"}},
      {"scenario_not_utf8_found_by_fuzzing",
       {"not_utf8_later.yaml", "not_utf8_later.yaml:9: not UTF-8 text (byte 0xff)"}},
      {"yaml_nested_2000_deep",
       {"nested_2000_deep.yaml",
        "nested_2000_deep.yaml:4: YAML nested deeper than 499 levels, the most yaml-cpp reads"}},
      {"yaml_nested_500_deep",
       {"nested_500_deep.yaml",
        "nested_500_deep.yaml:4: YAML nested deeper than 499 levels, the most yaml-cpp reads"}},
      {"yaml_nested_499_deep_is_read",
       {"nested_499_deep.yaml", "nested_499_deep.yaml:4:1: a: unknown key"}},
      {"urdf_chain_of_12000_links", {"chain.yaml", "chain.urdf: more than 1000 links (12000)"}},
      {"urdf_mass_that_is_nan",
       {"nan_mass.yaml",
        "nan_mass.urdf:51: <mass> value: \"nan\" is not a list of finite numbers"}},
      {"initial_heading_of_1e16",
       {"huge_heading.yaml",
        "initial_pose: the heading (third number) must lie within +-1000 rad, got 1e+16"}},
      {"frames_of_16384_pixels_a_side",
       {"huge_pixels.yaml", "render: draws 16384 x 16384 pixels a frame"}},
  };
  std::vector<Hostile> cases;
  for (const auto& [label, file] : files) {
    for (Hostile& h : run_of(label, file.first, file.second)) cases.push_back(std::move(h));
  }
  // A regular file that says it is empty and refuses to be read (as root too).
  cases.push_back({"scenario_that_cannot_be_read",
                   {"run", "/proc/self/pagemap", "--out", "@out/r"},
                   "/proc/self/pagemap: cannot read: Invalid argument"});
  // Output folders that cannot be written.
  cases.push_back({"output_in_a_read_only_filesystem",
                   {"run", (test::source_dir() / "scenarios/line.yaml").string(), "--out",
                    "/proc/wmr_no_such_place/out"},
                   "cannot create the output directory"});
  cases.push_back(
      {"output_is_a_file",
       {"run", (test::source_dir() / "scenarios/line.yaml").string(), "--out", "@in/a_file"},
       "a_file: output path exists and is not a directory"});
  const std::string line = (test::source_dir() / "scenarios/line.yaml").string();
  const std::string huge(900'000, 'x');
  cases.push_back({"set_value_of_900_kb",
                   {"run", line, "--set", "controller.k_l=" + huge, "--out", "@out/r"},
                   "--set controller.k_l: expected a number, got \"" +
                       std::string(kShownValueLength, 'x') + "...\""});
  cases.push_back({"set_key_of_900_kb",
                   {"run", line, "--set", huge + "=1", "--out", "@out/r"},
                   "--set " + std::string(kShownValueLength, 'x') + "...: unknown key"});
  cases.push_back({"set_value_that_is_not_utf8",
                   {"run", line, "--set", "controller.type=pure\xff", "--out", "@out/r"},
                   "--set controller.type: the value is not UTF-8 text (byte 0xff)"});
  cases.push_back({"set_key_that_is_not_utf8",
                   {"run", line, "--set", "controller.\xc3=1", "--out", "@out/r"},
                   "--set controller.\\xc3: the key is not UTF-8 text (byte 0xc3)"});
  cases.push_back(
      {"set_value_nested_2000_deep",
       {"run", line, "--set", "controller.k_l=" + std::string(2000, '['), "--out", "@out/r"},
       "--set controller.k_l: the value is nested deeper than 499 levels"});
  cases.push_back(
      {"value_with_a_newline_and_an_escape",
       {"run", line, "--set", "controller.type=\"pure\\npursuit\\e[31m\"", "--out", "@out/r"},
       "got \"pure\\npursuit\\x1b[31m\""});
  cases.push_back({"sweep_value_longer_than_a_file_name",
                   {"sweep", line, "--param", "controller.k_l", "--values",
                    "-1." + std::string(300, '0'), "--out", "@out/s"},
                   "--values: run 1 (\"k_l = -1." + std::string(71, '0') +
                       "...\") is too long to name its folder (311 bytes; the limit is 228, "
                       "255 less room for its temporary names)"});
  // 240 bytes fit a file name, but not with the run's temporary `.partial` and a retry's
  // `.<pid>-<n>`: refused up front, not when the run is written.
  cases.push_back({"sweep_value_too_long_for_its_temporary_name",
                   {"sweep", line, "--param", "controller.k_l", "--values",
                    "-1." + std::string(229, '0'), "--out", "@out/s"},
                   "is too long to name its folder (240 bytes; the limit is 228, "
                   "255 less room for its temporary names)"});
  cases.push_back({"sweep_of_an_empty_value",
                   {"sweep", line, "--param", "controller.k_l", "--values", "", "--out", "@out/s"},
                   "--values of controller.k_l: value 1 is empty"});
  cases.push_back(
      {"sweep_with_an_empty_value_inside",
       {"sweep", line, "--param", "controller.k_l", "--values", "-1,,-2", "--out", "@out/s"},
       "--values of controller.k_l: value 2 is empty"});
  cases.push_back({"set_value_that_is_empty",
                   {"run", line, "--set", "controller.k_theta=", "--out", "@out/r"},
                   "--set controller.k_theta: the value is empty"});
  cases.push_back({"set_value_with_a_second_yaml_document",
                   {"run", line, "--set", "controller.k_theta=-1\n---\nx", "--out", "@out/r"},
                   "--set controller.k_theta: the value holds a control character: "
                   "\"-1\\n---\\nx\""});
  cases.push_back(
      {"sweep_value_with_a_newline",
       {"sweep", line, "--param", "controller.k_l", "--values", "-1\n,-2", "--out", "@out/s"},
       "--values of controller.k_l: value 1 (\"-1\\n\") holds a control character"});
  cases.push_back({"sweep_values_sharing_a_folder",
                   {"sweep", line, "--param", "robot.left_wheel_joint", "--values", "a b,a_b",
                    "--out", "@out/s"},
                   "--values of robot.left_wheel_joint: \"a b\" and \"a_b\" would look the same in "
                   "folder names"});
  cases.push_back(
      {"out_is_empty", {"run", line, "--out", ""}, "--out: the output folder is empty"});
  {
    // 16 levels of 250 characters: a path the system cannot hold once a sweep value is added.
    std::string deep = "@out/";
    for (int i = 0; i < 16; ++i) deep += std::string(250, 'd') + "/";
    cases.push_back({"output_path_too_long_for_a_sweep_folder",
                     {"sweep", line, "--param", "controller.k_l", "--values",
                      "-1." + std::string(200, '0'), "--plant", "kinematic", "--out", deep + "s"},
                     "the output path is too long for"});
  }
  cases.push_back({"output_is_a_symbolic_link",
                   {"run", line, "--out", "@in/link_to_a_folder"},
                   "link_to_a_folder: the output folder is a symbolic link"});
  cases.push_back({"sweep_output_under_a_file",
                   {"sweep", (test::source_dir() / "scenarios/line.yaml").string(), "--param",
                    "controller.k_l", "--values", "-1", "--out", "@in/a_file/s"},
                   "cannot create the output directory"});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(FortyAndMore, HostileInput, ::testing::ValuesIn(hostile_inputs()),
                         [](const ::testing::TestParamInfo<Hostile>& param_info) {
                           return std::string(param_info.param.label);
                         });

}  // namespace
}  // namespace wmr
