#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vigil
