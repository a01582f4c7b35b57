// Text from input files reaches terminals, SVG and CSV.  PrintableText
// escapes what could break the one-line contract of error messages or drive
// a terminal: newline and tab as \n and \t, other C0 controls, DEL and bytes
// of malformed UTF-8 as \xNN, C1 controls (U+0080..U+009F, e.g. CSI) as
// \uNNNN.  Well-formed UTF-8 passes through.
#ifndef VIGIL_LIB_IO_PRINTABLE_TEXT_H_
#define VIGIL_LIB_IO_PRINTABLE_TEXT_H_

#include <cstddef>
#include <string>

namespace vigil::internal {

std::string PrintableText(const std::string& text);

// As PrintableText, but newlines stay (a multi-line report for a terminal).
std::string PrintableLines(const std::string& text);

// At most `max_bytes` of `text` for a message, cut at a character boundary
// and marked "... (N bytes)" when cut, so that one bad literal of a
// megabyte is not echoed in full.
std::string Excerpt(const std::string& text, size_t max_bytes = 64);

// Longest name (agents, zones, constraints, the scenario) and longest
// free text (a description) a scenario or plan may hold, in bytes.
inline constexpr size_t kMaxNameBytes = 256;
inline constexpr size_t kMaxTextBytes = 65536;

// True when `text` is well-formed UTF-8 (RFC 3629).
bool IsWellFormedUtf8(const std::string& text);

// True when `text` has a C0 control, DEL, a C1 control (U+0080..U+009F) or
// a bidirectional formatting control (U+061C, U+200E, U+200F,
// U+202A..U+202E, U+2066..U+2069); newline and tab do not count when
// `allow_newline_and_tab`.
bool HasControlCharacters(const std::string& text, bool allow_newline_and_tab);

// `text` with every character XML 1.0 forbids (C0 controls but tab,
// newline and carriage return; bytes of malformed UTF-8) and every C1
// control replaced by U+FFFD, for text written into SVG.  Escaping of
// & < > " is the writer's.
std::string XmlSafeText(const std::string& text);

}  // namespace vigil::internal

#endif  // VIGIL_LIB_IO_PRINTABLE_TEXT_H_
