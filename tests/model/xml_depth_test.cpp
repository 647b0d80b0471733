#include "model/xml_depth.hpp"

#include <gtest/gtest.h>

#include <string>

namespace wmr {
namespace {

std::optional<std::size_t> deeper_than_two(const std::string& xml) {
  return line_nested_deeper_than(xml, 2);
}

TEST(XmlDepth, CountsOpenElementsOnly) {
  EXPECT_FALSE(deeper_than_two("<r><a/><a/><a></a><a x='1'/></r>"));
  EXPECT_FALSE(deeper_than_two("<r><a><b/></a><a>text</a></r>"));
  EXPECT_EQ(deeper_than_two("<r>\n<a>\n<b>\n</b></a></r>"), 3u);  // the line of <b>
}

// What nests nothing to TinyXML must not count: comments, CDATA, declarations, unknown
// nodes, and `<` in text that starts no name.
TEST(XmlDepth, SkipsCommentsCdataDeclarationsAndUnknownNodes) {
  EXPECT_FALSE(deeper_than_two("<?xml version=\"1.0\"?><r><!-- <a><b><c> --><a/></r>"));
  EXPECT_FALSE(deeper_than_two("<r><![CDATA[<a><b><c>]]><a/></r>"));
  EXPECT_FALSE(deeper_than_two("<!DOCTYPE r><r><!x><a>1 < 2</a></r>"));
}

// Inside a start tag, a quoted value holds `/>` and `>` as text: counting it as the tag's end
// would let a nest of such tags hide from the count while TinyXML recurses into it.
TEST(XmlDepth, ReadsQuotedAttributeValuesAsTinyXmlDoes) {
  EXPECT_EQ(deeper_than_two("<r><a x='/>'><b y=\">\"><c/></b></a></r>"), 1u);
  EXPECT_FALSE(deeper_than_two("<r><a x='/>'/><b y=\"a>b\"/></r>"));
}

// Malformed text errs toward counting more, never less.
TEST(XmlDepth, CountsUnclosedTagsAsOpen) {
  EXPECT_EQ(deeper_than_two("<r><a <b"), 1u);
  EXPECT_EQ(deeper_than_two("</x></x><r><a><b>"), 1u);
}

}  // namespace
}  // namespace wmr
