#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace wmr {

/// The line of the first element nested deeper than `max_depth` in `xml`, if there is one.
///
/// TinyXML 2.6 parses nested elements by recursion, so a deep enough nest overflows the
/// stack. This scan runs first, without recursion, and follows TinyXML's own reading of the
/// text: elements start at `<` and a name, end at `</` or `/>` outside quoted attribute
/// values; comments, CDATA, declarations and other `<!`/`<?` nodes nest nothing. Where the
/// text is malformed it keeps counting, so that it never sees less depth than TinyXML would.
std::optional<std::size_t> line_nested_deeper_than(std::string_view xml, std::size_t max_depth);

}  // namespace wmr
