// The aisle searches of SearchRobot: down one shelf and back along the other, in four legs
// whose far end follows the aisle as the map grows.
#include "search/search_robot.h"

#include <algorithm>

#include "search/search_robot_support.h"

namespace contextslam::search {

using robot_support::Point;
using robot_support::Snapped;

const Aisle* SearchRobot::FindAisle(int id) const {
  const auto& aisles = aisle_tracker_.aisles();
  const auto it = std::find_if(aisles.begin(), aisles.end(), [&](const Aisle& a) { return a.id == id; });
  return it == aisles.end() ? nullptr : &*it;
}

bool SearchRobot::StartAisleSearch(int aisle_id, double time_s, const frontend::Pose2& pose) {
  const Aisle* aisle = FindAisle(aisle_id);
  if (aisle == nullptr) return false;
  searches_.push_back({aisle_id, time_s, -1.0, false, aisle->texts});
  const TravelDistanceField& field = *field_;  // from where the robot stood at this refresh
  AisleSearchPlan plan;
  plan.aisle_id = aisle_id;
  plan.near_m = aisle->entrance_a_m;
  plan.far_m = aisle->entrance_b_m;
  plan.width_m = aisle->width_m;
  // The robot enters where the first lane's start is nearest by path (an end whose lane start
  // lies in unmapped space would leave that lane undriven).
  AisleSearchPlan reversed = plan;
  std::swap(reversed.near_m, reversed.far_m);
  if (field.DistanceM(SearchLegTarget(reversed, 0)) < field.DistanceM(SearchLegTarget(plan, 0))) plan = reversed;
  search_plan_ = plan;
  Note("search aisle " + std::to_string(aisle_id) + ": from " + Point(plan.near_m) + " to " + Point(plan.far_m) +
       " along one shelf and back along the other");
  return StartSearchLeg(pose);
}

// Down one side of the aisle and back along the other, close enough to each shelf for the
// product camera, which looks ahead, to see the tags on it: four legs, to the first lane's
// start, along it, across, and back along the second. The first lane starts on the entrance's
// line, not inside it: a robot that comes to it from within the aisle turns there, and the
// camera must still have the shelf's first metre ahead of it.
Eigen::Vector2d SearchRobot::SearchLegTarget(const AisleSearchPlan& plan, int leg) const {
  const Eigen::Vector2d along = (plan.far_m - plan.near_m).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  const double clearance = map_->required_clearance_m() + options_.lane_margin_m;
  const double offset = std::max(0.0, 0.5 * plan.width_m - clearance);
  const Eigen::Vector2d in = plan.near_m, out = plan.far_m - clearance * along;
  const Eigen::Vector2d targets[4] = {in + offset * across, out + offset * across, out - offset * across,
                                      in - offset * across};
  return Snapped(*map_, targets[std::clamp(leg, 0, 3)]);
}

void SearchRobot::CountAttempts(const Aisle& aisle) {
  // An attempt for each product still wanted that the robot believes the aisle may hold; a
  // strategy that reads no sign believes any aisle may hold anything.
  const bool reads_signs = options_.deliberation.strategy == SearchStrategy::kContext;
  for (std::size_t i = 0; i < wanted_.size(); ++i) {
    if (products_[i].found) continue;
    if (!reads_signs || AisleMayHold(aisle, LikelyCategories(catalog_, *wanted_[i]))) ++products_[i].attempts;
  }
}

void SearchRobot::EndSearch(double time_s, bool completed) {
  if (!search_plan_) return;
  if (!searches_.empty() && searches_.back().end_s < 0.0) {
    searches_.back().end_s = time_s;
    searches_.back().completed = completed;
  }
  const int id = search_plan_->aisle_id;
  if (completed) {
    if (id >= static_cast<int>(searches_per_aisle_.size())) searches_per_aisle_.resize(id + 1, 0);
    ++searches_per_aisle_[id];
  }
  search_plan_.reset();
}

bool SearchRobot::StartSearchLeg(const frontend::Pose2& pose) {
  // A leg that cannot be driven is skipped (the first is tried once from the aisle's other end
  // instead); the search ends when none is left.
  for (; search_plan_->leg < 4; ++search_plan_->leg) {
    if (search_plan_->leg >= 1 && !search_plan_->entered) {
      // In the aisle: the search has begun.
      search_plan_->entered = true;
      if (const Aisle* aisle = FindAisle(search_plan_->aisle_id)) CountAttempts(*aisle);
    }
    if (DriveTo(SearchLegTarget(*search_plan_, search_plan_->leg), pose)) return true;
    Note("search aisle " + std::to_string(search_plan_->aisle_id) + ": no path to " +
         Point(SearchLegTarget(*search_plan_, search_plan_->leg)));
    if (search_plan_->leg == 0 && !search_plan_->reversed) {
      // Entering at the other end still drives both lanes; skipping the first leg would not.
      std::swap(search_plan_->near_m, search_plan_->far_m);
      search_plan_->reversed = true;
      Note("search aisle " + std::to_string(search_plan_->aisle_id) + ": entering at " + Point(search_plan_->near_m) +
           " instead");
      --search_plan_->leg;
    }
  }
  return false;
}

void SearchRobot::ExtendSearch(const frontend::Pose2& pose) {
  // The aisle was found before the robot saw its end: while the robot has not turned at the
  // far end, the far end follows the aisle as the map shows more of it.
  if (!search_plan_ || search_plan_->leg > 1) return;
  const Aisle* aisle = FindAisle(search_plan_->aisle_id);
  if (aisle == nullptr) return;
  // Only outwards, along the line the search set out on: a detection that shortens or turns
  // the aisle does not pull the robot back.
  const Eigen::Vector2d along = (search_plan_->far_m - search_plan_->near_m).normalized();
  const double reach_a = (aisle->entrance_a_m - search_plan_->near_m).dot(along);
  const double reach_b = (aisle->entrance_b_m - search_plan_->near_m).dot(along);
  const Eigen::Vector2d far = reach_a > reach_b ? aisle->entrance_a_m : aisle->entrance_b_m;
  const double old_reach = (search_plan_->far_m - search_plan_->near_m).norm();
  if (std::max(reach_a, reach_b) < old_reach + options_.search_extension_m) return;
  const Eigen::Vector2d old_far = search_plan_->far_m;
  search_plan_->far_m = far;
  Note("search aisle " + std::to_string(search_plan_->aisle_id) + ": its far end moves from " + Point(old_far) +
       " to " + Point(far));
  if (search_plan_->leg == 1) DriveTo(SearchLegTarget(*search_plan_, 1), pose);
}

bool SearchRobot::SearchNoLongerUseful(const frontend::Pose2& pose) const {
  // Only a robot that reads signs knows what an aisle holds. Until it has driven past the
  // aisle's middle, where its sign hangs, the sign may not be read whole: an aisle is searched
  // once, so it is not given up on a sign half read. A robot still on its way to the first lane
  // (perhaps from the aisle's middle, where it read the sign) has not searched it at all.
  if (options_.deliberation.strategy != SearchStrategy::kContext) return false;
  const Aisle* aisle = FindAisle(search_plan_->aisle_id);
  if (aisle == nullptr || aisle->texts.empty() || MayHoldWanted(*aisle)) return false;
  const Eigen::Vector2d along = search_plan_->far_m - search_plan_->near_m;
  const double travelled = (pose.Translation() - search_plan_->near_m).dot(along) / along.squaredNorm();
  return search_plan_->entered && (search_plan_->leg >= 2 || travelled >= 0.5);
}

}  // namespace contextslam::search
