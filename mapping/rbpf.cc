#include "mapping/rbpf.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "mapping/resampling.h"

namespace contextslam::mapping {
namespace {

// SplitMix64: decorrelates the seeds of neighbouring (update, particle) pairs.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The random stream of one particle in one update: the same whatever thread runs it.
std::mt19937_64 StreamFor(std::uint64_t seed, std::size_t update, std::size_t particle) {
  return std::mt19937_64(Mix(Mix(seed) ^ Mix(update * 0x100000001B3ull + particle)));
}

// 'options' with the matcher dropping the beams that insertion drops.
RbpfOptions WithInsertionStaticWeight(RbpfOptions options) {
  options.matcher.min_static_weight = options.insertion.min_static_weight;
  return options;
}

ScanMatcherOptions TrackingMatcherOptions(const RbpfOptions& options) {
  ScanMatcherOptions tracking = options.matcher;
  tracking.linear_odometry_reliability = options.tracking_linear_odometry_reliability;
  return tracking;
}

}  // namespace

Rbpf::Rbpf(const RbpfOptions& options)
    : options_(WithInsertionStaticWeight(options)),
      arena_(std::max(1, options_.threads)),
      motion_model_(options_.motion),
      matcher_(options_.matcher),
      tracking_matcher_(TrackingMatcherOptions(options_)),
      tracking_map_(options_.grid) {}

void Rbpf::ResetTracking() {
  const Particle& best = BestParticle();
  tracked_pose_ = best.pose;
  tracked_since_pose_ = best.pose;
  tracking_map_ = best.grid;  // shares every tile: a snapshot, not a copy of the cells
}

std::optional<frontend::Pose2> Rbpf::TrackingMatch(const frontend::Pose2& from, const PreparedScan& prepared,
                                                   const frontend::Pose2& odometry_prediction) {
  ScanMatch match;
  if (options_.threads > 1) {
    // The one match of this frame: the threads share its moves.
    arena_.execute([&] { match = tracking_matcher_.Match(tracking_map_, from, prepared, true); });
  } else {
    match = tracking_matcher_.Match(tracking_map_, from, prepared);
  }
  if (!match.ok) return std::nullopt;
  const frontend::Pose2 shift = from.Between(match.pose);
  const double shift_m = std::hypot(shift.x_m, shift.y_m);
  const double turn_rad = std::abs(shift.theta_rad);
  if (shift_m > options_.max_match_shift_m || turn_rad > options_.max_match_turn_rad) return std::nullopt;
  if ((shift_m > options_.small_match_shift_m || turn_rad > options_.small_match_turn_rad) &&
      match.score <
          options_.large_match_score_gain * tracking_matcher_.Score(tracking_map_, odometry_prediction, prepared)) {
    return std::nullopt;
  }
  return match.pose;
}

void Rbpf::TrackFrame(const frontend::SensorFrame& frame) {
  const frontend::Pose2 step = previous_frame_odometry_.Between(frame.odometry.pose);
  const frontend::Pose2 previous = tracked_pose_;
  const frontend::Pose2 predicted = tracked_pose_.Compose(step);
  tracked_pose_ = predicted;
  if (!options_.match_between_updates) return;
  const PreparedScan prepared = PrepareScan(frame.scan, options_.matcher);
  std::optional<frontend::Pose2> matched = TrackingMatch(predicted, prepared, predicted);
  if (!matched && (std::hypot(step.x_m, step.y_m) > options_.max_match_shift_m ||
                   std::abs(step.theta_rad) > options_.max_match_turn_rad)) {
    // An odometry step beyond what a match may correct, and no match near it: the step may be
    // what is wrong (readings stamped in a burst put several scans' motion into one), so the
    // scan is also matched from where the last one was, and taken if it fits clearly better.
    matched = TrackingMatch(previous, prepared, predicted);
    if (matched) ++tracked_against_odometry_;
  }
  if (!matched) return;
  tracked_pose_ = *matched;
  ++tracked_matches_;
}

void Rbpf::Initialize(const frontend::SensorFrame& frame) {
  Particle first;
  first.pose = frame.odometry.pose;
  first.grid = OccupancyGrid(options_.grid);
  InsertScan(first.pose, frame.scan, options_.insertion, &first.grid);
  auto context = std::make_shared<ContextMap>();
  if (options_.use_context) context->Update(frame.context, first.pose, options_.context);
  first.context = std::move(context);
  first.node = std::make_shared<TrajectoryNode>(TrajectoryNode{first.pose, 0, frame.timestamp_s, nullptr});
  particles_.assign(static_cast<std::size_t>(std::max(1, options_.particles)), first);
  last_update_odometry_ = frame.odometry.pose;
  previous_frame_odometry_ = frame.odometry.pose;
  previous_frame_time_ = frame.timestamp_s;
  ResetTracking();
}

void Rbpf::ProcessFrame(const frontend::SensorFrame& frame) {
  ++frame_count_;
  frame_time_ = frame.timestamp_s;
  if (options_.frame_poses) frame_times_.push_back(frame.timestamp_s);
  if (particles_.empty()) {
    if (options_.frame_poses) frame_motion_.emplace_back();
    Initialize(frame);
    return;
  }
  if (options_.use_context) {
    const double span = frame.timestamp_s - previous_frame_time_;
    for (const auto& o : frame.context) {
      const double t = span > 0.0 ? std::clamp((o.timestamp_s - previous_frame_time_) / span, 0.0, 1.0) : 1.0;
      pending_context_.push_back({o, frontend::Interpolate(previous_frame_odometry_, frame.odometry.pose, t)});
    }
  }
  const auto tracking_start = std::chrono::steady_clock::now();
  TrackFrame(frame);
  tracking_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - tracking_start).count();
  if (options_.frame_poses) frame_motion_.push_back(tracked_since_pose_.Between(tracked_pose_));
  previous_frame_odometry_ = frame.odometry.pose;
  previous_frame_time_ = frame.timestamp_s;
  const frontend::Pose2 moved = last_update_odometry_.Between(frame.odometry.pose);
  if (std::hypot(moved.x_m, moved.y_m) < options_.linear_update_m &&
      std::abs(moved.theta_rad) < options_.angular_update_rad) {
    return;
  }
  Update(frame);
  ResetTracking();
}

