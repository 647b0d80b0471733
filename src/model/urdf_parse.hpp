#pragma once

// The layers of parse_robot_description, for the loader and its tests.

#include <cstddef>
#include <string>
#include <string_view>

#include "model/robot_description.hpp"

namespace wmr {

/// Stack for each level of XML nesting the text can hold [bytes]. TinyXML 2.6 recurses once
/// per level, in TiXmlElement::Parse and ReadValue and again in the destructor, and a level
/// was measured at 224 bytes in the dev and asan builds (both use Debian's libtinyxml); the
/// budget is over four times that, and the UrdfParseStack tests hold it to at least three
/// times what the build they run in measures.
inline constexpr std::size_t kUrdfStackPerLevel = 1024;

/// Stack for everything in the parse but the nesting [bytes]: urdfdom, Eigen and the loader's
/// checks, measured at 12 KiB for the shipped model and 128 KiB for the deepest tree of links
/// the loader takes (dev build); the UrdfParseStack tests hold it to at least three times what
/// the build they run in measures. Half a main thread's default stack, so that a model of a
/// few thousand elements is parsed on the main thread itself (run_with_stack).
inline constexpr std::size_t kUrdfStackBase = std::size_t{4} << 20;

/// The stack a parse of `urdf_text` may need, whatever any scan of it says: each level of
/// nesting begins at a `<` of its own and holds at least three bytes (`<a>`) before the next
/// begins, so the text holds at most min(its `<`, its size / 3 + 1) levels.
std::size_t urdf_parse_stack_bytes(std::string_view urdf_text);

/// What parse_robot_description does once the text has passed its checks (UTF-8, no NUL or
/// byte-order mark past the start, the nesting scan), on the calling thread, which needs
/// urdf_parse_stack_bytes(urdf_text) of stack: TinyXML's parse, its tree held to kMaxXmlDepth,
/// then urdfdom's and the loader's checks.
RobotDescription parse_urdf_on_this_thread(const std::string& urdf_text,
                                           const std::string& display_name,
                                           const UrdfOptions& options);

/// parse_urdf_on_this_thread where urdf_parse_stack_bytes(urdf_text) of stack are sure to be
/// there (run_with_stack: the calling thread when its stack has the room, else a thread of its
/// own). The safety net under the nesting scan: a nest that the scan misses is refused once
/// TinyXML has parsed it, and cannot overflow the caller's stack.
RobotDescription parse_urdf_on_deep_stack(const std::string& urdf_text,
                                          const std::string& display_name,
                                          const UrdfOptions& options);

}  // namespace wmr
