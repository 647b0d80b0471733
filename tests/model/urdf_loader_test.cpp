#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <functional>
#include <optional>

#include "core/error.hpp"
#include "model/deep_stack.hpp"
#include "model/robot_description.hpp"
#include "model/urdf_parse.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

TEST(UrdfLoader, ShippedModelHasThePapersGeometry) {
  const RobotDescription robot =
      load_robot_description(test::source_dir() / "models/diff_drive.urdf");
  EXPECT_EQ(robot.links.front().name, "base_link");
  EXPECT_EQ(robot.links.size(), 5u);
  EXPECT_EQ(robot.joints.size(), 4u);
  EXPECT_DOUBLE_EQ(robot.drive.wheel_radius, 0.1);
  EXPECT_DOUBLE_EQ(robot.drive.track_width, 0.3);
  EXPECT_TRUE(robot.drive.axle_midpoint.isZero());
  EXPECT_NEAR(robot.total_mass(), 3.9 + 2 * 0.5 + 0.05 + 0.1, 1e-12);
  // Every joint's child comes right after the joints before it, parents first.
  for (std::size_t i = 1; i < robot.links.size(); ++i) {
    EXPECT_EQ(robot.joints[i - 1].child, robot.links[i].name);
    EXPECT_LT(robot.parent_of(i), i);
  }
  // The caster wheel touches the ground plane of the drive wheels: its bottom, 0.1 m below R.
  const std::size_t caster = *robot.link_index("caster_wheel");
  EXPECT_NEAR(robot.rest_pose(caster).translation().z() - robot.links[caster].collisions[0].radius,
              -0.1, 1e-12);
}

// A minimal valid robot, with holes to break one thing at a time.
std::string robot_text(const std::string& left_joint_extra = "",
                       const std::string& wheel_mass = "0.5",
                       const std::string& wheel_collision = "<sphere radius=\"0.1\"/>",
                       const std::string& left_axis = "0 1 0",
                       const std::string& right_name = "right_wheel_joint") {
  auto wheel = [&](const std::string& name, const std::string& joint, const std::string& y,
                   const std::string& axis) {
    return "  <link name=\"" + name +
           "\">\n"
           "    <inertial><mass value=\"" +
           wheel_mass +
           "\"/>"
           "<inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" "
           "izz=\"0.001\"/></inertial>\n"
           "    <collision><geometry>" +
           wheel_collision +
           "</geometry></collision>\n"
           "  </link>\n"
           "  <joint name=\"" +
           joint +
           "\" type=\"continuous\">\n"
           "    <parent link=\"base_link\"/><child link=\"" +
           name +
           "\"/>\n"
           "    <origin xyz=\"0 " +
           y + " 0\"/><axis xyz=\"" + axis +
           "\"/>\n"
           "    <limit effort=\"1\" velocity=\"30\"/>" +
           (name == "left_wheel" ? left_joint_extra : "") +
           "\n"
           "  </joint>\n";
  };
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"r\">\n"
         "  <link name=\"base_link\">\n"
         "    <inertial><mass value=\"4\"/>"
         "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.06\" iyz=\"0\" "
         "izz=\"0.07\"/></inertial>\n"
         "  </link>\n" +
         wheel("left_wheel", "left_wheel_joint", "0.15", left_axis) +
         wheel("right_wheel", right_name, "-0.15", "0 1 0") + "</robot>\n";
}

