// Where streamed output goes.
#ifndef VIGIL_IO_TEXT_SINK_H_
#define VIGIL_IO_TEXT_SINK_H_

#include <filesystem>
#include <functional>
#include <string_view>

namespace vigil::internal {

// Receives a text piece by piece, in order.
using TextSink = std::function<void(std::string_view)>;

// WriteFileAtomically (vigil/plan.h) with the contents produced piece by
// piece: `produce` hands each piece to the sink it is given.  If `produce`
// throws, the temporary file is removed and the exception passes on, with
// `path` untouched.
void WriteFileAtomicallyFrom(
    const std::filesystem::path& path,
    const std::function<void(const TextSink&)>& produce);

}  // namespace vigil::internal

#endif  // VIGIL_IO_TEXT_SINK_H_
