// Error messages of the loaders quote the input (names, values, the
// parser's last token).  PrintableText escapes what could break the
// one-line contract or drive a terminal: newline and tab as \n and \t, other
// C0 controls, DEL and bytes of malformed UTF-8 as \xNN, C1 controls
// (U+0080..U+009F, e.g. CSI) as \uNNNN.  Well-formed UTF-8 passes through.
#ifndef VIGIL_LIB_IO_PRINTABLE_TEXT_H_
#define VIGIL_LIB_IO_PRINTABLE_TEXT_H_

#include <string>

namespace vigil::internal {

std::string PrintableText(const std::string& text);

}  // namespace vigil::internal

#endif  // VIGIL_LIB_IO_PRINTABLE_TEXT_H_
