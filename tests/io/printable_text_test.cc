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

TEST(PrintableText, KeepsPrintableAsciiAndWellFormedUtf8) {
  const std::string text = "zone \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 [1, 2]";
  EXPECT_EQ(PrintableText(text), text);
  EXPECT_EQ(PrintableText("\xc2\xa0"), "\xc2\xa0");  // U+00A0 is not C1
}

}  // namespace
}  // namespace vigil::internal
