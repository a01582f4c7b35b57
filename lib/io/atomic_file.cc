// WriteFileAtomically: temp file in the target's folder, fsync, rename.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "vigil/plan.h"

namespace vigil {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path,
                       const std::string& what, int error) {
  throw OutputError(path.string() + ": cannot write (" + what + ": " +
                    std::strerror(error) + ")");
}

bool WriteAll(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    contents.remove_prefix(static_cast<size_t>(written));
  }
  return true;
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path,
                         std::string_view contents) {
  if (path.filename().empty()) Fail(path, "not a file name", EISDIR);
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : ".";
  // Hidden temporary name next to the target (append, not operator+:
  // GCC 12 gives a false -Wrestrict on "." + string).
  std::string base(".");
  base.append(path.filename().string()).append(".tmp-XXXXXX");
  const std::string pattern = (folder / base).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    Fail(path, "create a temporary file in " + folder.string(), errno);
  const std::string temporary(name.data());
  // Plain data files: rw-r--r-- like an ordinary file (mkstemp makes 0600).
  ::fchmod(fd, 0644);
  const bool ok = WriteAll(fd, contents) && ::fsync(fd) == 0;
  const int write_error = errno;
  if (::close(fd) != 0 || !ok) {
    const int error = ok ? errno : write_error;
    ::unlink(temporary.c_str());
    Fail(path, "write", error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    Fail(path, "rename", error);
  }
  // Make the rename itself durable (best effort: the file is complete).
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace vigil
