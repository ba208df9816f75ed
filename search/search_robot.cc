#include "search/search_robot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "search/scan_corridor.h"
#include "search/search_robot_support.h"
#include "search/travel_distance.h"

namespace contextslam::search {
namespace {

using robot_support::Point;
using robot_support::Snapped;
using robot_support::Text;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Marks the unknown cells within 'radius_m' of 'center_m' free: the robot stands there, so
// nothing is there, though its own laser never saw the floor under and behind it.
void ClearFootprint(const Eigen::Vector2d& center_m, double radius_m, GridRaster* raster) {
  int row = 0, col = 0;
  raster->ToPixel(center_m, &row, &col);
  const int reach = static_cast<int>(std::ceil(radius_m / raster->resolution_m));
  for (int r = row - reach; r <= row + reach; ++r) {
    for (int c = col - reach; c <= col + reach; ++c) {
      if (!raster->Contains(r, c) || raster->At(r, c) != kUnknown) continue;
      if ((raster->Center(r, c) - center_m).norm() <= radius_m) raster->state(r, c) = kFree;
    }
  }
}

}  // namespace

std::vector<std::string> UnknownProducts(const ProductCatalog& catalog, const std::vector<std::string>& wanted) {
  std::vector<std::string> unknown;
  for (const std::string& name : wanted) {
    if (catalog.Find(name) == nullptr) unknown.push_back(name);
  }
  return unknown;
}

SearchRobot::SearchRobot(const SearchRobotOptions& options, ProductCatalog catalog,
                         const std::vector<std::string>& wanted)
    : options_(options),
      catalog_(std::move(catalog)),
      catalog_categories_(CatalogCategories(catalog_)),
      session_(std::make_unique<pipeline::SlamSession>(options.session)),
      deliberation_(options.deliberation),
      aisle_tracker_(options.aisles),
      blacklist_(options.blacklist),
      follower_(options.follower),
      plan_seed_(options.planner.seed) {
  for (const std::string& name : wanted) {
    const CatalogProduct* product = catalog_.Find(name);
    if (product == nullptr) continue;
    wanted_.push_back(product);
    products_.push_back({product->name});
  }
}

SearchRobot::~SearchRobot() = default;

VelocityCommand SearchRobot::Update(double time_s, const frontend::SensorFrame* frame,
                                    const std::vector<TagSighting>& tags) {
  const auto start = std::chrono::steady_clock::now();
  now_s_ = time_s;
  if (frame != nullptr) {
    session_->AddFrame(*frame);
    last_scan_ = frame->scan;
  }
  if (session_->frames() == 0) return {};  // nothing known yet: stand still
  const frontend::Pose2 pose = session_->CurrentPose();
  if (!home_) home_ = pose;
  if (frame != nullptr) driven_.push_back({time_s, pose});
  SeeTags(time_s, pose, tags);

  if (Done()) {
    cycle_seconds_.push_back(Seconds(start));
    return {};
  }
  const bool refresh_due = time_s - last_refresh_s_ >= options_.refresh_period_s;
  const bool done = acting_ && ActionDone(time_s, pose);
  if (refresh_due || done || !acting_) {
    if (last_refresh_s_ != time_s) Refresh(time_s, pose);
    Deliberate(time_s, pose, done || !acting_);
  }
  VelocityCommand command;
  if (escape_) {
    command = EscapeCommand(pose);
  } else if (look_heading_) {
    // Turning on the spot to look at a frontier beside or behind the robot.
    const double error = frontend::NormalizeAngle(*look_heading_ - pose.theta_rad);
    command.w_radps = std::clamp(2.0 * error, -options_.follower.max_turn_radps, options_.follower.max_turn_radps);
  } else if (!Done()) {
    command = follower_.Command(pose, last_scan_ ? &*last_scan_ : nullptr);
  }
  if (escape_ && escape_->done) {
    escape_.reset();
    Refresh(time_s, pose);
    if (!follower_.path().empty()) DriveTo(follower_.path().back(), pose);
  }
  if (follower_.blocked() && !escape_) {
    if (blocked_since_s_ < 0.0) blocked_since_s_ = time_s;
    const double blocked_for = time_s - blocked_since_s_;
    if (blocked_for >= options_.blocked_fail_s) {
      // Something stays in the way (a person who does not move, a wall the map missed): give up
      // this action and decide again.
      if (explore_goal_) blacklist_.ReportFailure(*explore_goal_, time_s);
      Note("blocked " + Text(blocked_for) + " s: action given up");
      action_failed_ = true;
      blocked_since_s_ = -1.0;
      replanned_while_blocked_ = false;
      Refresh(time_s, pose);
      Deliberate(time_s, pose, true);
      command = {};
    } else if (blocked_for >= options_.blocked_replan_s && !replanned_while_blocked_ && !follower_.path().empty()) {
      replanned_while_blocked_ = true;
      // Pinned against a corner the path cut: first out into the open, forwards (the robot does
      // not reverse), then a new plan from there.
      escape_ = StartEscape(pose);
      Note("blocked " + Text(blocked_for) + " s: " + (escape_ ? "moving into the open and " : "") +
           "planning around it");
      if (!escape_) {
        Refresh(time_s, pose);
        DriveTo(follower_.path().back(), pose);
      }
    }
  } else {
    blocked_since_s_ = -1.0;
    replanned_while_blocked_ = false;
  }
  cycle_seconds_.push_back(Seconds(start));
  return command;
}

void SearchRobot::SeeTags(double time_s, const frontend::Pose2& pose, const std::vector<TagSighting>& tags) {
  for (const TagSighting& tag : tags) {
    for (std::size_t i = 0; i < wanted_.size(); ++i) {
      ProductOutcome& outcome = products_[i];
      if (outcome.found || wanted_[i]->tag != tag.tag) continue;
      outcome.found = true;
      outcome.time_s = time_s;
      outcome.attempts = std::max(outcome.attempts, 1);
      outcome.position_m = pose.TransformPoint(tag.position_m);
    }
  }
}

void SearchRobot::Refresh(double time_s, const frontend::Pose2& pose) {
  last_refresh_s_ = time_s;
  const pipeline::SessionSnapshot snapshot = session_->Snapshot();
  landmarks_ = snapshot.landmarks;
  GridRaster raster = RasterizeGrid(snapshot.grid, options_.raster);
  ClearFootprint(pose.Translation(), options_.traversability.robot_radius_m + options_.footprint_margin_m, &raster);
  map_ = std::make_shared<TraversabilityMap>(std::move(raster), options_.traversability);
  field_.emplace(*map_, Snapped(*map_, pose.Translation()));
  frontiers_.clear();
  for (Frontier& frontier : FindFrontiers(map_->raster(), options_.frontiers)) {
    // A frontier's goal lies next to the unknown, where the robot may not stand: it drives to
    // the nearest point it may stand on instead, or not at all.
    Eigen::Vector2d reach;
    if (!map_->NearestTraversable(frontier.goal_m, options_.frontier_reach_m, &reach)) continue;
    frontiers_.push_back({std::move(frontier), reach});
  }
  aisle_tracker_.Update(map_->raster(), landmarks_);
  ExtendSearch(pose);
  if (acting_ && !follower_.Finished() && PathBlocked(*map_, follower_.path(), follower_.next_index())) {
    // The map changed under the path (a person stepped in, a wall appeared): plan again.
    Note("path blocked on the map: planning again");
    DriveTo(follower_.path().back(), pose);
  }
}

std::vector<std::string> SearchRobot::WantedCategories() const {
  std::vector<std::string> categories;
  for (std::size_t i = 0; i < wanted_.size(); ++i) {
    if (products_[i].found) continue;
    for (const std::string& c : LikelyCategories(catalog_, *wanted_[i])) categories.push_back(c);
  }
  return categories;
}

bool SearchRobot::MayHoldWanted(const Aisle& aisle) const { return AisleMayHold(aisle, WantedCategories()); }

std::vector<std::string> SearchRobot::MatchedTexts() const {
  std::vector<std::string> categories;
  for (const CatalogProduct* product : wanted_) {
    for (const std::string& c : LikelyCategories(catalog_, *product)) categories.push_back(c);
  }
  std::vector<std::string> matched;
  for (const mapping::ContextLandmark& landmark : landmarks_) {
    if (TextMayName(landmark.text, categories)) matched.push_back(landmark.text);
  }
  return matched;
}

void SearchRobot::Deliberate(double time_s, const frontend::Pose2& pose, bool action_done) {
  const TravelDistanceField& field = *field_;  // from where the robot stood at this refresh
  DeliberationInput input;
  input.time_s = time_s;
  input.action_done = action_done;
  input.action_failed = action_done && action_failed_;
  input.all_products_found = std::all_of(products_.begin(), products_.end(), [](auto& p) { return p.found; });
  // Home, or as near it as the map lets the robot stand (the planner moves a goal it may not
  // stand on to the nearest point it may).
  input.at_home = (home_ && (pose.Translation() - home_->Translation()).norm() <= options_.home_tolerance_m) ||
                  (action_done && action_.kind == Action::Kind::kReturnHome && acting_ && follower_.Finished());
  input.frontier_left = false;
  bool frontier_banned = false;
  for (const ReachableFrontier& frontier : frontiers_) {
    if (!std::isfinite(field.DistanceM(frontier.reach_m))) continue;
    if (!blacklist_.IsBlacklisted(frontier.frontier.goal_m, time_s)) {
      input.frontier_left = true;
      break;
    }
    frontier_banned = true;
  }
  if (!input.frontier_left && frontier_banned && !input.all_products_found &&
      deliberation_.state() == SearchState::kExplore && ban_lifts_ < options_.frontier_ban_lifts) {
    // Every frontier left failed lately (a person in the way, a tight turn): rather than give
    // up on the part of the store behind them, they get another try at once, a few times a run.
    blacklist_.Clear();
    ++ban_lifts_;
    input.frontier_left = true;
    Note("every frontier left failed lately: trying them again");
  }
  for (const Aisle& aisle : aisle_tracker_.aisles()) {
    AisleStatus status;
    status.id = aisle.id;
    status.of_interest = MayHoldWanted(aisle);
    status.ruled_out = !status.of_interest && AisleMayHold(aisle, catalog_categories_);
    status.searches = aisle.id < static_cast<int>(searches_per_aisle_.size()) ? searches_per_aisle_[aisle.id] : 0;
    status.travel_m = std::min(field.DistanceM(Snapped(*map_, aisle.entrance_a_m)),
                               field.DistanceM(Snapped(*map_, aisle.entrance_b_m)));
    if (!std::isfinite(status.travel_m)) continue;  // not reachable on today's map
    input.aisles.push_back(status);
  }
  const Action action = deliberation_.Step(input);
  const bool changed = !acting_ || action.kind != action_.kind || action.aisle_id != action_.aisle_id;
  if (changed || action_done) StartAction(action, time_s, pose);
}

void SearchRobot::StartAction(const Action& action, double time_s, const frontend::Pose2& pose) {
  EndSearch(time_s, search_plan_ && search_plan_->entered && !action_failed_);
  action_failed_ = false;
  explore_goal_.reset();
  reading_aisle_.reset();
  look_heading_.reset();
  action_ = action;
  acting_ = true;
  blocked_since_s_ = -1.0;
  replanned_while_blocked_ = false;
  escape_.reset();
  follower_.SetPath({});
  switch (action.kind) {
    case Action::Kind::kExplore:
      acting_ = StartExplore(time_s, pose);
      break;
    case Action::Kind::kSearchAisle:
      acting_ = StartAisleSearch(action.aisle_id, time_s, pose);
      break;
    case Action::Kind::kReturnHome:
      acting_ = DriveTo(home_->Translation(), pose);
      Note(acting_ ? "return home" : "return home: no path");
      if (!acting_ && ++home_failures_ >= options_.home_attempts) {
        Note("home unreachable on the map: stopping here");
        stopped_ = true;
      }
      break;
    case Action::Kind::kStop:
      acting_ = false;
      return;
  }
  action_failed_ = !acting_;  // could not even set off
}

bool SearchRobot::StartReadingSigns(const frontend::Pose2& pose) {
  if (!options_.read_aisle_signs || options_.deliberation.strategy != SearchStrategy::kContext) return false;
  const TravelDistanceField& field = *field_;
  const Aisle* nearest = nullptr;
  Eigen::Vector2d middle;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const Aisle& aisle : aisle_tracker_.aisles()) {
    const bool searched = aisle.id < static_cast<int>(searches_per_aisle_.size()) && searches_per_aisle_[aisle.id] > 0;
    if (searched || AisleMayHold(aisle, catalog_categories_) ||
        std::find(read_aisles_.begin(), read_aisles_.end(), aisle.id) != read_aisles_.end()) {
      continue;
    }
    const Eigen::Vector2d p = Snapped(*map_, 0.5 * (aisle.entrance_a_m + aisle.entrance_b_m));
    const double distance = field.DistanceM(p);
    if (distance < nearest_m) nearest = &aisle, middle = p, nearest_m = distance;
  }
  if (nearest == nullptr) return false;
  read_aisles_.push_back(nearest->id);  // one try: a middle that cannot be reached is left
  if (!DriveTo(middle, pose)) {
    Note("explore: no path into aisle " + std::to_string(nearest->id) + " to read its signs");
    return false;
  }
  reading_aisle_ = nearest->id;
  reading_target_m_ = middle;
  reading_retargets_ = 0;
  Note("explore: drive to " + Point(middle) + " in aisle " + std::to_string(nearest->id) + " to read its signs");
  return true;
}

