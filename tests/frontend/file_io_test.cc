#include "frontend/file_io.h"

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

}  // namespace
}  // namespace contextslam::frontend
