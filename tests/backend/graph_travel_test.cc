#include "backend/graph_travel.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

TEST(GraphTravelTest, ALoopClosureShortensThePathToEverythingBeforeIt) {
  const std::vector<double> travel = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};  // keyframes 1 m apart
  LoopTies ties({{0, 3}, {3, 6}, {6, 9}}, travel.size());             // three submaps
  const std::vector<double> chain = ties.TravelFrom(travel, 9);
  ASSERT_EQ(chain.size(), 10u);
  EXPECT_DOUBLE_EQ(chain[9], 0.0);
  EXPECT_DOUBLE_EQ(chain[0], 9.0);
  EXPECT_DOUBLE_EQ(chain[5], 4.0);
  // Keyframe 8 closed a loop with the first submap: from 9, its keyframes 0-3 are 1 m away,
  // keyframe 4 min(5, 1 + 1) = 2 m and keyframe 5 min(4, 1 + 2) = 3 m. The submaps 8 merely
  // lies in tie nothing.
  ties.AddClosure(8, 0);
  const std::vector<double> looped = ties.TravelFrom(travel, 9);
  EXPECT_DOUBLE_EQ(looped[0], 1.0);
  EXPECT_DOUBLE_EQ(looped[3], 1.0);
  EXPECT_DOUBLE_EQ(looped[4], 2.0);
  EXPECT_DOUBLE_EQ(looped[5], 3.0);
  EXPECT_DOUBLE_EQ(looped[7], 2.0);
  // A second keyframe that closed a loop with the same submap is tied to the first.
  ties.AddClosure(7, 0);
  EXPECT_DOUBLE_EQ(ties.TravelFrom(travel, 9)[7], 1.0);
  // Asked from keyframe 6, the closures at 7 and 8 lie ahead and are not passed through.
  const std::vector<double> before = ties.TravelFrom(travel, 6);
  ASSERT_EQ(before.size(), 7u);
  EXPECT_DOUBLE_EQ(before[0], 6.0);
}

}  // namespace
}  // namespace contextslam::backend
