#include "core/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace wmr {
namespace {

TEST(Utf8, AcceptsWellFormedText) {
  EXPECT_FALSE(first_invalid_utf8(""));
  EXPECT_FALSE(first_invalid_utf8("plain ASCII <robot name=\"r\"/>"));
  EXPECT_FALSE(first_invalid_utf8("r\xc3\xb6\x62ot"));         // U+00F6
  EXPECT_FALSE(first_invalid_utf8("\xe2\x82\xac"));            // U+20AC
  EXPECT_FALSE(first_invalid_utf8("\xf0\x9f\xa4\x96 robot"));  // U+1F916
  EXPECT_FALSE(first_invalid_utf8("\xf4\x8f\xbf\xbf"));        // U+10FFFF, the last
}

TEST(Utf8, FindsTheFirstBadByte) {
  EXPECT_EQ(first_invalid_utf8("each\xe0"
                               "0"),
            4u);                                          // truncated, then ASCII
  EXPECT_EQ(first_invalid_utf8("end \xe2\x82"), 4u);      // truncated at the end
  EXPECT_EQ(first_invalid_utf8("\x80"), 0u);              // a lone continuation
  EXPECT_EQ(first_invalid_utf8("ok \xc0\xaf"), 3u);       // overlong '/'
  EXPECT_EQ(first_invalid_utf8("\xe0\x80\xaf"), 0u);      // overlong, three bytes
  EXPECT_EQ(first_invalid_utf8("\xed\xa0\x80"), 0u);      // a surrogate
  EXPECT_EQ(first_invalid_utf8("\xf4\x90\x80\x80"), 0u);  // past U+10FFFF
  EXPECT_EQ(first_invalid_utf8("ab\xff"), 2u);
}

}  // namespace
}  // namespace wmr
