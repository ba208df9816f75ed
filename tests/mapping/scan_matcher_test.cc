#include "mapping/scan_matcher.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <Eigen/Eigenvalues>

#include "tests/testing/synthetic_room.h"

namespace contextslam::mapping {
namespace {

using frontend::LaserScan;
using frontend::Pose2;

using testing::RoomMap;
using testing::SyntheticScan;

// The pose to recover: not one of the mapping poses; its scan has its own noise.
const Pose2 kTruth(2.8, 1.8, 0.2);

// Tolerances. The map is good to well under a cell: walls are straight, so the mean hit points
// of their cells lie on them to within the 0.01 m range noise, and the matcher's last steps are
// 0.05 / 2⁵ ≈ 0.0016 m and rad. The score itself is the limit: it is not smooth below a cell.
// A beam counts only while its end point has an occupied cell within ±1 cell whose free cell
// (1.5 cells back along the beam) is not occupied, so a pose change that moves an end point
// into another cell adds or drops a whole beam, a step of 1 in a score of ~355 at the truth.
// A 0.01 m or 0.01 rad error changes the smooth part (Σ exp(−d²/0.05)) by only a few units,
// so a few beams flipping make the score's maximum lie up to about a quarter of the first step
// (0.05 / 4 = 0.0125 m or rad) from the truth: scanning the score of this scene in 0.0025 rad
// steps shows jumps of 3–4 units and a maximum 0.0125 rad off. Hence half a cell (0.025 m) and
// 0.02 rad; a matcher stuck a whole step (0.05 m / rad) away or at a wrong wall fails.
constexpr double kPositionToleranceM = 0.025;
constexpr double kHeadingToleranceRad = 0.02;

class ScanMatcherTest : public ::testing::Test {
 protected:
  ScanMatcherTest() : grid_(RoomMap()), matcher_(ScanMatcherOptions()) {
    scan_ = PrepareScan(SyntheticScan(kTruth, 0.01, 7), matcher_.options());
  }

  void ExpectRecovers(const Pose2& start) {
    const ScanMatch match = matcher_.Match(grid_, start, scan_);
    EXPECT_TRUE(match.ok);
    EXPECT_NEAR(match.pose.x_m, kTruth.x_m, kPositionToleranceM) << "from " << start.x_m << " " << start.y_m;
    EXPECT_NEAR(match.pose.y_m, kTruth.y_m, kPositionToleranceM) << "from " << start.x_m << " " << start.y_m;
    EXPECT_NEAR(frontend::NormalizeAngle(match.pose.theta_rad - kTruth.theta_rad), 0.0, kHeadingToleranceRad)
        << "from " << start.theta_rad;
    // The match can only climb: never worse than where it started.
    EXPECT_GE(match.score, matcher_.Score(grid_, start, scan_));
  }

