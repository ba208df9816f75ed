#include "eval/search_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "eval/statistics.h"

namespace contextslam::eval {
namespace {

std::vector<search::TagSighting> Tags(const std::vector<ProductSighting>& sightings) {
  std::vector<search::TagSighting> tags;
  for (const ProductSighting& s : sightings) tags.push_back({s.tag, s.position_m});
  return tags;
}

// Of the cycle times in milliseconds; 0 for none.
double CycleMs(const std::vector<double>& seconds, double q) {
  return seconds.empty() ? 0.0 : 1e3 * Quantile(seconds, q);
}

}  // namespace

SearchRunOptions DefaultSearchOptions(const World& world, search::SearchStrategy strategy, std::uint64_t seed,
                                      std::optional<int> people) {
  SearchRunOptions options;
  search::SearchRobotOptions& robot = options.robot;
  robot.session.method = pipeline::Method::kFused;
  robot.session.seed = seed;
  robot.session.config.legs.enabled = true;  // people walk in stores
  robot.deliberation.strategy = strategy;
  robot.traversability.robot_radius_m = world.robot.radius_m;
  robot.follower.robot_radius_m = world.robot.radius_m;
  robot.follower.max_speed_mps = world.robot.speed_mps;
  robot.planner.seed = static_cast<std::uint32_t>(seed) + 1;
  options.world.seed = seed;
  options.world.people = people;
  return options;
}

SearchRun RunSearch(const World& world, const search::ProductCatalog& catalog, const std::vector<std::string>& products,
                    const SearchRunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ClosedLoopWorld sim(world, options.world);
  search::SearchRobot robot(options.robot, catalog, products);
  SearchRun run;
  // One control cycle per scan period: the robot gets the scan of the step, decides, and its
  // command holds until the next cycle.
  const double cycle_s = 1.0 / world.sensors.lidar.rate_hz;
  search::VelocityCommand command;
  double next_second = 0.0;
  while (sim.time_s() < options.max_time_s) {
    const StepSensors sensors = sim.Step(command.v_mps, command.w_radps, cycle_s);
    const std::vector<search::TagSighting> tags =
        options.read_tags ? options.read_tags(sim, sensors.products) : Tags(sensors.products);
    if (options.read_tags) run.tags_read += tags.size();
    if (sensors.frames.empty()) {
      command = robot.Update(sim.time_s(), nullptr, tags);
    } else {
      for (const frontend::SensorFrame& frame : sensors.frames) command = robot.Update(frame.timestamp_s, &frame, tags);
    }
    run.truth.push_back({sim.time_s(), sim.true_pose()});
    if (sensors.collided) run.collision_poses.push_back(run.truth.back());
    if (options.every_second && sim.time_s() + 1e-9 >= next_second) {
      options.every_second(sim.time_s(), robot, sim);
      next_second += 1.0;
    }
    if (robot.Done()) {
      run.finished = true;
      break;
    }
  }
  run.products = robot.products();
  run.transitions = robot.transitions();
  run.searches = robot.searches();
  run.aisles = robot.aisles();
  run.driven = robot.driven();
  run.matched_texts = robot.MatchedTexts();
  run.cycle_seconds = robot.cycle_seconds();
  run.events = robot.events();
  run.plans = robot.plans();
  run.failed_plans = robot.failed_plans();
  run.collisions = sim.collisions();
  run.people = static_cast<int>(sim.people());
  run.max_time_s = options.max_time_s;
  run.time_s = sim.time_s();
  run.distance_m = sim.distance_m();
  run.returned_home = (sim.true_pose().Translation() - world.robot.home_m).norm() <= 0.5;
  run.log = sim.log();
  run.map = robot.session().Snapshot();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

nlohmann::json SearchRunJson(const SearchRun& run, const std::string& world, const std::string& strategy,
                             std::uint64_t seed) {
  nlohmann::json j;
  j["world"] = world;
  j["strategy"] = strategy;
  j["seed"] = seed;
  j["people"] = run.people;
  j["max_time_s"] = run.max_time_s;
  j["finished"] = run.finished;
  j["returned_home"] = run.returned_home;
  j["time_s"] = run.time_s;
  j["distance_m"] = run.distance_m;
  j["collisions"] = run.collisions;
  nlohmann::json& contacts = j["collision_poses"] = nlohmann::json::array();
  for (const frontend::StampedPose& c : run.collision_poses) {
    contacts.push_back({{"time_s", c.timestamp_s}, {"truth", {c.pose.x_m, c.pose.y_m, c.pose.theta_rad}}});
  }
  // Searches driven; those given up (not reached, blocked) are listed under "searches" only.
  j["aisle_searches"] =
      std::count_if(run.searches.begin(), run.searches.end(), [](const search::AisleSearch& s) { return s.completed; });
  nlohmann::json& products = j["products"] = nlohmann::json::array();
  for (const search::ProductOutcome& p : run.products) {
    products.push_back(
        {{"name", p.name},
         {"found", p.found},
         {"attempts", p.attempts},
         {"time_s", p.found ? nlohmann::json(p.time_s) : nlohmann::json()},
         {"position_m", p.found ? nlohmann::json{p.position_m.x(), p.position_m.y()} : nlohmann::json()}});
  }
  nlohmann::json& transitions = j["transitions"] = nlohmann::json::array();
  for (const search::Transition& t : run.transitions) {
    transitions.push_back({{"time_s", t.time_s},
                           {"from", search::SearchStateName(t.from)},
                           {"to", search::SearchStateName(t.to)},
                           {"reason", t.reason}});
  }
  nlohmann::json& events = j["events"] = nlohmann::json::array();
  for (const search::RobotEvent& e : run.events) events.push_back({{"time_s", e.time_s}, {"what", e.what}});
  nlohmann::json& searches = j["searches"] = nlohmann::json::array();
  for (const search::AisleSearch& s : run.searches) {
    searches.push_back({{"aisle", s.aisle_id},
                        {"start_s", s.start_s},
                        {"end_s", s.end_s < 0.0 ? nlohmann::json() : nlohmann::json(s.end_s)},
                        {"completed", s.completed},
                        {"texts", s.texts}});
  }
  nlohmann::json& aisles = j["aisles"] = nlohmann::json::array();
  for (const search::Aisle& a : run.aisles) {
    aisles.push_back({{"id", a.id},
                      {"entrance_a_m", {a.entrance_a_m.x(), a.entrance_a_m.y()}},
                      {"entrance_b_m", {a.entrance_b_m.x(), a.entrance_b_m.y()}},
                      {"width_m", a.width_m},
                      {"length_m", a.length_m},
                      {"texts", a.texts}});
  }
  j["compute_per_cycle_ms"] = {{"cycles", run.cycle_seconds.size()},
                               {"median", CycleMs(run.cycle_seconds, 0.5)},
                               {"p99", CycleMs(run.cycle_seconds, 0.99)},
                               {"max", CycleMs(run.cycle_seconds, 1.0)}};
  // Once a second: where the robot believed it was and where it was, for its localisation error.
  nlohmann::json& track = j["track"] = nlohmann::json::array();
  std::size_t k = 0;
  double next_s = 0.0;
  for (const frontend::StampedPose& truth : run.truth) {
    if (truth.timestamp_s + 1e-9 < next_s) continue;
    next_s += 1.0;
    while (k + 1 < run.driven.size() && run.driven[k + 1].timestamp_s <= truth.timestamp_s + 1e-9) ++k;
    if (run.driven.empty()) break;
    const frontend::Pose2& e = run.driven[k].pose;
    track.push_back({{"time_s", truth.timestamp_s},
                     {"estimate", {e.x_m, e.y_m, e.theta_rad}},
                     {"truth", {truth.pose.x_m, truth.pose.y_m, truth.pose.theta_rad}}});
  }
  j["plans"] = run.plans;
  j["failed_plans"] = run.failed_plans;
  j["tags_read_from_images"] = run.tags_read;
  j["wall_s"] = run.wall_s;
  return j;
}

std::string SearchRunText(const SearchRun& run) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  for (const search::ProductOutcome& p : run.products) {
    text << p.name << ": " << (p.found ? "found" : "not found") << ", " << p.attempts
         << (p.attempts == 1 ? " attempt" : " attempts");
    if (p.found) text << ", " << p.time_s << " s";
    text << "\n";
  }
  const auto driven =
      std::count_if(run.searches.begin(), run.searches.end(), [](const search::AisleSearch& s) { return s.completed; });
  text << "total: " << run.time_s << " s, " << run.distance_m << " m, " << driven << " aisle searches, "
       << run.collisions << " collisions" << (run.finished ? "" : ", stopped: out of time")
       << (run.returned_home ? ", back home" : "") << "\n";
  text.precision(2);
  text << "compute per cycle: median " << CycleMs(run.cycle_seconds, 0.5) << " ms, 99th percentile "
       << CycleMs(run.cycle_seconds, 0.99) << " ms; " << std::setprecision(0)
       << (run.wall_s > 0.0 ? run.time_s / run.wall_s : 0.0) << "x faster than robot time\n";
  return text.str();
}

}  // namespace contextslam::eval