std::string urdf_error(const std::string& text, const UrdfOptions& options = {}) {
  try {
    parse_robot_description(text, "m.urdf", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfLoader, MinimalRobotIsValid) {
  const RobotDescription robot = parse_robot_description(robot_text(), "m.urdf");
  EXPECT_DOUBLE_EQ(robot.drive.track_width, 0.3);
}

TEST(UrdfLoader, BadModelsNameTheFileLineAndElement) {
  EXPECT_EQ(urdf_error("<robot name=\"r\"><link name=\"a\"></robot>"),
            "m.urdf:1: XML error: Error reading end tag.");
  EXPECT_EQ(urdf_error("<robt/>"), "m.urdf: expected a <robot> element at the top");
  EXPECT_EQ(urdf_error("<robot name=\"r\"/>"),
            "m.urdf: URDF error: No link elements found in urdf file");
  EXPECT_EQ(urdf_error(robot_text("", "0")),
            "m.urdf:6: link \"left_wheel\": mass must be positive, got 0");
  EXPECT_EQ(urdf_error(robot_text("", "-1")),
            "m.urdf:6: link \"left_wheel\": mass must be positive, got -1");
  EXPECT_EQ(urdf_error(robot_text("", "0.5", "<sphere radius=\"0\"/>")),
            "m.urdf:6: link \"left_wheel\": collision sphere radius must be positive");
  // A collision mesh is not used (the robot's notes say so), which leaves this wheel none.
  EXPECT_EQ(urdf_error(robot_text("", "0.5", "<mesh filename=\"wheel.stl\"/>")),
            "m.urdf:6: link \"left_wheel\": a driven wheel needs a collision shape");
  EXPECT_EQ(urdf_error(robot_text("", "0.5", "<box size=\"0.1 0.1 0.1\"/>")),
            "m.urdf:6: link \"left_wheel\": a driven wheel's collision shape must be a sphere or "
            "a cylinder");
  EXPECT_EQ(urdf_error(robot_text("", "0.5", "<sphere radius=\"0.1\"/>", "1 0 0")),
            "m.urdf:10: joint \"left_wheel_joint\": a driven wheel must turn about the chassis y "
            "axis");
  UrdfOptions named;
  named.drive = {"left_wheel_joint", "right_wheel_joint"};
  EXPECT_EQ(
      urdf_error(robot_text("", "0.5", "<sphere radius=\"0.1\"/>", "0 1 0", "wheel_2"), named),
      "m.urdf: no right wheel joint \"right_wheel_joint\" (name it with "
      "robot.right_wheel_joint)");
  named.drive.right = std::nullopt;
  EXPECT_EQ(urdf_error(robot_text(), named),
            "m.urdf: robot.right_wheel_joint is not given: name both drive wheels, or neither "
            "to have them found by their place");
  EXPECT_EQ(urdf_error(robot_text("<dynamics damping=\"-1\"/>")),
            "m.urdf:10: joint \"left_wheel_joint\": limits and dynamics must not be negative");
}

// What the plants do not simulate is refused, not ignored: a joint that mimics another, a
// revolute joint's limits, and xacro that was never expanded. Each loaded in silence once.
TEST(UrdfLoader, RefusesWhatThePlantsDoNotSimulate) {
  EXPECT_EQ(urdf_error(robot_text("<mimic joint=\"right_wheel_joint\"/>")),
            "m.urdf:10: joint \"left_wheel_joint\": <mimic> is not simulated: the joint would "
            "move on its own instead of following \"right_wheel_joint\"; remove it, or fix the "
            "joint");
  std::string revolute = robot_text();
  revolute.replace(revolute.find("type=\"continuous\""), 17, "type=\"revolute\"");
  const std::size_t limit = revolute.find("<limit effort=\"1\"");
  EXPECT_EQ(urdf_error(std::string(revolute).insert(limit + 7, "lower=\"-3.14\" upper=\"3.14\" ")),
            "m.urdf:10: joint \"left_wheel_joint\": a revolute joint stops at its limits (-3.14 "
            "to 3.14 rad), which the plants do not simulate; make it continuous, or fixed");
  // Limits a million radians apart are no limits: it loads as a continuous joint would.
  EXPECT_EQ(urdf_error(std::string(revolute).insert(limit + 7, "lower=\"-1e6\" upper=\"1e6\" ")),
            "(no error)");
  // Xacro: its elements and substitutions; a namespace declaration alone is no xacro.
  std::string xacro = robot_text();
  xacro.replace(xacro.find("<robot name=\"r\">"), 15,
                "<robot name=\"r\" xmlns:xacro=\"http://ros.org/wiki/xacro\">");
  EXPECT_EQ(urdf_error(xacro), "(no error)");
  EXPECT_EQ(urdf_error(std::string(xacro).replace(
                xacro.find("</robot>"), 8, "<xacro:property name=\"r\" value=\"1\"/></robot>")),
            "m.urdf:" + std::to_string(std::count(xacro.begin(), xacro.end(), '\n')) +
                ": <xacro:property> is xacro, not URDF: expand it first (xacro robot.urdf.xacro > "
                "robot.urdf)");
  EXPECT_EQ(urdf_error(robot_text("", "${wheel_mass}")),
            "m.urdf:7: the value \"${wheel_mass}\" is xacro, not URDF: expand it first (xacro "
            "robot.urdf.xacro > robot.urdf)");
}

// urdfdom keeps one parent of a link that two joints name as their child; Bullet then built a
// robot the file does not describe, and MuJoCo refused the repeated body.
TEST(UrdfLoader, RefusesALinkWithTwoParents) {
  std::string two = robot_text();
  two.replace(two.find("</robot>"), 8,
              "  <joint name=\"second\" type=\"fixed\"><parent link=\"right_wheel\"/>"
              "<child link=\"left_wheel\"/></joint>\n</robot>");
  EXPECT_EQ(urdf_error(two),
            "m.urdf:" + std::to_string(std::count(two.begin(), two.end(), '\n') - 1) +
                ": joint \"second\": its child link \"left_wheel\" already hangs from joint "
                "\"left_wheel_joint\"; a link has one parent");
}

// Found by fuzz_urdf: TinyXML reads past the end of a text that ends inside a UTF-8
// sequence. Such text is refused before TinyXML sees it.
TEST(UrdfLoader, RefusesTextThatIsNotUtf8) {
  // The bad byte sits on the line after the robot's last one.
  const std::string robot = robot_text();
  const auto last_line = std::count(robot.begin(), robot.end(), '\n') + 1;
  EXPECT_EQ(urdf_error(robot + "<!-- each\xe0"
                               "0"),
            "m.urdf:" + std::to_string(last_line) + ": not UTF-8 text (byte 0xe0)");
  EXPECT_EQ(urdf_error("<robot name=\"r\xff\"/>"), "m.urdf:1: not UTF-8 text (byte 0xff)");
  constexpr char kWithNul[] = "<robot name=\"r\"/>\0<x/>";
  EXPECT_EQ(urdf_error(std::string(kWithNul, sizeof kWithNul - 1)),
            "m.urdf: binary data (a NUL byte), not a URDF");
  // Well-formed UTF-8 passes on to the XML parser.
  EXPECT_EQ(urdf_error("<robot name=\"r\xc3\xb6\"/>"),
            "m.urdf: URDF error: No link elements found in urdf file");
}

TEST(UrdfLoader, RejectsCyclesAndUnreadableFiles) {
  // A joint whose child is the root makes a loop; urdfdom finds no root and says so.
  std::string cyclic = robot_text();
  cyclic.replace(cyclic.find("</robot>"), 8,
                 "  <joint name=\"loop\" type=\"fixed\"><parent link=\"left_wheel\"/>"
                 "<child link=\"base_link\"/></joint>\n</robot>");
  EXPECT_NE(urdf_error(cyclic).find("m.urdf: URDF error: "), std::string::npos)
      << urdf_error(cyclic);
  test::TempDir dir;
  EXPECT_THROW(load_robot_description(dir / "missing.urdf"), InputError);
  EXPECT_THROW(load_robot_description(dir.path()), InputError);
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// A chain of `links` links, base_link first, each hanging from the one before by a fixed
// joint, with real masses: valid until its depth or size says otherwise.
std::string chain_urdf(std::size_t links) {
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
      "iyz=\"0\" izz=\"0.01\"/></inertial>";
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (std::size_t i = 0; i < links; ++i) {
    urdf += "<link name=\"" + (i ? "l" + std::to_string(i) : std::string("base_link")) + "\">" +
            inertial + "</link>\n";
  }
  for (std::size_t i = 1; i < links; ++i) {
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"" +
            (i > 1 ? "l" + std::to_string(i - 1) : std::string("base_link")) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
  }
  return urdf + "</robot>\n";
}

std::string load_error(const std::string& urdf) {
  try {
    parse_robot_description(urdf, "deep.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The reproducer, 12,000 links (2.6 MB), overflowed the stack in the loader's
// recursion; 50,000 nested elements overflowed TinyXML's. Both are refused up front now.
TEST(UrdfLimits, RefusesAChainOfTwelveThousandLinks) {
  EXPECT_EQ(load_error(chain_urdf(12000)), "deep.urdf: more than 1000 links (12000)");
}

TEST(UrdfLimits, RefusesATreeDeeperThanTheLimitBeforeRecursing) {
  EXPECT_EQ(load_error(chain_urdf(kMaxUrdfTreeDepth + 1)),
            "deep.urdf:93: link \"l90\": the tree of links is deeper than 90 levels");
  // At the limit the loader goes on, to the next problem: this chain has no wheels.
  EXPECT_EQ(load_error(chain_urdf(kMaxUrdfTreeDepth)).find("deep.urdf: found 0 of the two drive"),
            0u);
}

TEST(UrdfLimits, RefusesXmlNestedDeeperThanTheLimit) {
  const auto nest = [](std::size_t depth) {
    std::string xml = "<robot name=\"r\">\n";  // robot itself is level 1
    for (std::size_t i = 1; i < depth; ++i) xml += "<a>";
    for (std::size_t i = 1; i < depth; ++i) xml += "</a>";
    return xml + "\n</robot>\n";
  };
  EXPECT_EQ(load_error(nest(50000)), "deep.urdf:2: XML nested deeper than 64 elements");
  EXPECT_EQ(load_error(nest(kMaxXmlDepth + 1)), "deep.urdf:2: XML nested deeper than 64 elements");
  EXPECT_EQ(load_error(nest(kMaxXmlDepth)).find("deep.urdf: URDF error"), 0u);
}

// Nests that the scan before this fix missed, each of 50,000 levels, which overflowed the
// stack in TinyXML (a crash, exit 139). `<a>` is the plain nest, `open` and `close` its tags.
std::string hidden_nest(const std::string& before, const std::string& open,
                        const std::string& close, const std::string& after) {
  std::string xml = before;
  for (int i = 0; i < 50000; ++i) xml += open;
  for (int i = 0; i < 50000; ++i) xml += close;
  return xml + after;
}

TEST(UrdfLimits, RefusesNestsThatHidFromTheScan) {
  const std::string message = "deep.urdf:2: XML nested deeper than 64 elements";
  // The audit's two: a quoted `>` in the declaration, then a comment that hid the nest from
  // a scan that ended the declaration there; and 0x7f, a letter to TinyXML.
  EXPECT_EQ(load_error(hidden_nest("<?xml version=\"><!--\" ?>\n<robot name=\"r\">", "<a>", "</a>",
                                   "</robot>\n<!-- -->\n")),
            message);
  EXPECT_EQ(load_error(hidden_nest("<?xml version=\"1.0\"?>\n<robot name=\"r\">", "<\x7f>",
                                   "</\x7f>", "</robot>\n")),
            message);
  // A character reference that swallows the `<!--` a scan would take for a comment.
  EXPECT_EQ(load_error(hidden_nest("<?xml version=\"1.0\"?>\n<robot name=\"r\">&#x<!--x;", "<a>",
                                   "</a>", "</robot>\n<!-- -->\n")),
            message);
  // `<!-->`, a comment to TinyXML until the `-->` in the quoted value after it.
  EXPECT_EQ(load_error(hidden_nest("<?xml version=\"1.0\"?>\n<robot name=\"r\"><!--><c x=\"-->",
                                   "<a>", "</a>", "</robot>\n\"/>\n")),
            message);
}

TEST(UrdfLimits, RefusesAByteOrderMarkPastTheStart) {
  const std::string shipped = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  EXPECT_NO_THROW(parse_robot_description("\xef\xbb\xbf" + shipped, "bom.urdf"));
  const std::size_t robot = shipped.find("<robot");
  for (const auto& [bytes, character] :
       {std::pair{"\xef\xbb\xbf", "U+FEFF"}, std::pair{"\xef\xbf\xbe", "U+FFFE"},
        std::pair{"\xef\xbf\xbf", "U+FFFF"}}) {
    std::string text = shipped;
    text.insert(robot + 6, bytes);
    const std::string line =
        std::to_string(1 + std::count(shipped.begin(), shipped.begin() + robot, '\n'));
    EXPECT_EQ(load_error(text), "deep.urdf:" + line + ": " + character +
                                    " past the start of the text (TinyXML misreads it)");
  }
}

std::string plain_nest(std::size_t depth) {
  std::string xml = "<robot name=\"r\">\n";  // robot itself is level 1
  for (std::size_t i = 1; i < depth; ++i) xml += "<a>";
  for (std::size_t i = 1; i < depth; ++i) xml += "</a>";
  return xml + "\n</robot>\n";
}

// Below the scan, TinyXML's own tree is held to the limit, with the scan's message.
TEST(UrdfLimits, HoldsTinyXmlsTreeToTheLimitWithoutTheScan) {
  const auto error_without_the_scan = [](const std::string& urdf) {
    try {
      parse_urdf_on_deep_stack(urdf, "deep.urdf", {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_without_the_scan(plain_nest(kMaxXmlDepth + 1)),
            "deep.urdf:2: XML nested deeper than 64 elements");
  EXPECT_EQ(error_without_the_scan(plain_nest(kMaxXmlDepth)).find("deep.urdf: URDF error"), 0u);
  EXPECT_EQ(error_without_the_scan("<r/><robot>\n<a>\n<b/>\n</a></robot>").find("deep.urdf"), 0u);
}

// The stack that `work` touched [bytes], run on a fresh mapping of its own: the kernel backs a
// page of it only once it is touched, so the resident pages are the high-water mark.
std::size_t stack_touched(const std::function<void()>& work) {
  constexpr std::size_t kReserve = std::size_t{512} << 20;
  void* stack = ::mmap(nullptr, kReserve, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (stack == MAP_FAILED) throw std::runtime_error("no room to measure a stack");
  ::madvise(stack, kReserve, MADV_NOHUGEPAGE);  // one touch must not back 2 MB
  pthread_attr_t attributes;
  ::pthread_attr_init(&attributes);
  ::pthread_attr_setstack(&attributes, stack, kReserve);
  pthread_t thread;
  auto run = [](void* w) -> void* {
    (*static_cast<const std::function<void()>*>(w))();
    return nullptr;
  };
  ::pthread_create(&thread, &attributes, run, const_cast<std::function<void()>*>(&work));
  ::pthread_join(thread, nullptr);
  ::pthread_attr_destroy(&attributes);
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> resident(kReserve / page);
  ::mincore(stack, kReserve, resident.data());
  ::munmap(stack, kReserve);
  return page * static_cast<std::size_t>(std::count_if(resident.begin(), resident.end(),
                                                       [](unsigned char r) { return r & 1; }));
}

// The stack of a parse of a `depth`-level nest on this thread, refused as too deep after
// TinyXML has recursed through all of it.
std::size_t nest_parse_stack(std::size_t depth) {
  const std::string nest = plain_nest(depth);
  return stack_touched(
      [&] { EXPECT_THROW(parse_urdf_on_this_thread(nest, "deep.urdf", {}), InputError); });
}

// The budget of the deep stack against what this build measures: the cost of a level, from
// two depths (which cancels what the parse needs besides), and the rest of a whole parse of
// the shipped model, urdfdom's included.
TEST(UrdfParseStack, TheBudgetIsThreeTimesWhatThisBuildMeasures) {
  const std::size_t shallow = 1000, deep = 4000;
  const std::size_t shallow_stack = nest_parse_stack(shallow);
  const std::size_t deep_stack = nest_parse_stack(deep);
  const double per_level =
      static_cast<double>(deep_stack - shallow_stack) / static_cast<double>(deep - shallow);
  RecordProperty("stack_per_level", std::to_string(per_level));
  EXPECT_GT(per_level, 50.0);  // the measurement sees TinyXML's recursion at all
  EXPECT_LE(3 * per_level, static_cast<double>(kUrdfStackPerLevel)) << per_level << " B a level";
  const std::string shipped = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  const std::size_t model_stack =
      stack_touched([&] { parse_urdf_on_this_thread(shipped, "shipped.urdf", {}); });
  RecordProperty("stack_of_the_shipped_model", std::to_string(model_stack));
  EXPECT_LE(3 * model_stack, kUrdfStackBase) << model_stack << " B for the shipped model";
  // The deepest tree of links the loader takes, through urdfdom and the loader's recursion.
  const std::string deepest = chain_urdf(kMaxUrdfTreeDepth);
  const std::size_t tree_stack = stack_touched(
      [&] { EXPECT_THROW(parse_urdf_on_this_thread(deepest, "chain.urdf", {}), InputError); });
  RecordProperty("stack_of_the_deepest_tree", std::to_string(tree_stack));
  EXPECT_LE(3 * tree_stack, kUrdfStackBase) << tree_stack << " B for the deepest tree";
  const double nest_rest =
      static_cast<double>(shallow_stack) - static_cast<double>(shallow) * per_level;
  EXPECT_LE(3 * nest_rest, static_cast<double>(kUrdfStackBase));
}

// The text bounds its own nesting: a level begins at a `<` of its own and takes three bytes.
TEST(UrdfParseStack, BoundsTheLevelsByTheText) {
  EXPECT_EQ(urdf_parse_stack_bytes(""), kUrdfStackBase);
  EXPECT_EQ(urdf_parse_stack_bytes("<a><b>"), kUrdfStackBase + 2 * kUrdfStackPerLevel);
  EXPECT_EQ(urdf_parse_stack_bytes("<<<<<<<<<"), kUrdfStackBase + 4 * kUrdfStackPerLevel);
  EXPECT_EQ(urdf_parse_stack_bytes(std::string(3000, '<')),
            kUrdfStackBase + 1001 * kUrdfStackPerLevel);
}

// Recursion that needs `levels` * 4 KiB of stack; the sum keeps each frame's array alive.
__attribute__((noinline)) std::size_t recurse(std::size_t levels) {
  volatile char frame[4096];
  frame[0] = 1;
  frame[4095] = 1;
  if (levels == 0) return 1;
  return recurse(levels - 1) + static_cast<std::size_t>(frame[0] * frame[4095]);
}

TEST(DeepStack, RunsWorkOnAStackOfTheSizeAsked) {
  constexpr std::size_t kAsked = std::size_t{64} << 20;
  std::size_t size = 0;
  std::size_t sum = 0;
  run_with_stack(kAsked, [&] {
    pthread_attr_t attributes;
    ::pthread_getattr_np(::pthread_self(), &attributes);
    void* address = nullptr;
    ::pthread_attr_getstack(&attributes, &address, &size);
    ::pthread_attr_destroy(&attributes);
    sum = recurse(4096);  // 16 MiB, twice a main thread's default
  });
  EXPECT_GE(size, kAsked);
  EXPECT_EQ(sum, 4097u);
}

// Runs `body` on a thread whose stack size is set here, and waits for it.
void on_thread_with_stack(std::size_t stack_bytes, const std::function<void()>& body) {
  pthread_attr_t attributes;
  ::pthread_attr_init(&attributes);
  ASSERT_EQ(::pthread_attr_setstacksize(&attributes, stack_bytes), 0);
  auto run = [](void* work) -> void* {
    (*static_cast<const std::function<void()>*>(work))();
    return nullptr;
  };
  pthread_t thread;
  ASSERT_EQ(::pthread_create(&thread, &attributes, run, const_cast<std::function<void()>*>(&body)),
            0);
  ::pthread_join(thread, nullptr);
  ::pthread_attr_destroy(&attributes);
}

// Which thread run_with_stack ran `stack_bytes` of work on.
pthread_t thread_that_runs(std::size_t stack_bytes) {
  pthread_t ran{};
  run_with_stack(stack_bytes, [&] { ran = ::pthread_self(); });
  return ran;
}

// On a thread of a stack size set here, the room reported is that stack less what glibc keeps
// at its top (its descriptor and TLS) and the frames above. Work that leaves 256 KiB of that
// room runs right there; work that would leave less, or asks for more than 64 MiB, runs on a
// thread of its own.
TEST(DeepStack, RunsOnTheCallingThreadOnlyWhenItsStackHasRoom) {
  constexpr std::size_t kKiB = 1024;
  constexpr std::size_t kStack = std::size_t{32} << 20;
  std::optional<std::size_t> room;
  bool fits = false, too_close = true, whole = true;
  on_thread_with_stack(kStack, [&] {
    const pthread_t here = ::pthread_self();
    room = stack_room();
    if (!room) return;
    fits = ::pthread_equal(thread_that_runs(*room - 512 * kKiB), here);
    too_close = ::pthread_equal(thread_that_runs(*room - 128 * kKiB), here);
    whole = ::pthread_equal(thread_that_runs(kStack), here);
  });
  ASSERT_TRUE(room.has_value());
  EXPECT_LE(*room, kStack);
  EXPECT_GE(*room, kStack - 128 * kKiB);
  EXPECT_TRUE(fits) << "room less 512 KiB runs here";
  EXPECT_FALSE(too_close) << "room less 128 KiB leaves less than the 256 KiB margin";
  EXPECT_FALSE(whole) << "the whole stack cannot fit again";
  // A stack with the room for it, but past 64 MiB.
  bool too_large = true;
  on_thread_with_stack(std::size_t{96} << 20, [&] {
    too_large = ::pthread_equal(thread_that_runs((std::size_t{64} << 20) + 1), ::pthread_self());
  });
  EXPECT_FALSE(too_large) << "past 64 MiB, never on the caller's stack";
}

// The shipped model's parse runs on a main thread of the usual 8 MiB (gtest's thread here),
// with the margin to spare.
TEST(DeepStack, TheShippedModelFitsAnEightMebibyteMainThread) {
  rlimit limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_STACK, &limit), 0);
  if (limit.rlim_cur < (std::size_t{8} << 20)) GTEST_SKIP() << "a main stack under 8 MiB";
  const std::string shipped = test::read_file(test::source_dir() / "models/diff_drive.urdf");
  const std::size_t needed = urdf_parse_stack_bytes(shipped) + (std::size_t{256} << 10);
  EXPECT_LT(needed, stack_room().value_or(0));
}

// On either path, what the work throws comes back whole.
TEST(DeepStack, RethrowsWhatTheWorkThrows) {
  const std::size_t on_caller = std::size_t{1} << 20;
  const std::size_t own_thread = (std::size_t{64} << 20) + 1;
  for (const std::size_t bytes : {on_caller, own_thread}) {
    try {
      run_with_stack(bytes, [] { throw InputError("x.urdf:3: bad"); });
      ADD_FAILURE() << "nothing thrown";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "x.urdf:3: bad");
    }
    EXPECT_THROW(run_with_stack(bytes, [] { throw std::logic_error("kept"); }), std::logic_error);
  }
}

// A stack beyond any address space is refused as such, before any work.
TEST(DeepStack, SaysSoWhenTheStackCannotBeHad) {
  bool ran = false;
  EXPECT_THROW(run_with_stack(std::size_t{1} << 62, [&] { ran = true; }), StackUnavailable);
  EXPECT_FALSE(ran);
}

// The safety net itself: a nest that the scan is not asked about (as it would be if it missed
// one) is parsed on a stack of its own, so that the caller's stack, here 256 KiB where 6,000
// levels take over 1.3 MB, is never at risk. Without the net this test overflows that stack.
TEST(DeepStack, ANestTheScanMissesIsRefusedNotACrash) {
  const std::string nest = plain_nest(6000);
  std::string error;
  on_thread_with_stack(256 << 10, [&] {
    try {
      parse_urdf_on_deep_stack(nest, "deep.urdf", {});
    } catch (const InputError& e) {
      error = e.what();
    }
  });
  EXPECT_EQ(error, "deep.urdf:2: XML nested deeper than 64 elements");
}

}  // namespace
}  // namespace wmr