void Rbpf::UpdateParticle(Particle& particle, std::size_t particle_index, const frontend::Pose2& delta,
                          const frontend::LaserScan& scan, const PreparedScan& prepared,
                          const std::vector<frontend::ContextObservation>& context, int* failed) const {
  std::mt19937_64 rng = StreamFor(options_.seed, update_count_, particle_index);
  const frontend::Pose2 previous = particle.pose;
  const frontend::Pose2 predicted = motion_model_.Sample(previous, delta, rng);
  const ContextMap& landmarks = *particle.context;
  auto log_observation = [&](const frontend::Pose2& x) {
    double l = matcher_.LogLikelihood(particle.grid, x, prepared);
    if (!context.empty()) l += landmarks.LogLikelihood(context, x, options_.context);
    return l;
  };
  const ScanMatch match = matcher_.Match(particle.grid, predicted, prepared);
  if (match.ok) {
    const GaussianProposal proposal = ComputeGaussianProposal(
        match.pose, options_.proposal,
        [&](const frontend::Pose2& x) { return log_observation(x) + motion_model_.LogPrior(x, previous, delta); });
    particle.pose = SampleGaussianProposal(proposal, rng);
    particle.log_weight += proposal.log_normalizer;
  } else {
    ++*failed;
    particle.pose = predicted;
    particle.log_weight += log_observation(predicted);
  }
  if (!context.empty()) {
    auto updated = std::make_shared<ContextMap>(*particle.context);  // copy on write
    updated->Update(context, particle.pose, options_.context);
    particle.context = std::move(updated);
  }
  InsertScan(particle.pose, scan, options_.insertion, &particle.grid);
  particle.node =
      std::make_shared<TrajectoryNode>(TrajectoryNode{particle.pose, frame_count_ - 1, frame_time_, particle.node});
}

