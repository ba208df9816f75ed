#include "search/aisles.h"

#include <gtest/gtest.h>

#include "tests/search/raster_drawing.h"

namespace contextslam::search {
namespace {

using testing::Fill;
using testing::MakeRaster;

constexpr double kCell = 0.05;

mapping::ContextLandmark Landmark(const std::string& text, double x, double y) {
  mapping::ContextLandmark landmark;
  landmark.text = text;
  landmark.mean_m = {x, y};
  return landmark;
}

// A store in miniature: an open front area (columns 5-59) and, off it, two aisles running
// along x from column 60 to a back wall at column 240. Shelves are 8 cells thick; the aisles
// are 36 cells (1.8 m) wide: rows 18-53 (the lower aisle) and 62-97 (the upper one).
GridRaster TwoAisleStore() {
  GridRaster raster = MakeRaster(120, 260, kUnknown);
  Fill(&raster, 0, 120, 0, 255, kOccupied);
  Fill(&raster, 5, 115, 5, 240, kFree);
  for (int shelf_row : {10, 54, 98}) Fill(&raster, shelf_row, shelf_row + 8, 60, 240, kOccupied);
  Fill(&raster, 5, 10, 60, 240, kUnknown);     // behind the lowest shelf: not seen
  Fill(&raster, 106, 115, 60, 240, kUnknown);  // behind the highest one
  return raster;
}

// The centre line of the upper aisle is between rows 79 and 80: y = 80 cells.
constexpr double kUpperAisleY = 80 * kCell;
constexpr double kLowerAisleY = 36 * kCell;

TEST(DetectAisles, FindsTheAislesWithTheirWidthLengthAndEntrances) {
  const GridRaster raster = TwoAisleStore();
  const std::vector<Aisle> aisles = DetectAisles(raster, {});
  ASSERT_EQ(aisles.size(), 2u);
  const Aisle& lower = aisles[0];
  const Aisle& upper = aisles[1];
  EXPECT_NEAR(upper.width_m, 1.8, 1.5 * kCell);
  EXPECT_NEAR(upper.length_m, 9.0, 2 * kCell);
  const Eigen::Vector2d front =
      upper.entrance_a_m.x() < upper.entrance_b_m.x() ? upper.entrance_a_m : upper.entrance_b_m;
  const Eigen::Vector2d back =
      upper.entrance_a_m.x() < upper.entrance_b_m.x() ? upper.entrance_b_m : upper.entrance_a_m;
  EXPECT_NEAR(front.x(), 60 * kCell, 2 * kCell);
  EXPECT_NEAR(back.x(), 240 * kCell, 2 * kCell);
  EXPECT_NEAR(front.y(), kUpperAisleY, kCell);
  EXPECT_NEAR(back.y(), kUpperAisleY, kCell);
  EXPECT_NEAR((lower.entrance_a_m.y() + lower.entrance_b_m.y()) / 2.0, kLowerAisleY, kCell);
  EXPECT_NEAR(lower.width_m, 1.8, 1.5 * kCell);
  EXPECT_EQ(upper.polygon_m.size(), 4u);
  EXPECT_EQ(lower.id, 0);
  EXPECT_EQ(upper.id, 1);
}

TEST(DetectAisles, AttachesTheLandmarksWithinHalfTheMinimumWidth) {
  const GridRaster raster = TwoAisleStore();
  const std::vector<mapping::ContextLandmark> landmarks = {
      Landmark("TEA", 7.5, kUpperAisleY),           // a sign over the aisle's middle
      Landmark("COFFEE", 7.5, kUpperAisleY + 0.1),  // another line of it
      Landmark("SALE", 5.0, 2.9),                   // on the shelf between the aisles, 0.2 m from each
      Landmark("PASTA", 7.5, kLowerAisleY),         // the other aisle's sign
      Landmark("EXIT", 0.3, 3.0),                   // in the open front area
  };
  AisleOptions options;
  options.w_min_m = 1.0;
  const std::vector<Aisle> aisles = DetectAisles(raster, landmarks, options);
  ASSERT_EQ(aisles.size(), 2u);
  const Aisle& upper = aisles[1];
  EXPECT_EQ(upper.landmarks, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(upper.texts, (std::vector<std::string>{"TEA", "COFFEE", "SALE"}));
  EXPECT_EQ(aisles[0].texts, (std::vector<std::string>{"SALE", "PASTA"}));  // SALE's shelf borders both
}

TEST(DetectAisles, ToleratesANoisyMap) {
  GridRaster raster = TwoAisleStore();
  // Shelves seen only at their faces, two cells thick, unknown inside.
  Fill(&raster, 56, 60, 62, 238, kUnknown);
  Fill(&raster, 100, 106, 62, 238, kUnknown);
  // Gaps in the faces, people and specks in the aisles.
  Fill(&raster, 60, 62, 100, 103, kUnknown);
  Fill(&raster, 98, 100, 150, 154, kUnknown);
  Fill(&raster, 70, 73, 120, 123, kOccupied);
  Fill(&raster, 85, 87, 180, 182, kOccupied);
  Fill(&raster, 30, 32, 90, 93, kUnknown);
  const std::vector<Aisle> aisles = DetectAisles(raster, {});
  ASSERT_EQ(aisles.size(), 2u);
  for (const Aisle& aisle : aisles) {
    EXPECT_NEAR(aisle.width_m, 1.8, 3 * kCell);
    EXPECT_NEAR(aisle.length_m, 9.0, 4 * kCell);
  }
}

TEST(DetectAisles, OpenAreasAndWideOrNarrowCorridorsAreNoAisles) {
  GridRaster raster = MakeRaster(230, 300, kOccupied);
  Fill(&raster, 10, 130, 10, 130, kFree);   // a 6 x 6 m room
  Fill(&raster, 140, 210, 10, 290, kFree);  // a 3.5 m wide corridor, 14 m long
  Fill(&raster, 40, 52, 140, 290, kFree);   // a 0.6 m wide one
  Fill(&raster, 60, 130, 140, 290, kFree);  // and the room it leads to
  Fill(&raster, 40, 200, 130, 140, kFree);  // joining them
  EXPECT_TRUE(DetectAisles(raster, {}).empty());
}

TEST(DetectAisles, AShortCorridorIsNoAisle) {
  GridRaster raster = MakeRaster(100, 100, kOccupied);
  Fill(&raster, 10, 90, 10, 40, kFree);
  Fill(&raster, 40, 76, 40, 90, kFree);  // 1.8 m wide but only 2.5 m long
  EXPECT_TRUE(DetectAisles(raster, {}).empty());
}

TEST(AisleTracker, KeepsIdsAsTheMapGrows) {
  GridRaster half = TwoAisleStore();
  Fill(&half, 5, 115, 140, 260, kUnknown);  // only 4 m of the aisles seen
  Fill(&half, 5, 54, 5, 240, kUnknown);     // and nothing of the lower aisle
  AisleTracker tracker;
  const std::vector<Aisle> first = tracker.Update(half, {});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].id, 0);
  EXPECT_NEAR(first[0].length_m, 4.0, 4 * kCell);
  EXPECT_NEAR((first[0].entrance_a_m.y() + first[0].entrance_b_m.y()) / 2.0, kUpperAisleY, kCell);

