#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace wmr {

/// The line of the first element nested deeper than `max_depth` in `xml`, if there is one.
///
/// TinyXML 2.6 parses nested elements by recursion, so a deep enough nest overflows the
/// stack. This scan runs first, without recursion, so that a deep nest gets a message of its
/// own before TinyXML spends time on it. It follows TinyXML's own reading of the text (its
/// Identify, element, attribute, declaration and character-reference rules): elements start
/// at `<` and a name, end at `</` or `/>` outside quoted values; comments, CDATA, declarations
/// and other `<!`/`<?` nodes nest nothing. Where TinyXML would stop with an error the scan
/// reads on, so that it never sees less depth than TinyXML would. `xml` must be UTF-8 without
/// NUL bytes, U+FEFF, U+FFFE or U+FFFF (but for a leading byte-order mark), as the loader
/// checks first. The scan is not the only guard: the loader parses on a stack sized for the
/// deepest nest the text can hold, and holds TinyXML's own tree to the limit too.
std::optional<std::size_t> line_nested_deeper_than(std::string_view xml, std::size_t max_depth);

}  // namespace wmr