void Rbpf::Update(const frontend::SensorFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  // The motion since the last update, as scan-matched odometry saw it (raw odometry when
  // matching between updates is off or failed throughout).
  const frontend::Pose2 delta = tracked_since_pose_.Between(tracked_pose_);
  const PreparedScan prepared = PrepareScan(frame.scan, options_.matcher);
  // Context seen since the last update, moved by odometry into the robot frame of this scan.
  // The camera sees a text in frame after frame; those detections share this update's pose
  // error and are not independent, so each text at one place counts once: the latest detection
  // stands for those within kSameDetectionM of it (two signs with one text stay two).
  constexpr double kSameDetectionM = 0.5;
  std::vector<frontend::ContextObservation> context;
  for (const auto& pending : pending_context_) {
    frontend::ContextObservation o = pending.observation;
    const frontend::Pose2 relative = frame.odometry.pose.Between(pending.odometry);
    o.position_m.head<2>() = relative.TransformPoint(o.position_m.head<2>());
    auto same = std::find_if(context.begin(), context.end(), [&](const frontend::ContextObservation& kept) {
      return kept.text == o.text && (kept.position_m.head<2>() - o.position_m.head<2>()).norm() < kSameDetectionM;
    });
    if (same != context.end()) {
      *same = std::move(o);
    } else {
      context.push_back(std::move(o));
    }
  }
  pending_context_.clear();

  std::vector<int> failed(particles_.size(), 0);
  arena_.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles_.size()),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          UpdateParticle(particles_[i], i, delta, frame.scan, prepared, context, &failed[i]);
                        }
                      });
  });
  last_update_odometry_ = frame.odometry.pose;

  RbpfUpdateRecord record;
  record.frame_index = frame_count_ - 1;
  for (const int f : failed) record.failed_matches += f;
  ResampleIfNeeded(record);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  updates_.push_back(record);
  ++update_count_;
}

void Rbpf::ResampleIfNeeded(RbpfUpdateRecord& record) {
  std::vector<double> log_weights;
  for (const auto& p : particles_) log_weights.push_back(p.log_weight);
  const double gain = 1.0 / (options_.observation_gain * static_cast<double>(particles_.size()));
  const std::vector<double> weights = NormalizeLogWeights(log_weights, gain);
  record.effective_sample_size = EffectiveSampleSize(weights);
  if (record.effective_sample_size >= options_.resample_threshold * static_cast<double>(particles_.size())) {
    return;
  }
  // The resampling stream is its own (particle index = particle count), so it does not depend
  // on how the particles' streams were consumed.
  std::mt19937_64 rng = StreamFor(options_.seed, update_count_, particles_.size());
  const std::vector<std::size_t> chosen = LowVarianceResample(weights, rng);
  std::vector<Particle> next;
  next.reserve(particles_.size());
  for (const std::size_t i : chosen) {
    next.push_back(particles_[i]);
    next.back().log_weight = 0.0;
  }
  particles_ = std::move(next);
  record.resampled = true;
  SettleSharedHistory();  // only resampling ends lineages, so only it moves the common ancestor
}

void Rbpf::SettleSharedHistory() {
  // Every particle gains one node per update and resampling copies particles whole, so all
  // particles' nodes lie at one depth, and stepping up from all of them at once meets at their
  // latest common ancestor (at worst the first frame's node, which all descend from).
  std::vector<const TrajectoryNode*> level;
  for (const Particle& p : particles_) level.push_back(p.node.get());
  auto keep_distinct = [](std::vector<const TrajectoryNode*>& nodes) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  };
  keep_distinct(level);
  while (level.size() > 1) {
    for (const TrajectoryNode*& n : level) n = n->parent.get();
    keep_distinct(level);
  }
  const TrajectoryNode& ancestor = *level.front();
  if (ancestor.parent == nullptr) return;
  std::vector<TrajectoryNode> past;
  for (const TrajectoryNode* n = ancestor.parent.get(); n != nullptr; n = n->parent.get()) {
    past.push_back({n->pose, n->frame_index, n->timestamp_s, nullptr});
  }
  settled_.insert(settled_.end(), past.rbegin(), past.rend());
  ancestor.parent.reset();
}

