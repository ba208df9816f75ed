// OCR of signs drawn by eval/sign_images: what the reader and the dictionary filter find,
// checked against the words the generator drew and where it drew them.
#include "frontend/perception/text_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "eval/sign_images.h"
#include "frontend/perception/context_identifier.h"
#include "frontend/perception/word_dictionary.h"

namespace contextslam::frontend::perception {
namespace {

const std::vector<std::string> kEntries{"CEREAL", "COFFEE", "ICE CREAM", "PASTA", "SNACKS", "HONEY", "TEA"};

eval::SignImageOptions Signs(double light_on_dark, double max_yaw_rad) {
  eval::SignImageOptions options;
  options.entries = kEntries;
  options.min_lines = options.max_lines = 3;
  options.min_cap_height_px = 20;
  options.max_cap_height_px = 30;
  options.light_on_dark_probability = light_on_dark;
  options.max_yaw_rad = max_yaw_rad;
  return options;
}

// Every drawn entry is found once, with its text, over its box, and nothing else is.
void ExpectReadsSign(const eval::SignImage& sign) {
  auto reader = TextReader::Create({});
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  const WordDictionary dictionary(kEntries);
  const ContextIdentifier identifier(reader.value().get(), &dictionary);
  const auto detections = identifier.Identify(sign.image);
  std::vector<std::string> found;
  for (const auto& d : detections) found.push_back(d.text);
  std::vector<std::string> drawn;
  for (const auto& t : sign.texts) drawn.push_back(t.text);
  EXPECT_THAT(found, ::testing::UnorderedElementsAreArray(drawn)) << sign.font;
  for (const auto& d : detections) {
    for (const auto& t : sign.texts) {
      if (t.text != d.text) continue;
      const cv::Point centre(d.box.x + d.box.width / 2, d.box.y + d.box.height / 2);
      EXPECT_TRUE(t.box.contains(centre)) << d.text << " read at " << d.box << ", drawn at " << t.box;
      EXPECT_GT(d.confidence, 0.5) << d.text;
    }
  }
}

TEST(TextReaderTest, ReadsADarkOnLightSign) { ExpectReadsSign(eval::RenderSignImage(11, Signs(0.0, 0.1))); }

TEST(TextReaderTest, ReadsALightOnDarkSign) { ExpectReadsSign(eval::RenderSignImage(12, Signs(1.0, 0.1))); }

TEST(TextReaderTest, ReadsASignTurnedAway) {
  eval::SignImageOptions options = Signs(0.5, 0.6);
  const eval::SignImage sign = eval::RenderSignImage(13, options);
  ASSERT_GT(std::abs(sign.yaw_rad), 0.3);  // the seed gives a real turn
  ExpectReadsSign(sign);
}

// A sign of the benchmark's (seed 141, the shipped store words): read as a whole scene,
// Tesseract joins HOUSEHOLD to the specks of the sign's top edge and reads "OUSEHOLD" with no
// confidence; the second look at that region alone reads it. Every drawn entry is found.
TEST(TextReaderTest, ASecondLookReadsAWordTheSceneLayoutJoinedToASignsEdge) {
  const auto dictionary = ReadWordDictionary(std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/dictionary/store-words.txt");
  ASSERT_TRUE(dictionary.ok()) << dictionary.error().ToString();
  eval::SignImageOptions options;
  options.entries = dictionary.value().entries();
  const eval::SignImage sign = eval::RenderSignImage(141, options);
  auto reader = TextReader::Create({});
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  const ContextIdentifier identifier(reader.value().get(), &dictionary.value());
  const auto detections = identifier.Identify(sign.image);
  for (const auto& t : sign.texts) {
    const bool found = std::any_of(detections.begin(), detections.end(), [&](const ContextDetection& d) {
      return d.text == t.text && t.box.contains(cv::Point(d.box.x + d.box.width / 2, d.box.y + d.box.height / 2));
    });
    EXPECT_TRUE(found) << t.text << " drawn at " << t.box;
  }
  ASSERT_FALSE(sign.texts.empty());
  EXPECT_EQ(sign.texts.front().text, "HOUSEHOLD");  // the generator still draws the case above
}

TEST(TextReaderTest, RawReadingsWithoutADictionaryKeepEveryWord) {
  auto reader = TextReader::Create({});
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  const eval::SignImage sign = eval::RenderSignImage(11, Signs(0.0, 0.1));
  const ContextIdentifier identifier(reader.value().get(), nullptr);
  const auto detections = identifier.Identify(sign.image);
  std::string all;
  for (const auto& d : detections) all += d.raw + " ";
  for (const auto& t : sign.texts) EXPECT_THAT(all, ::testing::HasSubstr(t.text.substr(0, t.text.find(' '))));
}

TEST(TextReaderTest, AMissingModelFolderIsAClearError) {
  TextReaderOptions options;
  options.tessdata_dir = "/nonexistent/tessdata";
  const auto reader = TextReader::Create(options);
  ASSERT_FALSE(reader.ok());
  EXPECT_THAT(reader.error().ToString(),
              ::testing::HasSubstr("/nonexistent/tessdata/eng.traineddata: no Tesseract model"));
}

}  // namespace
}  // namespace contextslam::frontend::perception
