#include "search/path_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

namespace contextslam::search {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Start and goal that are not traversable (the robot brushed an inflated wall, a product sits
// against a shelf) move to the nearest traversable point this close.
constexpr double kEndpointSnapRadiusM = 0.5;

// Determinism. Every OMPL RNG seeds itself from a process-wide sequence, so two plans with the
// same inputs would differ. Each RNG a plan uses is therefore given its own stream of the
// plan's seed, and sampling stops after a number of iterations, not an amount of time.
enum SeedStream : std::uint32_t { kPlannerStream = 1, kPivotStream, kEllipseStream, kSimplifierStream, kFirstSampler };

// One 32-bit seed per (seed, stream), mixed with SplitMix64 so that neighbouring seeds give
// unrelated sequences.
std::uint_fast32_t StreamSeed(std::uint32_t seed, std::uint32_t stream) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32 | stream) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<std::uint_fast32_t>((z ^ (z >> 31)) & 0xFFFFFFFFull);
}

Eigen::Vector2d ToPoint(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1]};
}

void SetPoint(const Eigen::Vector2d& p, ob::State* state) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  values[0] = p.x();
  values[1] = p.y();
}

class SeededUniformSampler : public ob::RealVectorStateSampler {
 public:
  SeededUniformSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// R² whose samplers draw from the plan's seed, one stream per sampler in the (deterministic)
// order the planner and simplifier allocate them.
class SeededPlane : public ob::RealVectorStateSpace {
 public:
  explicit SeededPlane(std::uint32_t seed) : ob::RealVectorStateSpace(2), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededUniformSampler>(this, StreamSeed(seed_, next_stream_++));
  }

 private:
  std::uint32_t seed_;
  mutable std::uint32_t next_stream_ = kFirstSampler;
};

// Uniform samples in the ellipse of points through which a path from start to goal is shorter
// than 'max_cost' (Gammell et al., Informed RRT*, IROS 2014, Section IV), in 2D. OMPL's own
// informed sampler keeps its RNG private, so it cannot be seeded.
class SeededEllipseSampler : public ob::InformedSampler {
 public:
  SeededEllipseSampler(const ob::ProblemDefinitionPtr& problem, unsigned int max_calls, std::uint_fast32_t seed)
      : ob::InformedSampler(problem, max_calls), uniform_(space_->allocDefaultStateSampler()), rng_(seed) {
    start_ = ToPoint(problem->getStartState(0));
    goal_ = ToPoint(problem->getGoal()->as<ob::GoalState>()->getState());
    focal_distance_ = (goal_ - start_).norm();
  }

  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    const double c = max_cost.value();
    if (!std::isfinite(c) || EllipseArea(c) >= space_->getMeasure()) {
      uniform_->sampleUniform(state);
      return true;
    }
    const double semi_major = 0.5 * c;
    const double semi_minor = 0.5 * std::sqrt(std::max(0.0, c * c - focal_distance_ * focal_distance_));
    const Eigen::Vector2d axis =
        focal_distance_ > 0.0 ? Eigen::Vector2d((goal_ - start_) / focal_distance_) : Eigen::Vector2d::UnitX();
    const Eigen::Vector2d center = 0.5 * (start_ + goal_);
    for (unsigned int i = 0; i < numIters_; ++i) {
      const double r = std::sqrt(rng_.uniform01());
      const double phi = rng_.uniformReal(-M_PI, M_PI);
      const double u = semi_major * r * std::cos(phi), v = semi_minor * r * std::sin(phi);
      SetPoint(center + u * axis + v * Eigen::Vector2d(-axis.y(), axis.x()), state);
      if (space_->satisfiesBounds(state)) return true;
    }
    return false;
  }

  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    for (unsigned int i = 0; i < numIters_; ++i) {
      if (!sampleUniform(state, max_cost)) return false;
      const Eigen::Vector2d p = ToPoint(state);
      if ((p - start_).norm() + (goal_ - p).norm() >= min_cost.value()) return true;
    }
    return false;
  }

  bool hasInformedMeasure() const override { return true; }

  double getInformedMeasure(const ob::Cost& current_cost) const override {
    return std::min(space_->getMeasure(), EllipseArea(current_cost.value()));
  }

 private:
  double EllipseArea(double c) const {
    if (!std::isfinite(c)) return std::numeric_limits<double>::infinity();
    return M_PI * 0.25 * c * std::sqrt(std::max(0.0, c * c - focal_distance_ * focal_distance_));
  }

  ob::StateSamplerPtr uniform_;
  ompl::RNG rng_;
  Eigen::Vector2d start_, goal_;
  double focal_distance_ = 0.0;
};