  const std::vector<Aisle> second = tracker.Update(TwoAisleStore(), {});
  ASSERT_EQ(second.size(), 2u);
  for (const Aisle& aisle : second) {
    const double y = (aisle.entrance_a_m.y() + aisle.entrance_b_m.y()) / 2.0;
    EXPECT_EQ(aisle.id, std::abs(y - kUpperAisleY) < 0.1 ? 0 : 1);  // the upper aisle was found first
    EXPECT_NEAR(aisle.length_m, 9.0, 2 * kCell);
  }
  // Lost for a detection (an empty map) and found again: the same ids.
  EXPECT_TRUE(tracker.Update(MakeRaster(10, 10, kUnknown), {}).empty());
  const std::vector<Aisle> third = tracker.Update(TwoAisleStore(), {});
  ASSERT_EQ(third.size(), 2u);
  EXPECT_EQ(third[0].id + third[1].id, 1);
  EXPECT_NE(third[0].id, third[1].id);
}

TEST(AisleTracker, AnAisleSeenInPiecesKeepsItsIdAndGetsItBackWhenSeenWhole) {
  AisleTracker tracker;
  const std::vector<Aisle> whole = tracker.Update(TwoAisleStore(), {});
  ASSERT_EQ(whole.size(), 2u);
  const int upper_id = whole[1].id;
  // A patch not yet seen across the upper aisle splits it: 3.5 m and 4.75 m pieces, the shorter
  // at the front.
  GridRaster split = TwoAisleStore();
  Fill(&split, 62, 98, 130, 145, kUnknown);
  const std::vector<Aisle> pieces = tracker.Update(split, {});
  const Aisle* longer = nullptr;
  int upper_pieces = 0;
  for (const Aisle& aisle : pieces) {
    if (std::abs((aisle.entrance_a_m.y() + aisle.entrance_b_m.y()) / 2.0 - kUpperAisleY) > 0.1) continue;
    ++upper_pieces;
    if (longer == nullptr || aisle.length_m > longer->length_m) longer = &aisle;
  }
  ASSERT_EQ(upper_pieces, 2);
  EXPECT_EQ(longer->id, upper_id);  // the larger piece, whatever the detection's order
  // Seen whole again, it overlaps its remembered extent more than the smaller piece's.
  const std::vector<Aisle> again = tracker.Update(TwoAisleStore(), {});
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].id, upper_id);
  EXPECT_EQ(again[0].id, whole[0].id);
}

}  // namespace
}  // namespace contextslam::search
