#include "core/text.hpp"

#include <gtest/gtest.h>

#include "core/utf8.hpp"

namespace wmr {
namespace {

TEST(Shown, EscapesControlCharactersAndBadBytes) {
  EXPECT_EQ(shown("a\nb\rc\td\x1b[31m"), "a\\nb\\rc\\td\\x1b[31m");
  EXPECT_EQ(shown(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(shown("caf\xc3\xa9 \xff\xc3"), "caf\xc3\xa9 \\xff\\xc3");  // é kept, bad bytes escaped
  EXPECT_EQ(shown("\x7f"), "\\x7f");
}

TEST(Shown, CutsAfterTheLimitInCharactersNotBytes) {
  EXPECT_EQ(shown(std::string(80, 'x')), std::string(80, 'x'));
  EXPECT_EQ(shown(std::string(81, 'x')), std::string(80, 'x') + "...");
  EXPECT_EQ(shown("\xc3\xa9\xc3\xa9\xc3\xa9", 2), "\xc3\xa9\xc3\xa9...");
}

// C1 controls and the bidirectional overrides once reached the terminal raw: U+009B begins an
// escape sequence in some terminals, U+0085 ends a line in others, U+202E shows text reversed.
TEST(Shown, EscapesC1ControlsAndBidirectionalOverrides) {
  EXPECT_EQ(shown("x\xc2\x9b"
                  "31my\xc2\x85z"),
            "x\\u009b31my\\u0085z");
  EXPECT_EQ(shown("a\xe2\x80\xae"
                  "b\xe2\x81\xa6"
                  "c"),
            "a\\u202eb\\u2066c");
  EXPECT_EQ(shown("\xc2\xa0\xe2\x80\x8f"), "\xc2\xa0\xe2\x80\x8f");  // no-break space, RLM kept
  EXPECT_TRUE(has_control_character("x\xc2\x9by"));
  EXPECT_TRUE(has_control_character("x\xe2\x80\xaey"));
  EXPECT_TRUE(has_control_character("\x7f"));
  EXPECT_FALSE(has_control_character("caf\xc3\xa9 \xf0\x9f\x99\x82"));
}

// A path of four-byte characters once filled a whole message, key and reason cut away.
TEST(Shown, CutsAfterTwiceTheLimitInBytesToo) {
  std::string emoji;
  for (int i = 0; i < 100; ++i) emoji += "\xf0\x9f\x99\x82";
  EXPECT_EQ(shown(emoji, 80), emoji.substr(0, 160) + "...");
}

TEST(OneLine, IsOneBoundedLineOfValidUtf8) {
  std::string message = "file.yaml: ";
  for (int i = 0; i < 1000; ++i) message += "\xc3\xa9\n";
  const std::string line = one_line(message);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_LE(line.size(), kMaxMessageLength);
  EXPECT_EQ(line.substr(line.size() - 3), "...");
  EXPECT_FALSE(first_invalid_utf8(line));
  EXPECT_EQ(one_line("short: fine"), "short: fine");
}

TEST(ValidUtf8, ReplacesEachBadByteWithTheReplacementCharacter) {
  EXPECT_EQ(valid_utf8("ok \xc3\xa9"), "ok \xc3\xa9");
  EXPECT_EQ(valid_utf8("a\xff"
                       "b\xc3"),
            "a\xef\xbf\xbd"
            "b\xef\xbf\xbd");
  EXPECT_EQ(valid_utf8(std::string("\n\0", 2)), std::string("\n\0", 2));
}

// The code points valid_utf8 reads: one, two, three and four bytes decoded (a, e acute, theta,
// an arrow, an emoji), each bad byte one replacement, an overlong '/' two.
TEST(CodePoints, DecodeEverySequenceAndReplaceEachBadByte) {
  EXPECT_EQ(code_points("a\xc3\xa9\xce\xb8\xe2\x86\x92\xf0\x9f\x98\x80"),
            (std::vector<char32_t>{U'a', 0xe9, 0x3b8, 0x2192, 0x1f600}));
  EXPECT_EQ(code_points("\xff\xc3", U'?'), (std::vector<char32_t>{U'?', U'?'}));
  EXPECT_EQ(code_points("\xc0\xaf"), (std::vector<char32_t>{0xfffd, 0xfffd}));
}

}  // namespace
}  // namespace wmr
