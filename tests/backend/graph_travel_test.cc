#include "backend/graph_travel.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

TEST(GraphTravelTest, ALoopClosureShortensThePathToEverythingBeforeIt) {
  const std::vector<double> travel = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};  // keyframes 1 m apart
  std::vector<std::vector<std::size_t>> links(travel.size());
  const std::vector<double> chain = TravelAlongGraph(travel, links, 9);
  ASSERT_EQ(chain.size(), 10u);
  EXPECT_DOUBLE_EQ(chain[9], 0.0);
  EXPECT_DOUBLE_EQ(chain[0], 9.0);
  EXPECT_DOUBLE_EQ(chain[5], 4.0);
  // Keyframe 8 closed a loop with keyframe 2: from 9, keyframe 0 is 1 + 2 m away, keyframe 5
  // min(4, 1 + 3) = 4 m and keyframe 4 min(5, 1 + 2) = 3 m.
  links[8].push_back(2);
  links[2].push_back(8);
  const std::vector<double> looped = TravelAlongGraph(travel, links, 9);
  EXPECT_DOUBLE_EQ(looped[0], 3.0);
  EXPECT_DOUBLE_EQ(looped[2], 1.0);
  EXPECT_DOUBLE_EQ(looped[4], 3.0);
  EXPECT_DOUBLE_EQ(looped[5], 4.0);
  // Asked from keyframe 7, the closure at 8 lies ahead and is not passed through.
  const std::vector<double> before = TravelAlongGraph(travel, links, 7);
  ASSERT_EQ(before.size(), 8u);
  EXPECT_DOUBLE_EQ(before[0], 7.0);
}

}  // namespace
}  // namespace contextslam::backend
