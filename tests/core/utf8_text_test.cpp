// valid_utf8(): well-formed UTF-8 kept byte for byte, every other byte escaped as \xNN.
#include "pantopt/core/utf8_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace pantopt {
namespace {

TEST(ValidUtf8, KeepsWellFormedTextOfEveryLength) {
  const std::string text =
      "ascii, \xc3\xa9 (2), \xce\x94p (2), \xe2\x82\xac (3), \xf0\x9f\x9a\x84 (4)";
  EXPECT_EQ(valid_utf8(text), text);
  EXPECT_EQ(valid_utf8(std::string("nul \0 kept", 10)), std::string("nul \0 kept", 10));
  EXPECT_EQ(valid_utf8(""), "");
}

TEST(ValidUtf8, EscapesEachByteOutsideAWellFormedSequence) {
  EXPECT_EQ(valid_utf8("flow \xff\xfe solver"), "flow \\xff\\xfe solver");
  EXPECT_EQ(valid_utf8("\x80 lone continuation"), "\\x80 lone continuation");
  EXPECT_EQ(valid_utf8("cut at the end \xe2\x82"), "cut at the end \\xe2\\x82");
  EXPECT_EQ(valid_utf8("\xe2\x82 then a\xc3\xa9"), "\\xe2\\x82 then a\xc3\xa9");
  // Overlong forms, a surrogate, beyond U+10FFFF: not UTF-8 (RFC 3629).
  EXPECT_EQ(valid_utf8("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(valid_utf8("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");
  EXPECT_EQ(valid_utf8("\xf0\x80\x80\xaf"), "\\xf0\\x80\\x80\\xaf");
  EXPECT_EQ(valid_utf8("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(valid_utf8("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
  // The largest code point and the last before the surrogates are kept.
  EXPECT_EQ(valid_utf8("\xf4\x8f\xbf\xbf"), "\xf4\x8f\xbf\xbf");
  EXPECT_EQ(valid_utf8("\xed\x9f\xbf"), "\xed\x9f\xbf");
}

}  // namespace
}  // namespace pantopt
