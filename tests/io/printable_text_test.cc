// Loader messages quote the input; what they quote must not break the
// one-line contract or reach the terminal as a control sequence.
#include "io/printable_text.h"

#include <gtest/gtest.h>

#include <string>

namespace vigil::internal {
namespace {

TEST(PrintableText, EscapesC0ControlsAndDel) {
  EXPECT_EQ(PrintableText("a\nb\tc\x1b[31m\x7f"), "a\\nb\\tc\\x1b[31m\\x7f");
  EXPECT_EQ(PrintableText(std::string("x\0y", 3)), "x\\x00y");
}

TEST(PrintableText, EscapesC1ControlsEncodedInUtf8) {
  // U+009B is CSI: a terminal reads it like ESC [.
  EXPECT_EQ(PrintableText("\xc2\x9b"
                          "2J"),
            "\\u009b2J");
  EXPECT_EQ(PrintableText("\xc2\x80\xc2\x9f"), "\\u0080\\u009f");
}

TEST(PrintableText, EscapesBytesOfMalformedUtf8) {
  // A lone 8-bit CSI byte, a truncated sequence, an overlong encoding.
  EXPECT_EQ(PrintableText("\x9b"
                          "2J"),
            "\\x9b2J");
  EXPECT_EQ(PrintableText("\xe2\x82"), "\\xe2\\x82");
  EXPECT_EQ(PrintableText("\xc0\xaf"), "\\xc0\\xaf");
}

TEST(PrintableText, EscapesOverlongSurrogateAndOutOfRangeSequences) {
  // E0 80 9B is an overlong ESC; ED A0 80 a UTF-16 surrogate; F4 90 80 80
  // is beyond U+10FFFF; F0 8F BF BF an overlong U+FFFF.  All passed raw.
  EXPECT_EQ(PrintableText("\xe0\x80\x9b[2J"), "\\xe0\\x80\\x9b[2J");
  EXPECT_EQ(PrintableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(PrintableText("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
  EXPECT_EQ(PrintableText("\xf0\x8f\xbf\xbf"), "\\xf0\\x8f\\xbf\\xbf");
  // The edges of the valid ranges still pass.
  for (const char* ok : {"\xe0\xa0\x80", "\xed\x9f\xbf", "\xf0\x90\x80\x80",
                         "\xf4\x8f\xbf\xbf"}) {
    EXPECT_EQ(PrintableText(ok), ok);
  }
}

TEST(PrintableText, KeepsPrintableAsciiAndWellFormedUtf8) {
  const std::string text = "zone \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 [1, 2]";
  EXPECT_EQ(PrintableText(text), text);
  EXPECT_EQ(PrintableText("\xc2\xa0"), "\xc2\xa0");  // U+00A0 is not C1
}

TEST(PrintableLines, KeepsNewlinesOnly) {
  EXPECT_EQ(PrintableLines("a\nb\x1b[2J\tc"), "a\nb\\x1b[2J\\tc");
}

TEST(Excerpt, CutsLongTextAtACharacterBoundary) {
  EXPECT_EQ(Excerpt("short", 8), "short");
  EXPECT_EQ(Excerpt("abcdefghij", 4), "abcd... (10 bytes)");
  // "é" is two bytes: a cut inside it moves back before it.
  EXPECT_EQ(Excerpt("abc\xc3\xa9xyz", 4), "abc... (8 bytes)");
  EXPECT_EQ(Excerpt(std::string(1 << 20, 'x')),
            std::string(64, 'x') + "... (1048576 bytes)");
}

TEST(IsWellFormedUtf8, AcceptsUtf8AndRejectsOtherBytes) {
  EXPECT_TRUE(IsWellFormedUtf8("r\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_TRUE(IsWellFormedUtf8(""));
  for (const char* bad : {"r\xe9", "\xff", "\xc0\xaf", "\xed\xa0\x80",
                          "\xf4\x90\x80\x80", "\xe2\x82"}) {
    EXPECT_FALSE(IsWellFormedUtf8(bad)) << bad;
  }
}

TEST(HasControlCharacters, FindsC0DelAndC1) {
  EXPECT_FALSE(HasControlCharacters("plain \xc3\xa9 \xc2\xa0", false));
  for (const char* bad :
       {"a\x01", "a\x1b", "a\x7f", "a\xc2\x9b", "a\xc2\x80", "a\n", "a\t"}) {
    EXPECT_TRUE(HasControlCharacters(bad, false)) << bad;
  }
  EXPECT_FALSE(HasControlCharacters("two\nlines\tand a tab", true));
  EXPECT_TRUE(HasControlCharacters("two\nlines\x1b", true));
}

TEST(HasControlCharacters, FindsBidirectionalFormattingControls) {
  // U+061C, U+200E, U+200F, U+202A, U+202E, U+2066, U+2069.
  for (const char* bad :
       {"a\xd8\x9c", "a\xe2\x80\x8e", "a\xe2\x80\x8f", "a\xe2\x80\xaa",
        "a\xe2\x80\xae", "a\xe2\x81\xa6", "a\xe2\x81\xa9"}) {
    EXPECT_TRUE(HasControlCharacters(bad, true)) << bad;
  }
  // Their neighbours are ordinary text: U+061B, U+200D (joiner), U+2029 is
  // not in the list but U+2010 (hyphen), U+2065 (unassigned) and U+206A.
  for (const char* fine : {"a\xd8\x9b", "a\xe2\x80\x8d", "a\xe2\x80\x90",
                           "a\xe2\x80\xaf", "a\xe2\x81\xa5", "a\xe2\x81\xaa"}) {
    EXPECT_FALSE(HasControlCharacters(fine, false)) << fine;
  }
}

TEST(XmlSafeText, ReplacesWhatXmlForbids) {
  EXPECT_EQ(XmlSafeText("r\x01"
                        "1\x1b[2J"),
            "r\xef\xbf\xbd"
            "1\xef\xbf\xbd[2J");
  EXPECT_EQ(XmlSafeText("a\xc2\x9b"
                        "b\xff"),
            "a\xef\xbf\xbd"
            "b\xef\xbf\xbd");
  EXPECT_EQ(XmlSafeText("tab\tline\n\xc3\xa9 <&>"), "tab\tline\n\xc3\xa9 <&>");
}

}  // namespace
}  // namespace vigil::internal