  OccupancyGrid grid_;
  ScanMatcher matcher_;
  PreparedScan scan_;
};

TEST_F(ScanMatcherTest, PrepareScanKeepsEveryValidBeam) {
  // The room is closed: all 360 beams hit a wall within 12 m.
  EXPECT_EQ(scan_.beams, 360u);
  ASSERT_EQ(scan_.end_points.size(), 360u);
  EXPECT_NEAR(scan_.directions[0].x(), -1.0, 1e-12);  // first beam points backwards
}

TEST_F(ScanMatcherTest, MatchStaysAtTheTruthWhenStartedThere) { ExpectRecovers(kTruth); }

TEST_F(ScanMatcherTest, MatchRecoversTheTruthWhenStartedOffByThirtyCentimetresAndATenthRadian) {
  ExpectRecovers(Pose2(kTruth.x_m + 0.3, kTruth.y_m, kTruth.theta_rad + 0.1));
}

TEST_F(ScanMatcherTest, MatchRecoversTheTruthFromOtherNearbyStarts) {
  ExpectRecovers(Pose2(kTruth.x_m - 0.15, kTruth.y_m + 0.15, kTruth.theta_rad - 0.05));
  ExpectRecovers(Pose2(kTruth.x_m, kTruth.y_m - 0.2, kTruth.theta_rad + 0.05));
  ExpectRecovers(Pose2(kTruth.x_m + 0.1, kTruth.y_m + 0.1, kTruth.theta_rad));
}

TEST_F(ScanMatcherTest, MatchFailsWhenTheScanIsFarFromAnythingMapped) {
  // 100 m away every end point falls in a tile that was never written: score 0, which is not
  // above the default min_score of 0.
  ASSERT_EQ(ScanMatcherOptions().min_score, 0.0);
  const ScanMatch match = matcher_.Match(grid_, Pose2(100.0, 100.0, 0.2), scan_);
  EXPECT_FALSE(match.ok);
  EXPECT_EQ(match.score, 0.0);
}

TEST_F(ScanMatcherTest, ScoreIsMaximalNearTheTruth) {
  // At the truth nearly every beam ends within a few millimetres of a mean hit point, each
  // term exp(−d²/0.05) ≈ 1: the score is close to the beam count.
  const double at_truth = matcher_.Score(grid_, kTruth, scan_);
  EXPECT_GT(at_truth, 0.9 * static_cast<double>(scan_.beams));
  // Any pose at least one cell (or 0.05 rad) away scores lower.
  for (const double dx : {-0.1, -0.05, 0.0, 0.05, 0.1}) {
    for (const double dy : {-0.1, -0.05, 0.0, 0.05, 0.1}) {
      for (const double dt : {-0.05, 0.0, 0.05}) {
        if (dx == 0.0 && dy == 0.0 && dt == 0.0) continue;
        const Pose2 off(kTruth.x_m + dx, kTruth.y_m + dy, kTruth.theta_rad + dt);
        EXPECT_LT(matcher_.Score(grid_, off, scan_), at_truth) << dx << " " << dy << " " << dt;
      }
    }
  }
  // The log-likelihood peaks there too.
  const double log_likelihood = matcher_.LogLikelihood(grid_, kTruth, scan_);
  EXPECT_GT(log_likelihood,
            matcher_.LogLikelihood(grid_, Pose2(kTruth.x_m + 0.05, kTruth.y_m, kTruth.theta_rad), scan_));
  EXPECT_GT(log_likelihood,
            matcher_.LogLikelihood(grid_, Pose2(kTruth.x_m, kTruth.y_m, kTruth.theta_rad + 0.05), scan_));
}

TEST_F(ScanMatcherTest, OdometryReliabilitiesHoldTheMatchNearItsStart) {
  const Pose2 start(kTruth.x_m + 0.1, kTruth.y_m, kTruth.theta_rad + 0.1);
  ScanMatcherOptions options;
  options.linear_odometry_reliability = 1000.0;  // 0.05 m costs 92 % of the score
  const ScanMatch held = ScanMatcher(options).Match(grid_, start, scan_);
  EXPECT_LT(std::hypot(held.pose.x_m - start.x_m, held.pose.y_m - start.y_m), 0.02);
  // The heading is free and still found.
  EXPECT_NEAR(frontend::NormalizeAngle(held.pose.theta_rad - kTruth.theta_rad), 0.0, 0.05);
  // The score returned is the map's score times the gain, exp(−1000 d²).
  const double d2 = std::pow(held.pose.x_m - start.x_m, 2) + std::pow(held.pose.y_m - start.y_m, 2);
  EXPECT_NEAR(held.score, matcher_.Score(grid_, held.pose, scan_) * std::exp(-1000.0 * d2), 1e-9 * held.score);

  options.linear_odometry_reliability = 0.0;
  options.angular_odometry_reliability = 1000.0;  // 0.05 rad costs 92 %
  const ScanMatch turned = ScanMatcher(options).Match(grid_, start, scan_);
  EXPECT_LT(std::abs(frontend::NormalizeAngle(turned.pose.theta_rad - start.theta_rad)), 0.02);
}

// GMapping's score written out plainly, in metres, cell by cell through the grid's public
// reads: the matcher's tile-and-bit fast path must give the same sum.
double ReferenceScore(const OccupancyGrid& grid, const Pose2& pose, const PreparedScan& scan, double sigma) {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  double score = 0.0;
  for (std::size_t b = 0; b < scan.beams; ++b) {
    const Eigen::Vector2d& p = scan.end_points[b];
    const Eigen::Vector2d& d = scan.directions[b];
    const Eigen::Vector2d hit(pose.x_m + c * p.x() - s * p.y(), pose.y_m + s * p.x() + c * p.y());
    const Eigen::Vector2d direction(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const CellIndex hit_cell = grid.WorldToCell(hit);
    const CellIndex free_cell = grid.WorldToCell(hit - std::sqrt(2.0) * grid.resolution() * direction);
    double best = std::numeric_limits<double>::infinity();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex cell{hit_cell.x + dx, hit_cell.y + dy};
        const GridCell& content = grid.Cell(cell);
        auto occupied = [](const GridCell& c) { return c.hits != 0 && c.log_odds > 0.0f; };
        if (!occupied(content)) continue;
        if (occupied(grid.Cell({cell.x + free_cell.x - hit_cell.x, cell.y + free_cell.y - hit_cell.y}))) continue;
        best = std::min(best, (hit - grid.MeanHitPoint(cell, content)).squaredNorm());
      }
    }
    if (std::isfinite(best)) score += std::exp(-best / sigma);
  }
  return score;
}

TEST_F(ScanMatcherTest, ScoreIsGMappingsKernelSearch) {
  // Cells with positive log-odds but no hit are not occupied, neither as candidates nor as free
  // cells: mark some along the walls' inside.
  OccupancyGrid grid = grid_;
  for (int x = 0; x < 100; x += 3) grid.AddLogOdds({x, 3}, 2.0f);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (int i = 0; i < 200; ++i) {
    const Pose2 pose(kTruth.x_m + offset(rng), kTruth.y_m + offset(rng), kTruth.theta_rad + offset(rng));
    const double expected = ReferenceScore(grid, pose, scan_, matcher_.options().score_sigma);
    EXPECT_NEAR(matcher_.Score(grid, pose, scan_), expected, 1e-9 * expected) << i;
  }
}

TEST_F(ScanMatcherTest, ScoringTheMovesInParallelChangesNothing) {
  tbb::task_arena two_threads(2);
  for (const Pose2& start : {kTruth, Pose2(kTruth.x_m + 0.3, kTruth.y_m, kTruth.theta_rad + 0.1),
                             Pose2(kTruth.x_m - 0.15, kTruth.y_m + 0.15, kTruth.theta_rad - 0.05)}) {
    const ScanMatch sequential = matcher_.Match(grid_, start, scan_);
    ScanMatch parallel;
    two_threads.execute([&] { parallel = matcher_.Match(grid_, start, scan_, true); });
    EXPECT_EQ(parallel.pose.x_m, sequential.pose.x_m);
    EXPECT_EQ(parallel.pose.y_m, sequential.pose.y_m);
    EXPECT_EQ(parallel.pose.theta_rad, sequential.pose.theta_rad);
    EXPECT_EQ(parallel.score, sequential.score);
  }
}

// A hall 6 m wide and 200 m long, whose ends no 12 m beam reaches: a scan fixes the robot across
// it and in heading, and says nothing about where along it. (Its walls are 3 m away: between
// beams 1° apart a centimetre of range noise turns a surface normal by about 6°, so the scan's
// SurfaceNormalSpread shows what it is; at 1 m they turn by tens of degrees.)
std::vector<testing::Segment> Corridor() { return {{{-100.0, 0.0}, {100.0, 0.0}}, {{-100.0, 6.0}, {100.0, 6.0}}}; }

LaserScan CorridorScan(const Pose2& pose, std::uint64_t seed) {
  return testing::SyntheticScanAmong(Corridor(), pose, 0.01, seed);
}

TEST(ScanMatcherCorridorTest, AScanThatFixesOnlyTheCrossDirectionDoesNotSlideAlongTheCorridor) {
  OccupancyGrid grid;
  for (int i = -20; i <= 20; ++i) {
    const Pose2 pose(0.5 * i, 3.0, 0.0);
    InsertScan(pose, CorridorScan(pose, 1000 + static_cast<std::uint64_t>(i + 20)), {}, &grid);
  }
  const ScanMatcher matcher{ScanMatcherOptions()};
  const Pose2 truth(0.3, 3.1, 0.05);
  const PreparedScan scan = PrepareScan(CorridorScan(truth, 7), matcher.options());
  // Started where the odometry says, 0.2 m ahead of the truth (which no scan can tell) and off
  // across and in heading (which it can): across and heading come back, along stays.
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scan.surface_spread).eigenvalues()(0),
            matcher.options().min_surface_spread);
  for (const Pose2& start : {truth, Pose2(0.5, 3.0, 0.0), Pose2(0.1, 3.2, 0.1)}) {
    const ScanMatch match = matcher.Match(grid, start, scan);
    ASSERT_TRUE(match.ok);
    // A cell across: the walls 3 m away are hit mostly at a slant, and fewer beams fix y than in
    // the room above.
    EXPECT_NEAR(match.pose.y_m, truth.y_m, 0.05) << "from " << start.x_m << " " << start.y_m;
    EXPECT_NEAR(match.pose.theta_rad, truth.theta_rad, kHeadingToleranceRad) << "from " << start.theta_rad;
    EXPECT_NEAR(match.pose.x_m, start.x_m, kPositionToleranceM) << "slid along the corridor from " << start.x_m;
  }
}

TEST(PrepareScanTest, DropsTheBeamsBelowTheStaticWeightThatInsertionDrops) {
  LaserScan scan;
  scan.ranges_m = {1.0f, 1.0f, 1.0f};
  scan.angle_increment_rad = 0.1;
  scan.range_max_m = 10.0;
  scan.static_weights = {1.0f, 0.4f, 0.1f};  // the last two beams hit a moving person, in part
  ScanMatcherOptions options;
  options.min_beam_spacing_rad = 0.0;
  EXPECT_DOUBLE_EQ(options.min_static_weight, ScanInsertionOptions{}.min_static_weight);
  EXPECT_EQ(PrepareScan(scan, options).beams, 1u);  // the default 0.5
  options.min_static_weight = 0.3;
  EXPECT_EQ(PrepareScan(scan, options).beams, 2u);
  options.min_static_weight = 0.0;
  EXPECT_EQ(PrepareScan(scan, options).beams, 3u);
}

}  // namespace
}  // namespace contextslam::mapping