// Path length, whose informed sampler is the seeded ellipse.
class SeededPathLength : public ob::PathLengthOptimizationObjective {
 public:
  SeededPathLength(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : ob::PathLengthOptimizationObjective(si), seed_(seed) {}
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                   unsigned int max_calls) const override {
    return std::make_shared<SeededEllipseSampler>(problem, max_calls, StreamSeed(seed_, kEllipseStream));
  }

 private:
  std::uint32_t seed_;
};

// GNAT picks its pivots at random. Its queries are exact, but the pivots decide the order of
// equally distant neighbours, so they are seeded too.
template <typename T>
class SeededKCenters : public ompl::GreedyKCenters<T> {
 public:
  explicit SeededKCenters(std::uint_fast32_t seed) { this->rng_.setLocalSeed(seed); }
};

template <typename T>
class SeededGnat : public ompl::NearestNeighborsGNATNoThreadSafety<T> {
 public:
  explicit SeededGnat(std::uint_fast32_t seed) {
    this->pivotSelector_ = SeededKCenters<T>(seed);  // copies the seeded generator in
  }
};

template <typename RrtStar>
class SeededRrtStar : public RrtStar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : RrtStar(si) {
    this->rng_.setLocalSeed(StreamSeed(seed, kPlannerStream));
    this->nn_ = std::make_shared<SeededGnat<typename RrtStar::Motion*>>(StreamSeed(seed, kPivotStream));
  }
};

// PRM* whose roadmap grows in this thread only. OMPL's PRM::solve checks for a solution in a
// second thread and alternates growing and expanding the roadmap by wall time; neither repeats.
class SeededPrmStar : public og::PRMstar {
 public:
  SeededPrmStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PRMstar(si) {
    rng_.setLocalSeed(StreamSeed(seed, kPlannerStream));
    nn_ = std::make_shared<SeededGnat<Vertex>>(StreamSeed(seed, kPivotStream));
    // PRM::setup gives only its own default structure a metric.
    nn_->setDistanceFunction([this](const Vertex a, const Vertex b) { return distanceFunction(a, b); });
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    while (const ob::State* start = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(start)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (goalM_.empty()) {
      if (const ob::State* goal = pis_.nextGoal(ptc)) goalM_.push_back(addMilestone(si_->cloneState(goal)));
    }
    if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    growRoadmap(ptc);
    ob::PathPtr solution;
    maybeConstructSolution(startM_, goalM_, solution);
    if (!solution) return ob::PlannerStatus::TIMEOUT;
    pdef_->addSolutionPath(solution, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::OptimizationObjectivePtr& objective, std::uint32_t seed)
      : og::PathSimplifier(si, ob::GoalPtr(), objective) {
    rng_.setLocalSeed(StreamSeed(seed, kSimplifierStream));
  }
};

class TraversabilityChecker : public ob::StateValidityChecker {
 public:
  TraversabilityChecker(const ob::SpaceInformationPtr& si, const TraversabilityMap& map)
      : ob::StateValidityChecker(si), map_(map) {}
  bool isValid(const ob::State* state) const override { return map_.IsTraversable(ToPoint(state)); }

 private:
  const TraversabilityMap& map_;
};

// Motions are checked on every pixel they touch, the same test as the final check of the
// path, so a plan never fails it for a pixel corner that fell between two samples.
class TraversabilityMotionValidator : public ob::MotionValidator {
 public:
  TraversabilityMotionValidator(const ob::SpaceInformationPtr& si, const TraversabilityMap& map)
      : ob::MotionValidator(si), map_(map) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (map_.SegmentTraversable(ToPoint(s1), ToPoint(s2))) {
      ++valid_;
      return true;
    }
    ++invalid_;
    return false;
  }

  // The last valid point is found at half-cell steps, conservatively (one step back).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Eigen::Vector2d a = ToPoint(s1), b = ToPoint(s2);
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * map_.raster().resolution_m))));
    int k = 1;
    while (k <= steps && map_.SegmentTraversable(a, a + (b - a) * (static_cast<double>(k) / steps))) ++k;
    last_valid.second = static_cast<double>(k - 1) / steps;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    return false;
  }

 private:
  const TraversabilityMap& map_;
};