bool SearchRobot::StartExplore(double time_s, const frontend::Pose2& pose) {
  if (StartReadingSigns(pose)) return true;
  const TravelDistanceField& field = *field_;  // from where the robot stood at this refresh
  // The frontier of least estimated travel time: path length over speed, plus the turn to
  // set off towards it.
  struct Candidate {
    double time_s;
    Eigen::Vector2d goal_m;   // the frontier's
    Eigen::Vector2d reach_m;  // where the robot drives to see it
    Eigen::Vector2d centroid_m;
  };
  std::vector<Candidate> candidates;
  for (const ReachableFrontier& frontier : frontiers_) {
    if (blacklist_.IsBlacklisted(frontier.frontier.goal_m, time_s)) continue;
    const double distance = field.DistanceM(frontier.reach_m);
    if (!std::isfinite(distance)) continue;
    const std::vector<Eigen::Vector2d> cells = field.PathTo(frontier.reach_m);
    double turn = 0.0;
    if (cells.size() > 1) {
      const Eigen::Vector2d towards = cells[std::min<std::size_t>(cells.size() - 1, 10)] - cells.front();
      turn = std::abs(frontend::NormalizeAngle(std::atan2(towards.y(), towards.x()) - pose.theta_rad));
    }
    candidates.push_back({distance / options_.follower.max_speed_mps + turn / options_.follower.max_turn_radps,
                          frontier.frontier.goal_m, frontier.reach_m, frontier.frontier.centroid_m});
  }
  std::sort(candidates.begin(), candidates.end(), [](auto& a, auto& b) { return a.time_s < b.time_s; });
  for (const Candidate& candidate : candidates) {
    if ((candidate.reach_m - pose.Translation()).norm() <= options_.look_instead_m) {
      // Where the robot would stand to see it is where it stands: it turns to look instead.
      const Eigen::Vector2d towards = candidate.centroid_m - pose.Translation();
      look_heading_ = std::atan2(towards.y(), towards.x());
      explore_goal_ = candidate.goal_m;
      Note("explore: look towards " + Point(candidate.centroid_m));
      return true;
    }
    if (DriveTo(candidate.reach_m, pose)) {
      explore_goal_ = candidate.goal_m;
      Note("explore: drive to " + Point(candidate.reach_m) + " for the frontier at " + Point(candidate.goal_m));
      return true;
    }
    Note("explore: no path to " + Point(candidate.reach_m));
    blacklist_.ReportFailure(candidate.goal_m, time_s);
  }
  return false;
}

