// Planning time across a 10 x 7 m store at 5 cm (200 x 150 cells): outer walls and four rows
// of shelves, from one corner to the opposite one, for each planner.
#include <string>

#include <benchmark/benchmark.h>

#include "search/path_planner.h"

namespace contextslam::search {
namespace {

TraversabilityMap StoreMap() {
  GridRaster raster;
  raster.resolution_m = 0.05;
  raster.origin = {0, 0};
  raster.state = cv::Mat1b(150, 200, static_cast<std::uint8_t>(kFree));
  raster.state.row(0).setTo(kOccupied);
  raster.state.row(149).setTo(kOccupied);
  raster.state.col(0).setTo(kOccupied);
  raster.state.col(199).setTo(kOccupied);
  // Shelves 0.6 m deep, 1.2 m apart, leaving 1.2 m at each end of the store.
  for (int shelf = 0; shelf < 4; ++shelf) {
    const int row = 24 + shelf * 36;
    raster.state(cv::Rect(24, row, 152, 12)).setTo(kOccupied);
  }
  return TraversabilityMap(raster);
}

void BM_PlanAcrossStore(benchmark::State& state, const std::string& planner) {
  const TraversabilityMap map = StoreMap();
  PlannerOptions options;
  options.planner = planner;
  std::size_t waypoints = 0;
  for (auto _ : state) {
    const auto path = PlanPath(map, {0.6, 0.6}, {9.4, 6.4}, options);
    if (!path) state.SkipWithError("no path");
    waypoints = path ? path->size() : 0;
    benchmark::DoNotOptimize(waypoints);
  }
  state.counters["waypoints"] = static_cast<double>(waypoints);
}

BENCHMARK_CAPTURE(BM_PlanAcrossStore, informed_rrtstar, std::string("informed-rrtstar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanAcrossStore, rrtstar, std::string("rrtstar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanAcrossStore, prmstar, std::string("prmstar"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace contextslam::search

BENCHMARK_MAIN();
