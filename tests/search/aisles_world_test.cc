// Aisle detection on the walls of the simulated stores in eval/worlds: the bitmap rasterised as a
// perfect map (dark pixels occupied, the rest free) with each sign's texts as landmarks at the
// sign.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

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

}  // namespace
}  // namespace contextslam::search
