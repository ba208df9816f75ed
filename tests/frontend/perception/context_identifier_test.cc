#include "frontend/perception/context_identifier.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "eval/sign_images.h"

namespace contextslam::frontend::perception {
namespace {

TEST(MedianDepthInBoxTest, TakesTheMedianOfValidReadingsInsideTheBox) {
  cv::Mat depth(10, 10, CV_16UC1, cv::Scalar(0));
  depth(cv::Rect(2, 2, 3, 3)).setTo(1500);
  depth.at<std::uint16_t>(2, 2) = 9000;  // a far outlier
  depth.at<std::uint16_t>(3, 3) = 0;     // a hole
  depth.at<std::uint16_t>(8, 8) = 4000;  // outside the box
  const auto median = MedianDepthInBox(depth, cv::Rect(2, 2, 3, 3), {});
  ASSERT_TRUE(median);
  EXPECT_DOUBLE_EQ(*median, 1.5);
  EXPECT_FALSE(MedianDepthInBox(depth, cv::Rect(6, 0, 2, 2), {}));              // only holes
  EXPECT_FALSE(MedianDepthInBox(depth, cv::Rect(20, 20, 5, 5), {}));            // outside the image
  EXPECT_DOUBLE_EQ(*MedianDepthInBox(depth, cv::Rect(7, 7, 10, 10), {}), 4.0);  // clipped
}

TextLineReading Line(std::vector<WordReading> words) { return TextLineReading{std::move(words)}; }

TEST(DetectionsInLinesTest, APhraseWinsOverItsWordsButNotOverAStrayNeighbour) {
  const WordDictionary dictionary(std::vector<std::string>{"ICE CREAM", "ICE", "BREAD", "EXIT"});
  const auto detections =
      DetectionsInLines({Line({{"ICE", 0.9, {10, 10, 30, 20}}, {"CREAM", 0.9, {45, 10, 60, 20}}}),
                         // "4 BREAD" is one edit from BREAD, but the word alone reads it exactly: its box it is.
                         Line({{"4", 0.9, {10, 100, 10, 20}}, {"BREAD", 0.9, {200, 100, 60, 20}}}),
                         // "EXIT a" is one edit from EXIT, and so is "EXlT" alone: the word, without the stray "a".
                         Line({{"EXlT", 0.9, {10, 200, 40, 20}}, {"a", 0.9, {300, 200, 10, 20}}})},
                        &dictionary, {});
  ASSERT_EQ(detections.size(), 3u);
  std::map<std::string, cv::Rect> boxes;
  for (const auto& d : detections) boxes[d.text] = d.box;
  EXPECT_EQ(boxes.at("ICE CREAM"), cv::Rect(10, 10, 95, 20));
  EXPECT_EQ(boxes.at("BREAD"), cv::Rect(200, 100, 60, 20));
  EXPECT_EQ(boxes.at("EXIT"), cv::Rect(10, 200, 40, 20));
}

TEST(DetectionsInLinesTest, AShorterRunTooSmallToTakeDoesNotHideTheLongerOne) {
  const WordDictionary dictionary(std::vector<std::string>{"EXIT"});
  // "EXIT" alone is lower than the 12 px a box needs; with its neighbour ("EXIT a", one edit from
  // the entry) the run is not.
  const auto detections =
      DetectionsInLines({Line({{"EXIT", 0.9, {10, 200, 40, 10}}, {"a", 0.9, {55, 195, 10, 20}}})}, &dictionary, {});
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(detections[0].text, "EXIT");
  EXPECT_EQ(detections[0].box, cv::Rect(10, 195, 55, 20));
}

TEST(DetectionsInLinesTest, OverlappingReadingsOfOneTextKeepTheTightestBoxAndTheBestConfidence) {
  const WordDictionary dictionary(std::vector<std::string>{"BREAD", "SOUP"});
  const auto detections = DetectionsInLines({Line({{"BREAD", 0.97, {100, 100, 200, 80}}}),   // joined to an edge
                                             Line({{"BREAD", 0.90, {110, 105, 120, 30}}}),   // inside the first
                                             Line({{"SOUP", 0.9, {120, 110, 50, 20}}}),      // another text there
                                             Line({{"BREAD", 0.95, {400, 100, 120, 30}}})},  // another sign
                                            &dictionary, {});
  ASSERT_EQ(detections.size(), 3u);
  std::vector<std::pair<std::string, cv::Rect>> found;
  for (const auto& d : detections) found.emplace_back(d.text, d.box);
  EXPECT_THAT(found, ::testing::UnorderedElementsAre(std::pair<std::string, cv::Rect>{"BREAD", {110, 105, 120, 30}},
                                                     std::pair<std::string, cv::Rect>{"SOUP", {120, 110, 50, 20}},
                                                     std::pair<std::string, cv::Rect>{"BREAD", {400, 100, 120, 30}}));
  for (const auto& d : detections) {
    if (d.box == cv::Rect(110, 105, 120, 30)) {
      EXPECT_DOUBLE_EQ(d.confidence, 0.97);
    }
  }
}

// A sign 1.8 m in front of a camera mounted 1.1 m up, 0.25 m ahead of the robot's origin: each
// word's position is its drawn box centre back-projected by hand at that depth.
TEST(ContextIdentifierTest, PlacesEachWordAtItsBoxCentreAndDepthInTheRobotFrame) {
  eval::SignImageOptions signs;
  signs.entries = {"BREAD", "HONEY", "SOUP"};
  signs.min_lines = signs.max_lines = 2;
  signs.min_cap_height_px = 24, signs.max_cap_height_px = 28;
  signs.max_yaw_rad = 0.05;
  signs.light_on_dark_probability = 0;
  const eval::SignImage sign = eval::RenderSignImage(21, signs);
  cv::Mat depth(sign.image.size(), CV_16UC1, cv::Scalar(4000));  // the wall behind
  for (const auto& t : sign.texts) depth(t.box).setTo(1800);

  CameraModel camera;
  camera.intrinsics = {500, 500, 319.5, 239.5, 640, 480};
  camera.mounting.position_m = {0.25, 0.0, 1.1};
  auto reader = TextReader::Create({});
  ASSERT_TRUE(reader.ok()) << reader.error().ToString();
  const WordDictionary dictionary(signs.entries);
  const ContextIdentifier identifier(reader.value().get(), &dictionary);
  const auto detections = identifier.Identify(sign.image, &depth, &camera);
  ASSERT_EQ(detections.size(), sign.texts.size());
  for (const auto& d : detections) {
    const auto truth =
        std::find_if(sign.texts.begin(), sign.texts.end(), [&](const auto& t) { return t.text == d.text; });
    ASSERT_NE(truth, sign.texts.end()) << d.text;
    ASSERT_TRUE(d.position_m) << d.text;
    const double u = truth->box.x + (truth->box.width - 1) / 2.0, v = truth->box.y + (truth->box.height - 1) / 2.0;
    // Optical (x right, y down, z forward) → robot (x forward, y left, z up), plus the mount.
    const Eigen::Vector3d expected(0.25 + 1.8, -(u - 319.5) / 500 * 1.8, 1.1 - (v - 239.5) / 500 * 1.8);
    EXPECT_NEAR((*d.position_m - expected).norm(), 0.0, 0.02) << d.text;  // a few pixels of box
  }
  const auto observations = ToObservations(detections, 12.5);
  ASSERT_EQ(observations.size(), detections.size());
  EXPECT_EQ(observations[0].timestamp_s, 12.5);
  EXPECT_EQ(observations[0].text, detections[0].text);
}

}  // namespace
}  // namespace contextslam::frontend::perception