std::vector<const TrajectoryNode*> Rbpf::BestHistory() const {
  std::vector<const TrajectoryNode*> nodes;
  if (particles_.empty()) return nodes;
  for (const TrajectoryNode* n = BestParticle().node.get(); n != nullptr; n = n->parent.get()) nodes.push_back(n);
  nodes.reserve(nodes.size() + settled_.size());
  for (auto it = settled_.rbegin(); it != settled_.rend(); ++it) nodes.push_back(&*it);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

std::vector<frontend::StampedPose> Rbpf::UpdateTrajectory() const {
  std::vector<frontend::StampedPose> poses;
  for (const TrajectoryNode* n : BestHistory()) poses.push_back({n->timestamp_s, n->pose});
  return poses;
}

std::size_t Rbpf::HistoryTreeDepth() const {
  std::size_t depth = 0;
  if (particles_.empty()) return depth;
  for (const TrajectoryNode* n = BestParticle().node.get(); n != nullptr; n = n->parent.get()) ++depth;
  return depth;
}

std::vector<bool> Rbpf::UpdateFrames() const {
  std::vector<bool> is_update(frame_count_, false);
  if (!is_update.empty()) is_update[0] = true;
  for (const auto& u : updates_) is_update[u.frame_index] = true;
  return is_update;
}

const Particle& Rbpf::BestParticle() const {
  return *std::max_element(particles_.begin(), particles_.end(),
                           [](const Particle& a, const Particle& b) { return a.log_weight < b.log_weight; });
}

void Rbpf::KeepOnlyBestParticle() {
  if (particles_.size() <= 1) return;
  Particle best = BestParticle();
  particles_.clear();
  particles_.push_back(std::move(best));
}

MappingResult Rbpf::Result() const {
  MappingResult result{OccupancyGrid(options_.grid), {}};
  if (particles_.empty()) return result;
  result.grid = BestParticle().grid;
  const std::vector<const TrajectoryNode*> nodes = BestHistory();
  if (!options_.frame_poses) {
    for (const TrajectoryNode* n : nodes) result.trajectory.push_back({n->timestamp_s, n->pose});
    // And where the robot is now, when the last frame was not an update.
    if (nodes.empty() || nodes.back()->frame_index + 1 < frame_count_) {
      result.trajectory.push_back({frame_time_, tracked_pose_});
    }
    return result;
  }

  const std::size_t frames = frame_times_.size();
  result.trajectory.resize(frames);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const TrajectoryNode& a = *nodes[k];
    const std::size_t end = k + 1 < nodes.size() ? nodes[k + 1]->frame_index : frames;
    // Poses by odometry from node a; with a next node b, its correction spread over the frames.
    Eigen::Vector3d correction = Eigen::Vector3d::Zero();
    if (k + 1 < nodes.size()) {
      const TrajectoryNode& b = *nodes[k + 1];
      const frontend::Pose2 predicted_b = a.pose.Compose(frame_motion_[b.frame_index]);
      correction = {b.pose.x_m - predicted_b.x_m, b.pose.y_m - predicted_b.y_m,
                    frontend::NormalizeAngle(b.pose.theta_rad - predicted_b.theta_rad)};
    }
    // Spread by frame count, not time: scans come at a steady rate, and a log's stamps may step
    // back (see frontend::CarmenReadOptions) where its frame order does not.
    for (std::size_t i = a.frame_index; i < end; ++i) {
      const frontend::Pose2 predicted = i == a.frame_index ? a.pose : a.pose.Compose(frame_motion_[i]);
      const double t = static_cast<double>(i - a.frame_index) / static_cast<double>(end - a.frame_index);
      result.trajectory[i] = {frame_times_[i],
                              frontend::Pose2(predicted.x_m + t * correction.x(), predicted.y_m + t * correction.y(),
                                              predicted.theta_rad + t * correction.z())};
    }
  }
  return result;
}

std::string RbpfOptions::Validate() const {
  if (particles < 1) return "particles must be at least 1";
  if (!(linear_update_m >= 0.0)) return "linear_update_m must not be negative";
  if (!(angular_update_rad >= 0.0)) return "angular_update_rad must not be negative";
  if (!(resample_threshold >= 0.0 && resample_threshold <= 1.0)) return "resample_threshold must be in [0, 1]";
  if (!(observation_gain > 0.0)) return "observation_gain must be positive";
  if (!(tracking_linear_odometry_reliability >= 0.0))
    return "tracking_linear_odometry_reliability must not be negative";
  if (std::string invalid = motion.Validate(); !invalid.empty()) return "motion." + invalid;
  if (std::string invalid = matcher.Validate(); !invalid.empty()) return "matcher." + invalid;
  if (std::string invalid = proposal.Validate(); !invalid.empty()) return "proposal." + invalid;
  if (std::string invalid = context.Validate(); !invalid.empty()) return "context." + invalid;
  if (std::string invalid = grid.Validate(); !invalid.empty()) return "grid." + invalid;
  if (std::string invalid = insertion.Validate(); !invalid.empty()) return "insertion." + invalid;
  return "";
}

}  // namespace contextslam::mapping
