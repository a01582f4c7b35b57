#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace vigil::internal {
namespace {

InputFile Failed(InputFile::Status status, std::string reason) {
  InputFile file;
  file.status = status;
  file.reason = std::move(reason);
  return file;
}

std::string Kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

}  // namespace

InputFile ReadInputFile(const std::filesystem::path& path,
                        std::uintmax_t max_bytes) {
  // O_NONBLOCK: opening a FIFO without a writer must not hang; the type is
  // checked on the open descriptor, so a swapped file cannot slip through.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    return Failed(error == ENOENT || error == ENOTDIR
                      ? InputFile::Status::kMissing
                      : InputFile::Status::kUnreadable,
                  error == ENOENT ? "no such file" : std::strerror(error));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const mode_t mode = info.st_mode;
    ::close(fd);
    return Failed(InputFile::Status::kNotRegular, Kind(mode));
  }
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    ::close(fd);
    return Failed(InputFile::Status::kTooLarge,
                  std::to_string(info.st_size) + " bytes, more than the " +
                      std::to_string(max_bytes) + " allowed");
  }
  InputFile file;
  file.text.resize(static_cast<size_t>(info.st_size));
  size_t done = 0;
  // Read at most the size seen (plus one byte to notice growth).
  char extra = 0;
  while (true) {
    char* into = done < file.text.size() ? file.text.data() + done : &extra;
    const size_t want = done < file.text.size() ? file.text.size() - done : 1;
    const ssize_t got = ::read(fd, into, want);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      return Failed(InputFile::Status::kUnreadable, std::strerror(error));
    }
    if (got == 0) break;
    if (into == &extra) {
      ::close(fd);
      return Failed(InputFile::Status::kUnreadable,
                    "the file grew while it was read");
    }
    done += static_cast<size_t>(got);
  }
  ::close(fd);
  file.text.resize(done);
  return file;
}

}  // namespace vigil::internal
