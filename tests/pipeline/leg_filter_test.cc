// A person standing in a corridor while the robot drives up to them: with leg detection on, the
// map has no obstacle where the person stood; with it off, it has.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/slam_session.h"
#include "tests/frontend/legs/synthetic_scan.h"

namespace contextslam::pipeline {
namespace {

using frontend::legs::testing::CastScan;
using frontend::legs::testing::Leg;
using frontend::legs::testing::Wall;

const Eigen::Vector2d kLegs[] = {{4.0, 0.15}, {4.0, -0.15}};

// The robot drives from x = 0 to 3 m along a corridor 2.4 m wide and 9 m long (walls at
// y = ±1.2) toward a person standing at x = 4 m; perfect odometry.
std::vector<frontend::SensorFrame> CorridorFrames() {
  std::vector<frontend::SensorFrame> frames;
  for (int k = 0; k <= 60; ++k) {
    const double x = 0.05 * k;
    auto shifted = [x](const Eigen::Vector2d& p) { return Eigen::Vector2d(p.x() - x, p.y()); };
    const std::vector<Wall> walls = {{shifted({-1.0, 1.2}), shifted({9.0, 1.2})},
                                     {shifted({-1.0, -1.2}), shifted({9.0, -1.2})},
                                     {shifted({9.0, -1.2}), shifted({9.0, 1.2})},
                                     {shifted({-1.0, -1.2}), shifted({-1.0, 1.2})}};
    frontend::SensorFrame frame;
    frame.timestamp_s = 0.1 * k;
    frame.scan = CastScan(walls, {{shifted(kLegs[0]), 0.06}, {shifted(kLegs[1]), 0.06}});
    frame.scan.timestamp_s = frame.timestamp_s;
    frame.odometry = {frame.timestamp_s, {x, 0.0, 0.0}, 0.5, 0.0};
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Occupied cells within 0.1 m of where the legs stood.
int OccupiedAtTheLegs(const mapping::OccupancyGrid& grid) {
  int occupied = 0;
  for (const Eigen::Vector2d& leg : kLegs) {
    for (double dx = -0.1; dx <= 0.1; dx += 0.025) {
      for (double dy = -0.1; dy <= 0.1; dy += 0.025) {
        const mapping::CellIndex cell = grid.WorldToCell(leg + Eigen::Vector2d(dx, dy));
        occupied += mapping::OccupancyGrid::IsHitAndPositive(grid.Cell(cell)) ? 1 : 0;
      }
    }
  }
  return occupied;
}

mapping::OccupancyGrid Map(Method method, bool legs) {
  SessionOptions options;
  options.method = method;
  options.config.legs.enabled = legs;
  options.config.rbpf.particles = 5;
  SlamSession session(options);
  for (const frontend::SensorFrame& frame : CorridorFrames()) session.AddFrame(frame);
  auto product = session.Finish();
  EXPECT_TRUE(product.ok()) << product.error().ToString();
  return product.ok() ? product.value().map.grid : mapping::OccupancyGrid(options.config.grid);
}

TEST(LegFilterTest, APersonInACorridorIsNotMappedWithLegDetectionOn) {
  for (const Method method : {Method::kOdometry, Method::kRbpf}) {
    SCOPED_TRACE(MethodName(method));
    const mapping::OccupancyGrid on = Map(method, true);
    const mapping::OccupancyGrid off = Map(method, false);
    EXPECT_GT(OccupiedAtTheLegs(off), 4);
    EXPECT_EQ(OccupiedAtTheLegs(on), 0);
    // The walls are still there.
    EXPECT_TRUE(mapping::OccupancyGrid::IsHitAndPositive(on.Cell(on.WorldToCell({2.0, 1.21}))));
  }
}

TEST(LegFilterTest, AMissingModelStopsTheSessionWithTheFileAndReason) {
  SessionOptions options;
  options.method = Method::kOdometry;
  options.config.legs.enabled = true;
  options.config.legs.model = "/nonexistent/legs.yml";
  SlamSession session(options);
  session.AddFrame(CorridorFrames().front());
  auto product = session.Finish();
  ASSERT_FALSE(product.ok());
  EXPECT_EQ(product.error().file, "/nonexistent/legs.yml");
  EXPECT_THAT(product.error().reason, ::testing::HasSubstr("not found"));
}

}  // namespace
}  // namespace contextslam::pipeline
