#include "frontend/perception/word_dictionary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend::perception {
namespace {

using ::testing::HasSubstr;
using ::testing::Optional;

const WordDictionary kStore({"CEREAL", "TEA", "ICE CREAM", "SNACKS", "SAUCE", "SAUCY"});

TEST(EditDistanceTest, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("CEREAL", "CEREAL"), 0);
  EXPECT_EQ(EditDistance("CEREA1", "CEREAL"), 1);
  EXPECT_EQ(EditDistance("CEREL", "CEREAL"), 1);
  EXPECT_EQ(EditDistance("CEREALS", "CEREAL"), 1);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("", "TEA"), 3);
}

TEST(WordDictionaryTest, TurnsAOneEditMisreadingIntoTheEntry) {
  EXPECT_THAT(kStore.Match("CEREA1"), Optional(std::string("CEREAL")));
  EXPECT_THAT(kStore.Match("cereal"), Optional(std::string("CEREAL")));
  EXPECT_THAT(kStore.Match("ICE CRFAM"), Optional(std::string("ICE CREAM")));
}

TEST(WordDictionaryTest, RejectsNoise) {
  EXPECT_EQ(kStore.Match("XQZRTV"), std::nullopt);
  EXPECT_EQ(kStore.Match("CERE"), std::nullopt);  // two edits
  EXPECT_EQ(kStore.Match(""), std::nullopt);
  EXPECT_EQ(kStore.Match("TEN"), std::nullopt);  // short words must match exactly
  EXPECT_THAT(kStore.Match("tea"), Optional(std::string("TEA")));
}

TEST(WordDictionaryTest, RejectsAReadingEquallyCloseToTwoEntries) {
  EXPECT_EQ(kStore.Match("SAUCZ"), std::nullopt);                      // SAUCE and SAUCY
  EXPECT_THAT(kStore.Match("SAUCE"), Optional(std::string("SAUCE")));  // exact wins
}

TEST(WordDictionaryTest, ReadsOneEntryPerLineSkippingCommentsAndBlanks) {
  testing::TempDir dir;
  const auto read = ReadWordDictionary(dir.Write("words.txt", "# store\n CEREAL \n\nICE CREAM\r\n"));
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_THAT(read.value().entries(), ::testing::ElementsAre("CEREAL", "ICE CREAM"));
}

TEST(WordDictionaryTest, MissingEmptyOrBinaryFilesAreClearErrors) {
  testing::TempDir dir;
  const auto missing = ReadWordDictionary(dir.File("none.txt"));
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().ToString(), HasSubstr("none.txt: no such file"));
  const auto empty = ReadWordDictionary(dir.Write("empty.txt", "# nothing\n\n"));
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().ToString(), HasSubstr("holds no entries"));
  const auto binary = ReadWordDictionary(dir.Write("binary.txt", std::string("AB\0\x01\x02", 5)));
  ASSERT_FALSE(binary.ok());
  EXPECT_THAT(binary.error().ToString(), HasSubstr("not a text file"));
}

TEST(WordDictionaryTest, TheShippedDictionaryHasNoTwoEntriesOneEditApart) {
  const auto shipped = ReadWordDictionary(std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/dictionary/store-words.txt");
  ASSERT_TRUE(shipped.ok()) << shipped.error().ToString();
  const auto& entries = shipped.value().entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (std::size_t j = i + 1; j < entries.size(); ++j) {
      EXPECT_GT(EditDistance(entries[i], entries[j]), 1) << entries[i] << " / " << entries[j];
    }
  }
}

}  // namespace
}  // namespace contextslam::frontend::perception
