#include "eval/closed_loop_world.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "eval/people.h"
#include "eval/random_engine.h"
#include "eval/robot_contact.h"
#include "eval/sensor_schedule.h"

namespace contextslam::eval {
namespace {

using frontend::MessageStamp;
using frontend::Pose2;

// The world's people and landmarks for the run: the world stream draws them as in Simulate, and
// only the first 'options.people' people are kept.
Population PopulateForRun(const World& world, const ClosedLoopOptions& options) {
  std::mt19937_64 world_rng = MakeEngine(options.seed, RandomStream::kWorld);
  Population population = PopulateWorld(world, world_rng);
  if (options.people.has_value()) {
    const std::size_t keep = static_cast<std::size_t>(std::max(*options.people, 0));
    if (keep < population.people.size()) population.people.resize(keep);
  }
  return population;
}

// 'value' limited to [-limit, limit]; not a number counts as 0.
double Limit(double value, double limit) { return std::isfinite(value) ? std::clamp(value, -limit, limit) : 0.0; }

YieldingPeople::Options PeopleOptions() {
  YieldingPeople::Options options;
  options.keep_clear_m = kPersonKeepClearM;
  return options;
}

}  // namespace

ClosedLoopWorld::ClosedLoopWorld(const World& world, const ClosedLoopOptions& options)
    : ClosedLoopWorld(world, options, PopulateForRun(world, options)) {}

ClosedLoopWorld::ClosedLoopWorld(const World& world, const ClosedLoopOptions& options, Population population)
    : world_(world),
      options_(options),
      lidar_rng_(MakeEngine(options.seed, RandomStream::kLidar)),
      odometry_rng_(MakeEngine(options.seed, RandomStream::kOdometry)),
      context_rng_(MakeEngine(options.seed, RandomStream::kContext)),
      people_(People(std::move(population.people)), PeopleOptions(), &world_.walls),
      context_camera_(std::move(population.landmarks), world.sensors.context),
      product_camera_(world.products, world.sensors.product_camera),
      lidar_(world.sensors.lidar),
      odometry_(world.robot.start, world.sensors.odometry),
      true_pose_(world.robot.start) {
  auto add_param = [this](const std::string& name, const std::string& value) {
    frontend::CarmenParam param;
    param.name = name;
    param.value = value;
    log_.params.push_back(param);
  };
  add_param("simulator_world", world_.name.empty() ? "unnamed" : world_.name);
  add_param("simulator_mode", "closed-loop");
  add_param("simulator_seed", std::to_string(options_.seed));
  add_param("robot_front_laser_max", ParamNumber(world_.sensors.lidar.max_range_m));
  EmitDueMessages();  // the sensors at time 0, before the first command
}

StepSensors ClosedLoopWorld::Step(double v_mps, double w_radps, double duration_s) {
  command_.v_mps = Limit(v_mps, world_.robot.speed_mps);
  command_.w_radps = Limit(w_radps, kMaxTurnRateRadps);
  const double substeps = std::isfinite(duration_s) ? std::round(duration_s / options_.step_s) : 0.0;
  StepSensors sensors;
  for (double n = 0; n < substeps; ++n) {
    if (MoveOneStep()) sensors.collided = true;
    EmitDueMessages();
  }
  sensors.frames = std::move(unreturned_frames_);
  unreturned_frames_.clear();
  sensors.products = product_camera_.VisibleProducts(world_.walls, true_pose_);
  return sensors;
}

bool ClosedLoopWorld::MoveOneStep() {
  ++k_;
  const Pose2 next = IntegrateArc(true_pose_, command_, options_.step_s);
  const double radius = world_.robot.radius_m;
  // Only a move can touch: turning on the spot is always free.
  const bool moves = next.Translation() != true_pose_.Translation();
  const bool contact = moves && (DiscTouchesWalls(world_.walls, next.Translation(), radius) ||
                                 DiscClearance(people_.legs(), next.Translation(), radius) < 0.0);
  if (contact && !in_contact_) ++collisions_;
  in_contact_ = contact;
  if (!contact) {
    distance_m_ += (next.Translation() - true_pose_.Translation()).norm();
    true_pose_ = next;
  }
  people_.Advance(time_s(), true_pose_.Translation(), radius);
  // A blocked robot stands still, so its odometry sees no motion.
  odometry_.Update(true_pose_, odometry_rng_);
  return contact;
}

void ClosedLoopWorld::EmitDueMessages() {
  const double t = time_s();
  const Pose2 odom = odometry_.pose();
  const MessageStamp stamp{t, options_.host, t};
  if (Due(t, odometry_messages_, options_.odometry_rate_hz)) {
    frontend::CarmenOdometry m;
    m.stamp = stamp;
    m.odometry = {t, odom, command_.v_mps, command_.w_radps};
    frame_builder_.AddOdometry(m);
    Record(std::move(m));
    ++odometry_messages_;
  }
  if (Due(t, scans_, world_.sensors.lidar.rate_hz)) {
    Record(frontend::CarmenTruePose{stamp, true_pose_, odom});
    frontend::CarmenLaser m =
        RobotLaserMessage(stamp, lidar_.Scan(world_.walls, people_.legs(), true_pose_, t, lidar_rng_), odom,
                          world_.sensors.lidar, command_.v_mps, command_.w_radps);
    unreturned_frames_.push_back(frame_builder_.MakeFrame(m, m.scan));
    Record(std::move(m));
    ++scans_;
  }
  if (Due(t, context_frames_, world_.sensors.context.rate_hz)) {
    if (options_.context) {
      frontend::CarmenContext m;
      m.stamp = stamp;
      m.observations = context_camera_.Observe(world_.walls, true_pose_, t, context_rng_);
      frame_builder_.AddContext(m);
      Record(std::move(m));
    }
    ++context_frames_;  // without context the schedule is kept and nothing written, as in Simulate
  }
}

void ClosedLoopWorld::Record(frontend::CarmenMessage message) {
  if (options_.record_log) log_.messages.push_back(std::move(message));
}

double ClosedLoopWorld::time_s() const { return static_cast<double>(k_) * options_.step_s; }
frontend::Pose2 ClosedLoopWorld::true_pose() const { return true_pose_; }
int ClosedLoopWorld::collisions() const { return collisions_; }
double ClosedLoopWorld::distance_m() const { return distance_m_; }
const frontend::CarmenLog& ClosedLoopWorld::log() const { return log_; }
const World& ClosedLoopWorld::world() const { return world_; }
std::size_t ClosedLoopWorld::people() const { return people_.size(); }

}  // namespace contextslam::eval
