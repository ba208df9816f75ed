#include "frontend/file_io.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend {
namespace {

TEST(FileIoTest, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  testing::TempDir dir;
  const std::string path = dir.File("map.yaml");
  ASSERT_TRUE(WriteFileAtomically(path, "first\n").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "second\n").ok());
  EXPECT_EQ(ReadWholeFile(path).value(), "second\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(FileIoTest, AWriterInPiecesCommitsTheirConcatenationOrLeavesNothing) {
  testing::TempDir dir;
  for (const std::string name : {"pieces.txt", "pieces.txt.gz"}) {
    const std::string path = dir.File(name);
    {
      AtomicFileWriter writer(path);
      EXPECT_TRUE(writer.Write("ODOM 1"));
      EXPECT_TRUE(writer.Write(""));
      EXPECT_TRUE(writer.Write(" 2 3\n"));
      EXPECT_FALSE(std::filesystem::exists(path)) << "visible before Commit";
      ASSERT_TRUE(writer.Commit().ok());
    }
    EXPECT_EQ(ReadWholeFile(path).value(), "ODOM 1 2 3\n") << name;
  }
  {
    AtomicFileWriter abandoned(dir.File("abandoned.txt"));
    abandoned.Write("half");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("abandoned.txt")));
  // Only the files committed above: no temporary left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 2);
}

TEST(FileIoTest, WriteIntoAMissingFolderFailsWithoutCreatingIt) {
  testing::TempDir dir;
  const auto result = WriteFileAtomically(dir.File("no/such/folder/map.pgm"), "x");
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().reason, ::testing::HasSubstr("cannot write"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("no")));
}

TEST(FileIoTest, GzipRoundTripAndTruncatedGzipIsAnError) {
  testing::TempDir dir;
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "ODOM " + std::to_string(i) + " 0 0 0 0 0 1 h 1\n";
  const std::string path = dir.File("log.gz");
  ASSERT_TRUE(WriteFileAtomically(path, text).ok());
  EXPECT_LT(std::filesystem::file_size(path), text.size() / 4);
  EXPECT_EQ(ReadWholeFile(path).value(), text);

  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  const auto truncated = ReadWholeFile(path);
  ASSERT_FALSE(truncated.ok());
  EXPECT_EQ(truncated.error().file, path);
}

TEST(FileIoTest, PrepareOutputFolderSaysWhyARunCouldNotWriteThere) {
  testing::TempDir dir;
  EXPECT_FALSE(PrepareOutputFolder(dir.File("a/b")).has_value());
  EXPECT_FALSE(std::filesystem::exists(dir.File("a")));  // created by the run, not before it
  EXPECT_FALSE(PrepareOutputFolder(dir.path().string()).has_value());
  const std::string file = dir.Write("file", "x");
  const auto under_a_file = PrepareOutputFolder(file + "/out");
  ASSERT_TRUE(under_a_file.has_value());
  EXPECT_THAT(under_a_file->ToString(), ::testing::HasSubstr("file is not a folder"));
  const auto is_a_file = PrepareOutputFolder(file);
  ASSERT_TRUE(is_a_file.has_value());
  EXPECT_THAT(is_a_file->ToString(), ::testing::HasSubstr("is a file, not a folder"));
  // A virtual file system, whoever runs the test (root passes every permission check).
  const auto virtual_folder = PrepareOutputFolder("/proc/contextslam-out");
  ASSERT_TRUE(virtual_folder.has_value());
  EXPECT_THAT(virtual_folder->ToString(), ::testing::HasSubstr("cannot write into /proc"));
}

// A writer killed with -9 cannot remove its temporary file; the next run in that folder does.
TEST(FileIoTest, PrepareOutputFolderSweepsTemporariesOfWritersThatAreGone) {
  testing::TempDir dir;
  const std::string stale = dir.Write(".map.pgm.tmp99999999", "half");  // no such process
  const std::string live = dir.Write(".map.pgm.tmp" + std::to_string(getppid()), "being written");
  const std::string other = dir.Write(".notes.tmp", "not ours");
  EXPECT_FALSE(PrepareOutputFolder(dir.path().string()).has_value());
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(other));
}

// SIGINT or SIGTERM during a write: the temporary file goes, the exit status says the signal.
TEST(FileIoTest, ASignalDuringAWriteRemovesItsTemporaryFile) {
  testing::TempDir dir;
  for (const int signal_number : {SIGINT, SIGTERM}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      RemoveTemporariesOnSignal();
      AtomicFileWriter writer(dir.File("map.pgm"));
      writer.Write("half a map");
      raise(signal_number);
      _exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  }
}

}  // namespace
}  // namespace contextslam::frontend
