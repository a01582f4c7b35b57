#include "command_files.h"

#include <sys/stat.h>

#include <filesystem>

#include "commands.h"
#include "vigil/plan.h"

namespace vigil::cli {
namespace {

// Two paths name the same file: the same inode when both exist (hard and
// symbolic links), else the same canonical path (a file not yet written).
bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code error_a, error_b;
  const auto ca = std::filesystem::weakly_canonical(a, error_a);
  const auto cb = std::filesystem::weakly_canonical(b, error_b);
  return !error_a && !error_b && ca == cb;
}

}  // namespace

void CommandFiles::Input(const std::string& role, const std::string& path) {
  inputs_.push_back({role, path});
}

void CommandFiles::Output(const std::string& role, const std::string& path) {
  outputs_.push_back({role, path});
}

void CommandFiles::Check() const {
  for (size_t i = 0; i < outputs_.size(); ++i) {
    const File& out = outputs_[i];
    CheckWritable(out.path);
    for (const File& in : inputs_) {
      if (SameFile(out.path, in.path)) {
        throw OutputError(out.path + ": cannot write " + out.role + " over " +
                          in.role + " (" + in.path +
                          "): an output never replaces an input");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (SameFile(out.path, outputs_[j].path)) {
        throw OutputError(out.path + ": " + out.role + " and " +
                          outputs_[j].role + " are the same file");
      }
    }
  }
}

}  // namespace vigil::cli
