// printableText: what a loader's message may quote of its input.

#include "core/printable_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace svogi {
namespace {

TEST(PrintableText, PlainTextIsKept) {
    EXPECT_EQ(printableText("usemtl red_1 (x)"), "usemtl red_1 (x)");
    EXPECT_EQ(printableText(""), "");
}

TEST(PrintableText, ControlBytesAreEscaped) {
    EXPECT_EQ(printableText(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(printableText("\x1b[31mred\t\r\n\x7f"), "\\x1b[31mred\\x09\\x0d\\x0a\\x7f");
}

TEST(PrintableText, ValidUtf8IsKeptAndBrokenUtf8Escaped) {
    EXPECT_EQ(printableText("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"),
              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
    // A lone continuation byte, a lead byte without its continuation, an overlong '/', a
    // UTF-16 surrogate and a code point past U+10FFFF.
    EXPECT_EQ(printableText("\x80"), "\\x80");
    EXPECT_EQ(printableText("\xc3x"), "\\xc3x");
    EXPECT_EQ(printableText("\xc0\xaf"), "\\xc0\\xaf");
    EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");
    EXPECT_EQ(printableText("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
    // A sequence cut by the end of the text.
    EXPECT_EQ(printableText("\xe2\x82"), "\\xe2\\x82");
}

TEST(PrintableText, LongTextIsElided) {
    EXPECT_EQ(printableText(std::string(100, 'a'), 10), "aaaaaaaaaa...");
    EXPECT_EQ(printableText(std::string(10, 'a'), 10), "aaaaaaaaaa");
}

}  // namespace
}  // namespace svogi
