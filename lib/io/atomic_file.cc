// WriteFileAtomically: temp file in the target's folder, fsync, rename.
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "io/text_sink.h"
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

// Termination signals are held from the temporary file's creation to the
// rename, so that a signal (a second Ctrl-C) cannot end the process between
// them and leave the temporary file behind: a held signal is delivered when
// the write is done, whole or cleaned up.
class HoldTerminationSignals {
 public:
  HoldTerminationSignals() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE})
      sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~HoldTerminationSignals() {
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  HoldTerminationSignals(const HoldTerminationSignals&) = delete;
  HoldTerminationSignals& operator=(const HoldTerminationSignals&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

void CheckOutputTarget(const std::filesystem::path& path) {
  if (path.empty()) Fail(path, "empty file name", ENOENT);
  if (path.filename().empty() || path.filename() == "." ||
      path.filename() == "..") {
    Fail(path, "not a file name", EISDIR);
  }
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) return;  // a new file
    Fail(path, "inspect the target", errno);
  }
  if (S_ISREG(info.st_mode)) return;
  const char* what = S_ISLNK(info.st_mode)    ? "a symbolic link"
                     : S_ISDIR(info.st_mode)  ? "a directory"
                     : S_ISFIFO(info.st_mode) ? "a FIFO"
                     : S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)
                         ? "a device"
                         : "not a regular file";
  throw OutputError(path.string() + ": cannot write (it is " +
                    std::string(what) +
                    "; outputs replace regular files only)");
}

void WriteFileAtomically(const std::filesystem::path& path,
                         std::string_view contents) {
  internal::WriteFileAtomicallyFrom(
      path, [contents](const internal::TextSink& sink) { sink(contents); });
}

void internal::WriteFileAtomicallyFrom(
    const std::filesystem::path& path,
    const std::function<void(const TextSink&)>& produce) {
  CheckOutputTarget(path);
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : ".";
  // Hidden temporary name next to the target (append, not operator+:
  // GCC 12 gives a false -Wrestrict on "." + string).
  std::string base(".");
  base.append(path.filename().string()).append(".tmp-XXXXXX");
  const std::string pattern = (folder / base).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const HoldTerminationSignals hold;
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    Fail(path, "create a temporary file in " + folder.string(), errno);
  const std::string temporary(name.data());
  // Plain data files: rw-r--r-- like an ordinary file (mkstemp makes 0600).
  ::fchmod(fd, 0644);
  bool ok = true;
  int write_error = 0;
  try {
    // After a failed write the rest is produced but not written.
    produce([&](std::string_view piece) {
      if (ok && !WriteAll(fd, piece)) {
        ok = false;
        write_error = errno;
      }
    });
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    write_error = errno;
  }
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
