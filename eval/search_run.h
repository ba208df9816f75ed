#pragma once

// A product search in a simulated store, closed loop: the robot (search/search_robot.h) acts in
// the world (eval/closed_loop_world.h) one control cycle per scan, until it is done or out of
// time. The evaluation (collisions, the truth of where products are) reads the simulator;
// the robot never does.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/closed_loop_world.h"
#include "eval/world.h"
#include "frontend/carmen_log.h"
#include "search/search_robot.h"

namespace contextslam::eval {

struct SearchRunOptions {
  search::SearchRobotOptions robot;
  ClosedLoopOptions world;
  double max_time_s = 1800.0;  // robot time after which the search is stopped unfinished
  // What the robot reads of the product tags in view at the end of each step; empty: the
  // product camera's sightings as they are (eval/tag_camera.h reads them from pictures).
  std::function<std::vector<search::TagSighting>(const ClosedLoopWorld& world,
                                                 const std::vector<ProductSighting>& in_view)>
      read_tags;
  // Called once a second of robot time with the robot (for frames of a video); may be empty.
  std::function<void(double time_s, search::SearchRobot& robot, const ClosedLoopWorld& world)> every_second;
};

struct SearchRun {
  std::vector<search::ProductOutcome> products;
  std::vector<search::Transition> transitions;
  std::vector<search::AisleSearch> searches;
  std::vector<search::Aisle> aisles;
  std::vector<frontend::StampedPose> driven;  // the robot's estimate
  std::vector<frontend::StampedPose> truth;   // where it really drove, per cycle
  std::vector<std::string> matched_texts;
  std::vector<double> cycle_seconds;
  std::vector<search::RobotEvent> events;
  int collisions = 0;
  std::vector<frontend::StampedPose> collision_poses;  // the true pose at the end of each step with a contact
  int people = 0;                                      // walking in the world
  double max_time_s = 0.0;                             // the limit it ran under
  int plans = 0;
  int failed_plans = 0;
  std::size_t tags_read = 0;  // sightings SearchRunOptions::read_tags gave (0 without it)
  double time_s = 0.0;        // robot time at the end
  double distance_m = 0.0;    // driven, true
  double wall_s = 0.0;        // wall time of the whole run
  bool finished = false;      // the robot ended the search itself (else: out of time)
  bool returned_home = false;
  frontend::CarmenLog log;        // the whole run, with TRUEPOS
  pipeline::SessionSnapshot map;  // the robot's final map
};

// The options of a search in 'world' as the robot would be set up for it: its radius and top
// speed, the fused online session with leg filtering, 'strategy', and 'seed' for the world's
// noise and the robot's own randomness; 'people' as in ClosedLoopOptions.
SearchRunOptions DefaultSearchOptions(const World& world, search::SearchStrategy strategy, std::uint64_t seed,
                                      std::optional<int> people);

SearchRun RunSearch(const World& world, const search::ProductCatalog& catalog, const std::vector<std::string>& products,
                    const SearchRunOptions& options);

// search.json: products (found, attempts, time), totals, transitions, searches, collisions and
// compute per cycle (median, p99, max).
nlohmann::json SearchRunJson(const SearchRun& run, const std::string& world, const std::string& strategy,
                             std::uint64_t seed);

// "tea: found, 1 attempt, 42.3 s" per product, then the total.
std::string SearchRunText(const SearchRun& run);

}  // namespace contextslam::eval
