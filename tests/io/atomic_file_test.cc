#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io_test_util.h"
#include "vigil/plan.h"

namespace vigil {
namespace {

using testing::ReadText;
using testing::TempDir;

TEST(AtomicFile, WritesAndReplaces) {
  TempDir dir;
  const auto path = dir.path() / "out.txt";
  WriteFileAtomically(path, "first\n");
  EXPECT_EQ(ReadText(path), "first\n");
  WriteFileAtomically(path, std::string(100000, 'x'));
  EXPECT_EQ(ReadText(path), std::string(100000, 'x'));
  EXPECT_EQ(dir.CountEntries(), 1);
  const auto perms = std::filesystem::status(path).permissions();
  EXPECT_NE(perms & std::filesystem::perms::others_read,
            std::filesystem::perms::none);
}

TEST(AtomicFile, MissingFolderThrowsAndLeavesNothing) {
  TempDir dir;
  const auto path = dir.path() / "no" / "such" / "out.txt";
  EXPECT_THROW(WriteFileAtomically(path, "data"), OutputError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(dir.CountEntries(), 0);
}

TEST(AtomicFile, FailedRenameRemovesTheTemporaryFile) {
  // The target is a non-empty folder: rename fails after the data was
  // written, and the temporary file must not stay behind.
  TempDir dir;
  dir.Write("target/keep.txt", "keep");
  const auto target = dir.path() / "target";
  try {
    WriteFileAtomically(target, "data");
    FAIL() << "expected OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()),
              std::string::npos);
  }
  EXPECT_EQ(dir.CountEntries(), 1);  // just the folder
  EXPECT_EQ(ReadText(target / "keep.txt"), "keep");
}

TEST(AtomicFile, FailureKeepsThePreviousFile) {
  TempDir dir;
  const auto path = dir.path() / "plan.json";
  WriteFileAtomically(path, "old");
  // A path through a regular file cannot be created.
  EXPECT_THROW(WriteFileAtomically(path / "child", "new"), OutputError);
  EXPECT_EQ(ReadText(path), "old");
  EXPECT_EQ(dir.CountEntries(), 1);
}

TEST(AtomicFile, RelativePathInCurrentFolder) {
  TempDir dir;
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  WriteFileAtomically("here.txt", "ok");
  std::filesystem::current_path(previous);
  EXPECT_EQ(ReadText(dir.path() / "here.txt"), "ok");
}

// The output rule: only new files and regular files are replaced.  A
// device, FIFO, symbolic link or folder given as the output stays what it
// was, and nothing is written next to it.
TEST(AtomicFile, SpecialFilesAreNeverReplaced) {
  namespace fs = std::filesystem;
  TempDir dir;
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto file = dir.Write("file.json", "keep");
  const auto link = dir.path() / "link.json";
  fs::create_symlink(file, link);
  const auto dangling = dir.path() / "dangling.json";
  fs::create_symlink(dir.path() / "absent.json", dangling);
  for (const fs::path& target : {fifo, link, dangling, dir.path()}) {
    EXPECT_THROW(WriteFileAtomically(target, "data"), OutputError) << target;
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_FALSE(fs::exists(dir.path() / "absent.json"));
  EXPECT_EQ(ReadText(file), "keep");
  EXPECT_EQ(dir.CountEntries(), 4);
  for (const char* device : {"/dev/null", "/dev/full", "/dev/stdout"}) {
    if (!fs::exists(device)) continue;
    EXPECT_THROW(WriteFileAtomically(device, "data"), OutputError) << device;
    EXPECT_FALSE(fs::is_regular_file(fs::symlink_status(device))) << device;
  }
  EXPECT_THROW(WriteFileAtomically("", "data"), OutputError);
}

// A termination signal that arrives while the file is written waits for
// the rename: the process then ends, leaving the whole file and no
// temporary one.  (The child is signalled as soon as its temporary file
// appears; when the write finishes before the parent sees it, the race was
// not observed and the test says so.)
TEST(AtomicFile, ASignalDuringTheWriteLeavesNoTemporaryFile) {
  TempDir dir;
  const auto path = dir.path() / "plan.json";
  const std::string contents(64 << 20, 'x');
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGTERM, SIG_DFL);
    try {
      WriteFileAtomically(path, contents);
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  bool seen = false;
  for (int i = 0; i < 200000 && !seen; ++i) {
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path().filename().string().rfind(".plan.json.tmp-", 0) == 0) {
        seen = true;
      }
    }
    int status = 0;
    if (!seen && ::waitpid(child, &status, WNOHANG) == child) break;
  }
  if (seen) ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "plan.json") << entry.path();
  }
  if (!seen) GTEST_SKIP() << "the write ended before the signal was sent";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(std::filesystem::file_size(path), contents.size());
}

}  // namespace
}  // namespace vigil
