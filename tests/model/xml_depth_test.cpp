#include "model/xml_depth.hpp"

#include <gtest/gtest.h>
#include <tinyxml.h>

#include <random>
#include <string>
#include <vector>

namespace wmr {
namespace {

std::optional<std::size_t> deeper_than_two(const std::string& xml) {
  return line_nested_deeper_than(xml, 2);
}

// An element is a level below its parent whether it has content or closes itself: TinyXML
// recurses into both.
TEST(XmlDepth, CountsEveryElementAtItsLevel) {
  EXPECT_FALSE(deeper_than_two("<r><a/><a/><a></a><a x='1'/></r>"));
  EXPECT_FALSE(deeper_than_two("<r><a>text</a><a/></r>"));
  EXPECT_EQ(deeper_than_two("<r>\n<a>\n<b>\n</b></a></r>"), 3u);  // the line of <b>
  EXPECT_EQ(deeper_than_two("<r>\n<a>\n\n<b/></a></r>"), 4u);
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

// TinyXML honours quotes in the version, encoding and standalone of `<?xml ...?>` (in any
// case): the declaration below ends at the `?>`, not at the `>` in its version, and the
// `<!--` there opens no comment. Read otherwise, the comment would hide the nest.
TEST(XmlDepth, ReadsTheXmlDeclarationAsTinyXmlDoes) {
  EXPECT_EQ(deeper_than_two("<?xml version=\"><!--\" ?>\n<r><a><b/></a></r>\n<!-- -->"), 2u);
  EXPECT_EQ(deeper_than_two("<?XmL Version='><!--' ?>\n<r><a><b/></a></r>\n<!-- -->"), 2u);
  // Another word's quote is no quote to TinyXML: this declaration ends at its first `>`.
  EXPECT_EQ(deeper_than_two("<?xml note=\"><r><a><b/></a></r>\"?>"), 1u);
}

// TinyXML takes every byte from 0x7f up for a letter, 0x7f itself included.
TEST(XmlDepth, TakesByte0x7fForALetter) {
  EXPECT_EQ(deeper_than_two("<r><\x7f><\x7f/></\x7f></r>"), 1u);
  EXPECT_EQ(deeper_than_two("<r><\xc3\xa9><b/></\xc3\xa9></r>"), 1u);
}

// TinyXML reads `&#x` (or `&#`) to the next `;`, whatever lies between, when the characters
// just before the `;` back to an `x` (or `#`) are hex (or decimal) digits; a `<!--` or a
// quote in between is part of that one character, in text and in quoted values alike.
TEST(XmlDepth, ReadsCharacterReferencesAsTinyXmlDoes) {
  EXPECT_EQ(deeper_than_two("<r>&#x<!--x1f;<a><b/></a></r><!-- -->"), 1u);
  EXPECT_EQ(deeper_than_two("<r>&#<!--#12;<a><b/></a></r><!-- -->"), 1u);
  EXPECT_EQ(deeper_than_two("<r x=\"&#x\"<!--x;\"><a><b/></a></r><!-- -->"), 1u);
}

// `<!-->` opens a comment that runs to the next `-->`; its own `-->` does not close it.
TEST(XmlDepth, AnEmptyLookingCommentRunsToTheNextEnd) {
  EXPECT_EQ(deeper_than_two("<r><!--><c x=\"--><a><b/></a></r>\"/>"), 1u);
}

// Malformed text errs toward counting more, never less.
TEST(XmlDepth, CountsUnclosedTagsAsOpen) {
  EXPECT_EQ(deeper_than_two("<r><a <b"), 1u);
  EXPECT_EQ(deeper_than_two("</x></x><r><a><b>"), 1u);
}

// The depth of TinyXML's tree: how deep it recursed, whether or not it then failed, since it
// keeps what it had parsed.
std::size_t tree_depth(const TiXmlNode& node) {
  std::size_t deepest = 0;
  for (const TiXmlNode* c = node.FirstChild(); c; c = c->NextSibling()) {
    deepest = std::max(deepest, tree_depth(*c));
  }
  return deepest + (node.ToElement() ? 1 : 0);
}

// Random text of the pieces that TinyXML's reading turns on, against TinyXML itself: the scan
// must never see less depth than TinyXML builds. The declaration and 0x7f cases above were
// found by an audit, the character references and `<!-->` by this comparison. U+FEFF, U+FFFE
// and U+FFFF are left out past the start: TinyXML reads them as white space in some places
// and not in others, and the loader refuses them.
TEST(XmlDepth, NeverSeesLessDepthThanTinyXml) {
  const std::vector<std::string> pieces = {"<a>",
                                           "</a>",
                                           "<b x='",
                                           "'",
                                           "\"",
                                           ">",
                                           "<!--",
                                           "-->",
                                           "<![CDATA[",
                                           "]]>",
                                           "<!",
                                           "<?xml ",
                                           "<?XmL",
                                           "version=",
                                           "encoding=",
                                           "standalone =",
                                           "&#x",
                                           "&#",
                                           ";",
                                           "x",
                                           "1",
                                           "f",
                                           " ",
                                           "/>",
                                           "/",
                                           "<",
                                           "\x7f",
                                           "<\x7f>",
                                           "</\x7f>",
                                           "=",
                                           "a",
                                           "\n",
                                           "<a",
                                           "</b>",
                                           "<b>",
                                           "<?",
                                           "?>",
                                           "&",
                                           "&lt;",
                                           "#",
                                           "<c y=\"",
                                           "<_>",
                                           "</_>",
                                           "\t",
                                           "z=",
                                           "<a/>",
                                           "\xc3\xa9",
                                           "<?xml version=\"",
                                           "encoding='",
                                           "\r",
                                           "<a\x7f",
                                           "&#x1;",
                                           "&#12;",
                                           "x=\"",
                                           "< a>",
                                           "<a >",
                                           "</a >",
                                           "<:>",
                                           "<a:b>",
                                           "</a:b>",
                                           "-",
                                           "]]",
                                           "![CDATA[",
                                           "encoding=\"ISO-8859-1\"",
                                           "<?xml version=\"1.0\"?>",
                                           "<!DOCTYPE ",
                                           "\v",
                                           "\f"};
  std::mt19937 random(20240611);
  std::size_t compared = 0;
  for (int i = 0; i < 40000; ++i) {
    std::string text = random() % 8 == 0 ? "\xef\xbb\xbf" : "";
    const std::size_t count = 1 + random() % 80;
    for (std::size_t k = 0; k < count; ++k) text += pieces[random() % pieces.size()];
    TiXmlDocument doc;
    doc.Parse(text.c_str());
    const std::size_t depth = tree_depth(doc);
    if (depth == 0) continue;
    ++compared;
    EXPECT_TRUE(line_nested_deeper_than(text, depth - 1))
        << "TinyXML nests " << depth << ": " << text;
  }
  EXPECT_GT(compared, 5000u);
}

}  // namespace
}  // namespace wmr
