#include "mapping/grid_image.h"

#include <gtest/gtest.h>

namespace contextslam::mapping {
namespace {

TEST(GridImageTest, ClassifiesCellsAndPlacesTheOriginAtTheBottomLeft) {
  OccupancyGrid grid;              // 0.05 m
  grid.AddLogOdds({2, 3}, 3.0f);   // p = 0.95: occupied
  grid.AddLogOdds({4, 3}, -3.0f);  // p = 0.05: free
  grid.AddLogOdds({2, 5}, 0.1f);   // p = 0.52: unknown
  GridImageOptions options;
  options.margin_cells = 1;
  const GridImage image = RenderGridImage(grid, options);
  // Known cells span x 2..4, y 3..5; with the margin 1..5 × 2..6.
  ASSERT_EQ(image.width, 5);
  ASSERT_EQ(image.height, 5);
  EXPECT_NEAR(image.origin_m.x(), 0.05, 1e-12);
  EXPECT_NEAR(image.origin_m.y(), 0.10, 1e-12);
  // Row 0 is the top (y = 6); cell (2, 3) is column 1, row 3.
  EXPECT_EQ(image.At(1, 3), GridImage::kOccupied);
  EXPECT_EQ(image.At(3, 3), GridImage::kFree);
  EXPECT_EQ(image.At(1, 1), GridImage::kUnknown);
  EXPECT_EQ(image.At(0, 0), GridImage::kUnknown);
  // The world centre of cell (2, 3) lands inside that pixel.
  const Eigen::Vector2d pixel = image.WorldToPixel(grid.CellCenter({2, 3}));
  EXPECT_NEAR(pixel.x(), 1.5, 1e-9);
  EXPECT_NEAR(pixel.y(), 3.5, 1e-9);
}

TEST(GridImageTest, PgmAndYamlFollowMapServer) {
  OccupancyGrid grid;
  grid.AddLogOdds({0, 0}, 3.0f);
  GridImageOptions options;
  options.margin_cells = 0;
  const GridImage image = RenderGridImage(grid, options);
  const std::string pgm = FormatPgm(image);
  EXPECT_EQ(pgm.rfind("P5\n", 0), 0u);
  EXPECT_NE(pgm.find("\n1 1\n255\n"), std::string::npos);
  EXPECT_EQ(static_cast<unsigned char>(pgm.back()), GridImage::kOccupied);
  const std::string yaml = FormatMapYaml(image, "map.pgm", options);
  EXPECT_NE(yaml.find("image: map.pgm\n"), std::string::npos);
  EXPECT_NE(yaml.find("resolution: 0.05\n"), std::string::npos);
  EXPECT_NE(yaml.find("origin: [0.000000, 0.000000, 0.0]\n"), std::string::npos);
  EXPECT_NE(yaml.find("negate: 0\n"), std::string::npos);
  EXPECT_NE(yaml.find("occupied_thresh: 0.65\n"), std::string::npos);
  EXPECT_NE(yaml.find("free_thresh: 0.196\n"), std::string::npos);
}

}  // namespace
}  // namespace contextslam::mapping