bool SearchRobot::DriveTo(const Eigen::Vector2d& goal_m, const frontend::Pose2& pose) {
  // Straight where the map allows it, planned elsewhere.
  Path path = {pose.Translation(), goal_m};
  if (!map_->SegmentTraversable(pose.Translation(), goal_m)) {
    PlannerOptions planner = options_.planner;
    planner.seed = ++plan_seed_;
    ++plans_;
    std::optional<Path> planned = PlanPath(*map_, pose.Translation(), goal_m, planner);
    if (!planned) {
      ++failed_plans_;
      return false;
    }
    path = std::move(*planned);
  }
  follower_.SetPath(std::move(path));
  return true;
}

std::optional<SearchRobot::Escape> SearchRobot::StartEscape(const frontend::Pose2& pose) const {
  if (!last_scan_) return std::nullopt;
  // The heading nearest the robot's own, in steps of 15° each way, whose robot-wide corridor
  // runs free far enough in the last scan; only headings the scan sees (its fan less half a
  // radian each side: a corridor there still lies in view), never into its blind sector.
  const frontend::LaserScan& scan = *last_scan_;
  const double half_width = options_.follower.robot_radius_m + options_.follower.side_margin_m;
  const double needed =
      options_.escape_distance_m + options_.follower.robot_radius_m + options_.follower.safety_distance_m;
  const double last_angle = scan.BeamAngle(scan.size() == 0 ? 0 : scan.size() - 1);
  const double seen = std::min(std::abs(scan.angle_min_rad), std::abs(last_angle)) - 0.5;
  std::optional<double> heading;
  for (int step = 0; step <= 12 && !heading; ++step) {
    for (const int k : {step, -step}) {
      const double direction = k * M_PI / 12.0;
      if (std::abs(direction) > seen) continue;
      if (FreeCorridorLength(scan, direction, half_width) >= needed) {
        heading = pose.theta_rad + direction;
        break;
      }
    }
  }
  if (!heading) return std::nullopt;
  Escape escape;
  escape.heading_rad = frontend::NormalizeAngle(*heading);
  escape.from_m = pose.Translation();
  return escape;
}

