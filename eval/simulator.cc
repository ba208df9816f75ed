#include "eval/simulator.h"

#include <cmath>
#include <sstream>

#include "eval/context_camera.h"
#include "eval/lidar_simulator.h"
#include "eval/odometry_noise.h"
#include "eval/people.h"
#include "eval/random_engine.h"
#include "eval/route_follower.h"
#include "eval/sensor_schedule.h"
#include "eval/world_population.h"

namespace contextslam::eval {
namespace {

using frontend::CarmenMessage;
using frontend::MessageStamp;
using frontend::Pose2;

}  // namespace

frontend::Result<Simulation> Simulate(const World& world, const SimulatorOptions& options) {
  if (world.routes.empty()) return frontend::InputError{world.file, 0, "the world has no routes to drive"};
  if (options.route < 0 || options.route >= static_cast<int>(world.routes.size())) {
    return frontend::InputError{world.file, 0,
                                "route " + std::to_string(options.route) + " does not exist (the world has " +
                                    std::to_string(world.routes.size()) + " routes, 0 to " +
                                    std::to_string(world.routes.size() - 1) + ")"};
  }
  std::mt19937_64 world_rng = MakeEngine(options.seed, RandomStream::kWorld);
  std::mt19937_64 lidar_rng = MakeEngine(options.seed, RandomStream::kLidar);
  std::mt19937_64 odometry_rng = MakeEngine(options.seed, RandomStream::kOdometry);
  std::mt19937_64 context_rng = MakeEngine(options.seed, RandomStream::kContext);

  const Population population = PopulateWorld(world, world_rng);
  const People people(population.people);
  const ContextCamera camera(population.landmarks, world.sensors.context);
  const LidarSimulator lidar(world.sensors.lidar);
  RouteFollowerOptions follow;
  follow.speed_mps = world.robot.speed_mps;
  follow.repeat = options.duration_s.has_value();
  RouteFollower follower(world.routes[options.route], world.robot.start, follow);
  OdometryNoise odometry(world.robot.start, world.sensors.odometry);

  Simulation sim;
  frontend::CarmenLog& log = sim.log;
  auto add_param = [&log](const std::string& name, const std::string& value) {
    frontend::CarmenParam param;
    param.name = name;
    param.value = value;
    log.params.push_back(param);
  };
  add_param("simulator_world", world.name.empty() ? "unnamed" : world.name);
  add_param("simulator_route", std::to_string(options.route));
  add_param("simulator_seed", std::to_string(options.seed));
  add_param("robot_front_laser_max", ParamNumber(world.sensors.lidar.max_range_m));
  SimulationSummary& summary = sim.summary;
  summary.people = population.people.size();
  summary.landmarks = population.landmarks.size();

  const double end_s = std::min(options.duration_s.value_or(options.max_duration_s), options.max_duration_s);
  std::vector<Circle> legs;
  std::vector<int> hit_legs;
  VelocityCommand command;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * options.step_s;
    const Pose2 truth = follower.pose();
    const Pose2 odom = odometry.pose();
    const MessageStamp stamp{t, options.host, t};
    if (Due(t, summary.odometry_messages, options.odometry_rate_hz)) {
      frontend::CarmenOdometry m;
      m.stamp = stamp;
      m.odometry = {t, odom, command.v_mps, command.w_radps};
      log.messages.emplace_back(std::move(m));
      ++summary.odometry_messages;
    }
    if (Due(t, summary.scans, world.sensors.lidar.rate_hz)) {
      log.messages.emplace_back(frontend::CarmenTruePose{stamp, truth, odom});
      people.Legs(t, &legs);
      frontend::CarmenLaser m = RobotLaserMessage(
          stamp, lidar.Scan(world.walls, legs, truth, t, lidar_rng, options.leg_labels ? &hit_legs : nullptr), odom,
          world.sensors.lidar, command.v_mps, command.w_radps);
      if (options.leg_labels) {
        // People::Legs lists two legs per person, in person order.
        std::vector<LegHit>& hits = sim.leg_hits.emplace_back(hit_legs.size());
        for (std::size_t i = 0; i < hit_legs.size(); ++i) {
          if (hit_legs[i] != kNoLeg) hits[i] = {hit_legs[i] / 2, hit_legs[i] % 2};
        }
      }
      log.messages.emplace_back(std::move(m));
      ++summary.scans;
    }
    if (options.context && Due(t, summary.context_frames, world.sensors.context.rate_hz)) {
      frontend::CarmenContext m;
      m.stamp = stamp;
      m.observations = camera.Observe(world.walls, truth, t, context_rng);
      summary.context_detections += m.observations.size();
      log.messages.emplace_back(std::move(m));
      ++summary.context_frames;
    } else if (!options.context && Due(t, summary.context_frames, world.sensors.context.rate_hz)) {
      ++summary.context_frames;  // keep the schedule; nothing written
    }
    summary.duration_s = t;
    if (follower.Finished() || t + 0.5 * options.step_s >= end_s) break;
    command = follower.Step(options.step_s);
    odometry.Update(follower.pose(), odometry_rng);
  }
  if (!options.context) summary.context_frames = 0;
  summary.distance_m = follower.DistanceTravelledM();
  summary.route_finished = follower.Finished();
  return sim;
}

std::string SummaryText(const SimulationSummary& s) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  text << s.scans << " scans, " << s.odometry_messages << " odometry, " << s.context_frames << " context frames ("
       << s.context_detections << " detections), " << s.duration_s << " s, " << s.distance_m << " m, " << s.people
       << " people, " << s.landmarks << " landmarks";
  return text.str();
}

}  // namespace contextslam::eval