ob::PlannerPtr MakePlanner(const std::string& name, const ob::SpaceInformationPtr& si, std::uint32_t seed) {
  if (name == "informed-rrtstar") return std::make_shared<SeededRrtStar<og::InformedRRTstar>>(si, seed);
  if (name == "rrtstar") return std::make_shared<SeededRrtStar<og::RRTstar>>(si, seed);
  if (name == "prmstar") return std::make_shared<SeededPrmStar>(si, seed);
  return nullptr;
}

void SilenceOmplOnce() {
  static const bool silenced = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)silenced;
}

Path ToPath(const og::PathGeometric& path) {
  Path out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(ToPoint(path.getState(i)));
  return out;
}

bool AllSegmentsTraversable(const TraversabilityMap& map, const Path& path) {
  if (path.empty() || !map.IsTraversable(path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!map.SegmentTraversable(path[i - 1], path[i])) return false;
  }
  return true;
}

}  // namespace

std::optional<Path> PlanPath(const TraversabilityMap& map, const Eigen::Vector2d& start_m,
                             const Eigen::Vector2d& goal_m, const PlannerOptions& options) {
  SilenceOmplOnce();
  Eigen::Vector2d start, goal;
  if (!map.NearestTraversable(start_m, kEndpointSnapRadiusM, &start) ||
      !map.NearestTraversable(goal_m, kEndpointSnapRadiusM, &goal)) {
    return std::nullopt;
  }
  if (map.SegmentTraversable(start, goal)) return Path{start, goal};

  const GridRaster& raster = map.raster();
  auto space = std::make_shared<SeededPlane>(options.seed);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, raster.origin.x * raster.resolution_m);
  bounds.setLow(1, raster.origin.y * raster.resolution_m);
  bounds.setHigh(0, (raster.origin.x + raster.cols()) * raster.resolution_m);
  bounds.setHigh(1, (raster.origin.y + raster.rows()) * raster.resolution_m);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<TraversabilityChecker>(si, map));
  si->setMotionValidator(std::make_shared<TraversabilityMotionValidator>(si, map));
  // Half a cell, for whatever in OMPL still steps along motions by the resolution.
  si->setStateValidityCheckingResolution(0.5 * raster.resolution_m / space->getMaximumExtent());
  si->setup();

  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(space), goal_state(space);
  SetPoint(start, start_state.get());
  SetPoint(goal, goal_state.get());
  problem->setStartAndGoalStates(start_state, goal_state, options.goal_tolerance_m);
  auto objective = std::make_shared<SeededPathLength>(si, options.seed);
  problem->setOptimizationObjective(objective);

  const ob::PlannerPtr planner = MakePlanner(options.planner, si, options.seed);
  assert(planner && "PlannerOptions::planner names no known planner");
  if (!planner) return std::nullopt;
  planner->setProblemDefinition(problem);
  planner->setup();

  // The iteration count binds; the wall-time bound only guards against a pathological map.
  ob::IterationTerminationCondition iterations(static_cast<unsigned int>(std::max(1, options.max_iterations)));
  const ob::PlannerTerminationCondition stop =
      ob::plannerOrTerminationCondition(iterations, ob::timedPlannerTerminationCondition(options.max_time_s));
  if (planner->solve(stop) != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;

  auto& solution = *problem->getSolutionPath()->as<og::PathGeometric>();
  const Path raw = ToPath(solution);
  SeededSimplifier simplifier(si, objective, options.seed);
  simplifier.reduceVertices(solution);
  simplifier.shortcutPath(solution);
  simplifier.smoothBSpline(solution, 3);
  Path path = ToPath(solution);

  // Smoothing adds points OMPL did not check as states: the path must pass the segment check,
  // else the unsimplified one is used, else there is none.
  if (!AllSegmentsTraversable(map, path)) path = raw;
  if (!AllSegmentsTraversable(map, path)) return std::nullopt;
  if (!path.back().isApprox(goal) && map.SegmentTraversable(path.back(), goal)) path.push_back(goal);
  return path;
}

bool PathBlocked(const TraversabilityMap& map, const Path& path, std::size_t from_index) {
  if (from_index >= path.size()) return false;
  if (path.size() == 1) return !map.IsTraversable(path[0]);
  // The segment into 'from_index' is the one the robot drives on (PathFollower::next_index), so
  // it is checked whole: an obstacle behind the robot on it costs a needless replan at worst.
  for (std::size_t i = std::max<std::size_t>(from_index, 1); i < path.size(); ++i) {
    if (!map.SegmentTraversable(path[i - 1], path[i])) return true;
  }
  return false;
}

}  // namespace contextslam::search