VelocityCommand SearchRobot::EscapeCommand(const frontend::Pose2& pose) {
  VelocityCommand command;
  const double error = frontend::NormalizeAngle(escape_->heading_rad - pose.theta_rad);
  if (std::abs(error) > 0.1) {
    command.w_radps = std::clamp(2.0 * error, -options_.follower.max_turn_radps, options_.follower.max_turn_radps);
  } else if ((pose.Translation() - escape_->from_m).norm() < options_.escape_distance_m) {
    command.v_mps = 0.2;
    command.w_radps = 2.0 * error;
  } else {
    escape_->done = true;
  }
  return command;
}

bool SearchRobot::FrontierStillThere() const {
  for (const ReachableFrontier& frontier : frontiers_) {
    if ((frontier.frontier.goal_m - *explore_goal_).norm() <= options_.frontier_reached_radius_m) return true;
  }
  return false;
}

bool SearchRobot::ActionDone(double time_s, const frontend::Pose2& pose) {
  if (action_.kind == Action::Kind::kExplore && reading_aisle_) {
    // Read once a sign names a category, or once in the aisle's middle. An aisle missing from
    // one detection (the map flickers while the robot drives in) is driven on into.
    const Aisle* aisle = FindAisle(*reading_aisle_);
    if (aisle == nullptr) return follower_.Finished();
    if (AisleMayHold(*aisle, catalog_categories_)) return true;
    // An aisle found from its entrance grows as the robot drives in: on to its middle as the
    // map shows it now (a few times at most, should the detection waver).
    constexpr int kMaxRetargets = 4;
    const Eigen::Vector2d middle = Snapped(*map_, 0.5 * (aisle->entrance_a_m + aisle->entrance_b_m));
    if ((middle - reading_target_m_).norm() > options_.search_extension_m && reading_retargets_ < kMaxRetargets) {
      ++reading_retargets_;
      reading_target_m_ = middle;
      return !DriveTo(middle, pose);
    }
    return follower_.Finished();
  }
  if (action_.kind == Action::Kind::kExplore && explore_goal_) {
    // Explored once no frontier is left near the goal: the robot saw what it went for.
    if (!FrontierStillThere()) return true;
    const bool arrived = look_heading_ ? std::abs(frontend::NormalizeAngle(*look_heading_ - pose.theta_rad)) <=
                                             options_.look_tolerance_rad
                                       : follower_.Finished();
    if (!arrived) return false;
    // Judged on the map as it is now, not as it was at the last refresh.
    Refresh(time_s, pose);
    if (!FrontierStillThere()) return true;
    // There, and the frontier is still there (a door closed by a person, a glass wall):
    // counted against it, so that one that keeps failing is left alone for a while.
    blacklist_.ReportFailure(*explore_goal_, time_s);
    return true;
  }
  if (action_.kind == Action::Kind::kSearchAisle && search_plan_ && SearchNoLongerUseful(pose)) return true;
  if (!follower_.Finished()) return false;
  if (action_.kind == Action::Kind::kSearchAisle && search_plan_) {
    ++search_plan_->leg;
    return !StartSearchLeg(pose);
  }
  return true;
}

}  // namespace contextslam::search
