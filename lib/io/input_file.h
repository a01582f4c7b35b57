// Reading an input file (scenario, plan) whole, within a size cap: only a
// regular file is read, and never more than the cap, so that a device, a
// FIFO or a file of gigabytes costs nothing before it is refused.
#ifndef VIGIL_LIB_IO_INPUT_FILE_H_
#define VIGIL_LIB_IO_INPUT_FILE_H_

#include <cstdint>
#include <filesystem>
#include <string>

namespace vigil::internal {

struct InputFile {
  enum class Status { kOk, kMissing, kNotRegular, kTooLarge, kUnreadable };
  Status status = Status::kOk;
  std::string text;    // the contents when kOk
  std::string reason;  // otherwise: "no such file", "is a directory", ...
};

InputFile ReadInputFile(const std::filesystem::path& path,
                        std::uintmax_t max_bytes);

}  // namespace vigil::internal

#endif  // VIGIL_LIB_IO_INPUT_FILE_H_
