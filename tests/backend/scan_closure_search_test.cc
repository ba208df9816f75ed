// Which submaps a keyframe's scan is matched against.
#include "backend/scan_closure_search.h"

#include <gtest/gtest.h>

namespace contextslam::backend {
namespace {

// Keyframes every metre along x; submaps of five keyframes each (0-4, 4-8, ...), empty grids.
class ClosureCandidatesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (std::size_t k = 0; k < 40; ++k) {
      poses_.push_back(frontend::Pose2(static_cast<double>(k), 0.0, 0.0));
      travel_.push_back(static_cast<double>(k));
    }
    for (std::size_t first = 0; first + 4 < 40; first += 4) {
      Submap s;
      s.first_keyframe = first;
      s.last_keyframe = first + 4;
      submaps_.push_back(std::move(s));
    }
    options_.min_travel_m = 5.0;
    options_.search_radius_m = 2.0;
    options_.max_submaps_per_query = 2;
    options_.widen_after_m = 1000.0;  // no widening unless a test asks
  }

  std::vector<ClosureCandidate> At(std::size_t k, const frontend::Pose2& query) const {
    return FindClosureCandidates(submaps_, k, query, travel_, {}, options_, [&](std::size_t j) { return poses_[j]; });
  }

  std::vector<frontend::Pose2> poses_;
  std::vector<double> travel_;
  std::vector<Submap> submaps_;
  ScanLoopClosureOptions options_;
};

TEST_F(ClosureCandidatesTest, NearestEarlierSubmapsFirstAndNotTheRecentOnes) {
  // Keyframe 30, estimated back near x = 9 (a loop): submaps 4-8 and 8-12 hold keyframes within
  // 2 m; 28-32 and 24-28 are within the last 5 m of path and are skipped.
  const std::vector<ClosureCandidate> c = At(30, frontend::Pose2(9.5, 0.5, 0.0));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].submap, 2u);  // 8-12: keyframes 9 and 10 at 0.7 m
  EXPECT_EQ(c[1].submap, 1u);  // 4-8: keyframe 8 at 1.6 m
  EXPECT_EQ(c[0].drift_travel, 0.0);
}

TEST_F(ClosureCandidatesTest, NothingFarAwayAndAtMostTheAllowedNumber) {
  EXPECT_TRUE(At(30, frontend::Pose2(9.0, 5.0, 0.0)).empty()) << "5 m from every keyframe";
  options_.max_submaps_per_query = 1;
  EXPECT_EQ(At(30, frontend::Pose2(9.5, 0.5, 0.0)).size(), 1u);
}

TEST_F(ClosureCandidatesTest, AfterLongTravelTheWindowWidensAndSoDoesTheRadius) {
  options_.widen_after_m = 10.0;
  options_.drift_m_per_m = 0.05;
  options_.max_window_m = 3.0;
  options_.max_submaps_per_query = 10;
  // 2.6 m from keyframe 9: outside the 2 m radius, inside the one widened by the 1.2 m window
  // that 24 m of drift travel since submap 8-12 gives (2 + 1.2 - 0.3 m).
  const std::vector<ClosureCandidate> c = At(36, frontend::Pose2(9.0, 2.6, 0.0));
  ASSERT_FALSE(c.empty());
  EXPECT_GE(c[0].drift_travel, 10.0);
  options_.wide_keyframe_stride = 4;  // keyframe 37 is not one that may widen
  EXPECT_TRUE(At(37, frontend::Pose2(9.0, 2.6, 0.0)).empty());
}

// After a long excursion the nearest submaps are the recent past; a revisit that drift put far
// off comes in besides them when widened submaps are allowed, the longest drift first.
TEST_F(ClosureCandidatesTest, WidenedSubmapsCanComeBesideTheNearest) {
  options_.widen_after_m = 10.0;
  options_.drift_m_per_m = 0.5;
  options_.max_window_m = 30.0;
  options_.max_submaps_per_query = 1;
  // Keyframe 39 estimated at x = 20: the nearest submap allowed is 16-20 (keyframe 20 on it);
  // every earlier one lies within its widened radius, submap 0-4 with the longest drift.
  const frontend::Pose2 query(20.0, 0.0, 0.0);
  const std::vector<ClosureCandidate> nearest = At(39, query);
  ASSERT_EQ(nearest.size(), 1u);
  EXPECT_EQ(nearest[0].submap, 4u);
  options_.max_widened_submaps_per_query = 2;
  const std::vector<ClosureCandidate> c = At(39, query);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].submap, 4u);
  EXPECT_EQ(c[1].submap, 0u);  // 0-4: 35 m of drift travel since it
  EXPECT_EQ(c[2].submap, 1u);
  EXPECT_GT(c[1].drift_travel, c[2].drift_travel);
}

}  // namespace
}  // namespace contextslam::backend
