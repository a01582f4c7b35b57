#include "io/printable_text.h"

#include <cstdio>

namespace vigil::internal {
namespace {

// Length of the well-formed UTF-8 sequence at text[i] (2 to 4 bytes), or 0.
// The second byte's range excludes overlong forms (E0 80..9F, F0 80..8F:
// E0 80 9B would be ESC), UTF-16 surrogates (ED A0..BF) and code points
// beyond U+10FFFF (F4 90..BF), as RFC 3629's table does.
size_t Utf8Length(const std::string& text, size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  const size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                   : c >= 0xe0 && c <= 0xef ? 3
                   : c >= 0xf0 && c <= 0xf4 ? 4
                                            : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return 0;
  }
  const auto second = static_cast<unsigned char>(text[i + 1]);
  const unsigned lo = c == 0xe0 ? 0xa0 : c == 0xf0 ? 0x90 : 0x80;
  const unsigned hi = c == 0xed ? 0x9f : c == 0xf4 ? 0x8f : 0xbf;
  return second >= lo && second <= hi ? n : 0;
}

// Escapes like PrintableText; newlines too unless `keep_newlines`.
std::string Escaped(const std::string& text, bool keep_newlines) {
  std::string out;
  char escaped[8];
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t n = c < 0x80 ? 1 : Utf8Length(text, i);
    const unsigned next = n == 2 ? static_cast<unsigned char>(text[i + 1]) : 0;
    if (n == 1 && ((c >= 0x20 && c != 0x7f) || (keep_newlines && c == '\n'))) {
      out += text[i];
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (n == 2 && c == 0xc2 && next < 0xa0) {  // C1 control
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", next);
      out += escaped;
    } else if (n > 1) {
      out.append(text, i, n);
    } else {  // C0 control, DEL or a byte of malformed UTF-8
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", c);
      out += escaped;
    }
    i += n == 0 ? 1 : n;
  }
  return out;
}

}  // namespace

std::string PrintableText(const std::string& text) {
  return Escaped(text, false);
}

std::string PrintableLines(const std::string& text) {
  return Escaped(text, true);
}

std::string Excerpt(const std::string& text, size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  size_t cut = max_bytes;
  // Back to the first byte of a UTF-8 sequence.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) {
    --cut;
  }
  return text.substr(0, cut) + "... (" + std::to_string(text.size()) +
         " bytes)";
}

std::string XmlSafeText(const std::string& text) {
  static const char kReplacement[] = "\xef\xbf\xbd";  // U+FFFD
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t n = c < 0x80 ? 1 : Utf8Length(text, i);
    const bool c1 =
        n == 2 && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0;
    const bool c0 = n == 1 && (c < 0x20 || c == 0x7f) && c != '\t' &&
                    c != '\n' && c != '\r';
    if (n == 0 || c0 || c1) {
      out += kReplacement;
    } else {
      out.append(text, i, n);
    }
    i += n == 0 ? 1 : n;
  }
  return out;
}

bool IsWellFormedUtf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t n = c < 0x80 ? 1 : Utf8Length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

namespace {

// The UTF-8 sequence starting at text[i] is a bidirectional formatting
// control: U+061C, U+200E, U+200F, U+202A..U+202E or U+2066..U+2069.
// They reorder what a terminal or viewer shows around them, so a name
// could display as another.
bool IsBidiControlAt(const std::string& text, size_t i) {
  const auto at = [&](size_t k) {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0;
  };
  if (at(i) == 0xd8 && at(i + 1) == 0x9c) return true;  // U+061C
  if (at(i) != 0xe2) return false;
  const unsigned char b1 = at(i + 1), b2 = at(i + 2);
  return (b1 == 0x80 &&
          (b2 == 0x8e || b2 == 0x8f || (b2 >= 0xaa && b2 <= 0xae))) ||
         (b1 == 0x81 && b2 >= 0xa6 && b2 <= 0xa9);
}

}  // namespace

bool HasControlCharacters(const std::string& text, bool allow_newline_and_tab) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (allow_newline_and_tab && (c == '\n' || c == '\t')) continue;
    if (c < 0x20 || c == 0x7f) return true;
    if (c == 0xc2 && i + 1 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(text[i + 1]) < 0xa0) {
      return true;
    }
    if (IsBidiControlAt(text, i)) return true;
  }
  return false;
}

}  // namespace vigil::internal
