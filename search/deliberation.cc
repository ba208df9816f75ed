// The action-deliberation state machine of Figure 3 (Section 3.6). Aisle Found commits to an
// aisle; the kSearchAisle action it asks for includes driving to the aisle's entrance, so
// Aisle Found passes to Search Aisle within the same step.
#include "search/deliberation.h"

#include <algorithm>
#include <limits>
#include <tuple>

namespace contextslam::search {

std::optional<SearchStrategy> ParseSearchStrategy(const std::string& name) {
  if (name == "context") return SearchStrategy::kContext;
  if (name == "nearest-aisle") return SearchStrategy::kNearestAisle;
  if (name == "explore-all") return SearchStrategy::kExploreAll;
  return std::nullopt;
}

const char* SearchStateName(SearchState state) {
  switch (state) {
    case SearchState::kExplore:
      return "explore";
    case SearchState::kAisleFound:
      return "aisle-found";
    case SearchState::kSearchAisle:
      return "search-aisle";
    case SearchState::kFinishSearch:
      return "finish-search";
    case SearchState::kDone:
      return "done";
  }
  return "unknown";
}

Deliberation::Deliberation(const DeliberationOptions& options) : options_(options) {}

int Deliberation::Searches(const AisleStatus& aisle) const {
  const auto counted = completed_searches_.find(aisle.id);
  const auto failed = failed_searches_.find(aisle.id);
  // An aisle the robot failed to search this often is given up on, as if searched.
  if (failed != failed_searches_.end() && failed->second >= options_.max_failed_searches_per_aisle) {
    return std::max(aisle.searches, options_.max_searches_per_aisle);
  }
  return std::max(aisle.searches, counted == completed_searches_.end() ? 0 : counted->second);
}

void Deliberation::MoveTo(SearchState to, double time_s, std::string reason) {
  transitions_.push_back({time_s, state_, to, std::move(reason)});
  state_ = to;
}

Action Deliberation::Step(const DeliberationInput& input) {
  const double t = input.time_s;
  // Each pass either settles on an action or moves to another state; at most a few passes.
  for (int pass = 0; pass < 8; ++pass) {
    if (input.all_products_found && state_ != SearchState::kFinishSearch && state_ != SearchState::kDone) {
      MoveTo(SearchState::kFinishSearch, t, "all products found");
      continue;
    }
    switch (state_) {
      case SearchState::kExplore: {
        const int aisle = NextAisle(input);
        if (aisle >= 0) {
          MoveTo(SearchState::kAisleFound, t, next_reason_);
          current_ = {Action::Kind::kSearchAisle, aisle};
          continue;
        }
        if (input.frontier_left) return current_ = {Action::Kind::kExplore, -1};
        MoveTo(SearchState::kFinishSearch, t, "no frontier left and no aisle left to search");
        continue;
      }
      case SearchState::kAisleFound:
        MoveTo(SearchState::kSearchAisle, t, "to aisle " + std::to_string(current_.aisle_id) + "'s entrance");
        return current_;
      case SearchState::kSearchAisle: {
        if (!input.action_done) return current_;
        const int aisle = current_.aisle_id;
        if (input.action_failed) {
          // Not searched: the robot did not get there (no path, or blocked on the way).
          const int failures = ++failed_searches_[aisle];
          MoveTo(SearchState::kExplore, t,
                 "aisle " + std::to_string(aisle) + " not reached (" + std::to_string(failures) + " of " +
                     std::to_string(options_.max_failed_searches_per_aisle) + " tries)");
          continue;
        }
        const int searches = ++completed_searches_[aisle];
        const AisleStatus* status = Find(input, aisle);
        if (options_.strategy == SearchStrategy::kContext && status != nullptr && status->of_interest &&
            std::max(searches, status->searches) < options_.max_searches_per_aisle) {
          MoveTo(SearchState::kSearchAisle, t,
                 "aisle " + std::to_string(aisle) + " searched " + std::to_string(searches) + " of " +
                     std::to_string(options_.max_searches_per_aisle) + " times and may still hold a wanted product");
          return current_;
        }
        MoveTo(SearchState::kExplore, t, "aisle " + std::to_string(aisle) + " searched");
        continue;
      }
      case SearchState::kFinishSearch:
        if (input.at_home) {
          MoveTo(SearchState::kDone, t, "at home");
          continue;
        }
        return current_ = {Action::Kind::kReturnHome, -1};
      case SearchState::kDone:
        return current_ = {Action::Kind::kStop, -1};
    }
  }
  return current_;
}

const AisleStatus* Deliberation::Find(const DeliberationInput& input, int aisle_id) {
  for (const AisleStatus& aisle : input.aisles) {
    if (aisle.id == aisle_id) return &aisle;
  }
  return nullptr;
}

int Deliberation::NearestAisle(const DeliberationInput& input, AisleFilter filter) const {
  int best = -1;
  std::tuple<int, bool, double> best_key(std::numeric_limits<int>::max(), false, 0.0);
  for (const AisleStatus& aisle : input.aisles) {
    const int searches = Searches(aisle);
    if (searches >= options_.max_searches_per_aisle) continue;
    if (filter == AisleFilter::kOfInterest && !aisle.of_interest) continue;
    if (filter == AisleFilter::kUnsearched && searches > 0) continue;
    // An aisle of interest is searched again at once (Section 3.6.3), so only distance counts
    // among them; otherwise the least searched first, so that a second round waits for the first.
    // With nothing of interest left, an aisle whose signs were not read (or say nothing of
    // categories) may still hold anything, and goes before one whose signs name other things.
    const std::tuple<int, bool, double> key(filter == AisleFilter::kOfInterest ? 0 : searches,
                                            filter == AisleFilter::kUnsearched && aisle.ruled_out, aisle.travel_m);
    if (best < 0 || key < best_key) best = aisle.id, best_key = key;
  }
  return best;
}

int Deliberation::NextAisle(const DeliberationInput& input) {
  int aisle = -1;
  switch (options_.strategy) {
    case SearchStrategy::kContext:
      aisle = NearestAisle(input, AisleFilter::kOfInterest);
      if (aisle >= 0) {
        next_reason_ = "aisle " + std::to_string(aisle) + " may hold a wanted product";
        return aisle;
      }
      if (input.frontier_left) return -1;
      aisle = NearestAisle(input, AisleFilter::kUnsearched);
      next_reason_ = "no frontier left and nothing of interest: nearest unsearched aisle " + std::to_string(aisle);
      return aisle;
    case SearchStrategy::kNearestAisle:
      aisle = NearestAisle(input, AisleFilter::kAny);
      next_reason_ = "nearest unsearched aisle " + std::to_string(aisle);
      return aisle;
    case SearchStrategy::kExploreAll:
      if (input.frontier_left) return -1;
      aisle = NearestAisle(input, AisleFilter::kAny);
      next_reason_ = "no frontier left: nearest unsearched aisle " + std::to_string(aisle);
      return aisle;
  }
  return -1;
}

}  // namespace contextslam::search
