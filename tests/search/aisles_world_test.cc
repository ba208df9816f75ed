// Aisle detection on the walls of the simulated stores in eval/worlds: the bitmap rasterised as a
// perfect map (dark pixels occupied, the rest free) with each sign's texts as landmarks at the
// sign.
#include <algorithm>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <opencv2/imgproc.hpp>

#include "frontend/pgm_reader.h"
#include "search/aisles.h"

namespace contextslam::search {
namespace {

const std::string kWorlds = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/";

// World bitmaps have row 0 at the top (largest y); raster rows grow with y.
GridRaster RasterizeWorld(const std::string& pgm) {
  const frontend::Result<frontend::GreyImage> image = frontend::ReadPgm(kWorlds + pgm);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().ToString());
  GridRaster raster;
  raster.resolution_m = 0.05;
  raster.origin = {0, 0};
  if (!image.ok()) return raster;
  const frontend::GreyImage& grey = image.value();
  raster.state = cv::Mat1b(grey.height, grey.width);
  for (int row = 0; row < grey.height; ++row) {
    for (int col = 0; col < grey.width; ++col) {
      raster.state(grey.height - 1 - row, col) = grey.At(col, row) < 128 ? kOccupied : kFree;
    }
  }
  return raster;
}

struct Sign {
  Eigen::Vector2d position_m;
  std::vector<std::string> texts;
};

std::vector<Sign> WorldSigns(const std::string& yaml) {
  std::vector<Sign> signs;
  for (const YAML::Node& node : YAML::LoadFile(kWorlds + yaml)["signs"]) {
    signs.push_back({{node["x"].as<double>(), node["y"].as<double>()}, node["texts"].as<std::vector<std::string>>()});
  }
  return signs;
}

std::vector<mapping::ContextLandmark> SignLandmarks(const std::vector<Sign>& signs) {
  std::vector<mapping::ContextLandmark> landmarks;
  for (const Sign& sign : signs) {
    for (const std::string& text : sign.texts) {
      mapping::ContextLandmark landmark;
      landmark.text = text;
      landmark.mean_m = sign.position_m;
      landmarks.push_back(landmark);
    }
  }
  return landmarks;
}

// Distance from 'p' to the segment a-b.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Each sign lies on exactly one aisle's centre line, and that aisle holds its texts (and no other
// sign's).
void ExpectOneAislePerSign(const std::vector<Aisle>& aisles, const std::vector<Sign>& signs) {
  for (const Sign& sign : signs) {
    int holding = 0;
    for (const Aisle& aisle : aisles) {
      if (DistanceToSegment(sign.position_m, aisle.entrance_a_m, aisle.entrance_b_m) > 0.15) continue;
      ++holding;
      EXPECT_EQ(aisle.texts, sign.texts) << "aisle " << aisle.id;
    }
    EXPECT_EQ(holding, 1) << "sign " << sign.texts.front();
  }
}

TEST(DetectAislesInWorlds, StoreLikeHasThreeAislesOfOnePointEightMetres) {
  const GridRaster raster = RasterizeWorld("store-like.pgm");
  const std::vector<Sign> signs = WorldSigns("store-like.yaml");
  const std::vector<Aisle> aisles = DetectAisles(raster, SignLandmarks(signs));
  ASSERT_EQ(aisles.size(), 3u);
  for (const Aisle& aisle : aisles) {
    EXPECT_NEAR(aisle.width_m, 1.8, 0.1);
    EXPECT_GT(aisle.length_m, 7.5);  // from the front area (or its passage) to the back wall
    EXPECT_LT(aisle.length_m, 9.5);
    EXPECT_NEAR(std::max(aisle.entrance_a_m.x(), aisle.entrance_b_m.x()), 9.95, 0.15);  // the dead end
  }
  ExpectOneAislePerSign(aisles, signs);
}

TEST(DetectAislesInWorlds, GroceryStoreHasThreeAislesOfTwoMetres) {
  const GridRaster raster = RasterizeWorld("grocery-store.pgm");
  const std::vector<Sign> signs = WorldSigns("grocery-store.yaml");
  const std::vector<Aisle> aisles = DetectAisles(raster, SignLandmarks(signs));
  ASSERT_EQ(aisles.size(), 3u);  // the 1 m back cross aisle and the front area are none
  for (const Aisle& aisle : aisles) {
    EXPECT_NEAR(aisle.width_m, 2.0, 0.1);
    EXPECT_NEAR(aisle.length_m, 7.9, 0.2);
    EXPECT_NEAR(aisle.entrance_a_m.x(), aisle.entrance_b_m.x(), 0.05);  // they run along y
  }
  ExpectOneAislePerSign(aisles, signs);
}

// The store as a SLAM map might show it: turned by 7 degrees, shelf faces only (unknown
// inside), gaps in the faces and people as specks in the aisles.
GridRaster NoisyTurnedStore(const GridRaster& store, std::mt19937* random) {
  GridRaster raster = store;
  cv::Mat1b faces = store.state.clone();
  cv::Mat1b eroded;
  cv::erode(store.state == kOccupied, eroded, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  faces.setTo(static_cast<std::uint8_t>(kUnknown), eroded);
  std::uniform_int_distribution<int> row(0, faces.rows - 1), col(0, faces.cols - 1);
  for (int i = 0; i < 40; ++i) {
    const cv::Point at(col(*random), row(*random));
    if (faces(at) == kOccupied) cv::circle(faces, at, 1, kUnknown, cv::FILLED);  // a gap
    if (faces(at) == kFree) cv::circle(faces, at, 1, kOccupied, cv::FILLED);     // a person's leg
  }
  const cv::Point2f centre(faces.cols / 2.0f, faces.rows / 2.0f);
  cv::Mat turn = cv::getRotationMatrix2D(centre, 7.0, 1.0);
  constexpr int kMargin = 40;  // cells around the store so that its corners stay in the raster
  turn.at<double>(0, 2) += kMargin;
  turn.at<double>(1, 2) += kMargin;
  cv::warpAffine(faces, raster.state, turn, faces.size() + cv::Size(2 * kMargin, 2 * kMargin), cv::INTER_NEAREST,
                 cv::BORDER_CONSTANT, kUnknown);
  return raster;
}

TEST(DetectAislesInWorlds, StoreLikeTurnedAndNoisyStillHasThreeAisles) {
  for (const unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    std::mt19937 random(seed);
    const GridRaster raster = NoisyTurnedStore(RasterizeWorld("store-like.pgm"), &random);
    const std::vector<Aisle> aisles = DetectAisles(raster, {});
    ASSERT_EQ(aisles.size(), 3u) << "seed " << seed;
    for (const Aisle& aisle : aisles) {
      EXPECT_NEAR(aisle.width_m, 1.8, 0.15) << "seed " << seed;
      EXPECT_GT(aisle.length_m, 7.5) << "seed " << seed;
      const Eigen::Vector2d along = (aisle.entrance_b_m - aisle.entrance_a_m).normalized();
      EXPECT_NEAR(std::abs(std::atan2(along.y(), along.x())), 7.0 * M_PI / 180.0, 1.0 * M_PI / 180.0)
          << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace contextslam::search
