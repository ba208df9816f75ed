#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace contextslam::search {

// The action-deliberation state machine of the paper's Figure 3.
enum class SearchState { kExplore, kAisleFound, kSearchAisle, kFinishSearch, kDone };
const char* SearchStateName(SearchState state);  // "explore", "aisle-found", ...

enum class SearchStrategy {
  kContext,       // search the aisles whose signs match a wanted product, nearest first
  kNearestAisle,  // ignore the signs: search every aisle, nearest first, as found
  kExploreAll,    // explore until no frontier remains, then search aisles nearest first
};

// The strategy of a command-line name ("context", "nearest-aisle", "explore-all"), or nothing.
std::optional<SearchStrategy> ParseSearchStrategy(const std::string& name);

// What the deliberation knows of one aisle at a step.
struct AisleStatus {
  int id = -1;
  bool of_interest = false;  // may hold a product still wanted (context strategy)
  // Its signs name categories of the catalog, but none that a product still wanted is under
  // with probability φ_min or more: read, and found to hold other things (context strategy).
  bool ruled_out = false;
  int searches = 0;       // times searched so far
  double travel_m = 0.0;  // estimated path length from the robot to its nearer entrance
};

// Everything the deliberation decides on, at one step.
struct DeliberationInput {
  double time_s = 0.0;
  std::vector<AisleStatus> aisles;
  bool frontier_left = true;  // a reachable, not blacklisted frontier exists
  bool all_products_found = false;
  bool action_done = false;  // the action last asked for has ended (reached, searched, failed)
  // With action_done: it ended without being carried out (no path, blocked on the way); a
  // search that failed is not a search.
  bool action_failed = false;
  bool at_home = false;
};

struct Action {
  enum class Kind { kExplore, kSearchAisle, kReturnHome, kStop };
  Kind kind = Kind::kExplore;
  int aisle_id = -1;  // kSearchAisle
};

struct Transition {
  double time_s = 0.0;
  SearchState from = SearchState::kExplore;
  SearchState to = SearchState::kExplore;
  std::string reason;  // e.g. "aisle 2 matches CEREAL", "all products found", "no frontier left"
};

struct DeliberationOptions {
  SearchStrategy strategy = SearchStrategy::kContext;
  int max_searches_per_aisle = 1;  // n of the paper
  // Searches of an aisle that may fail (it could not be reached) before it is given up on.
  int max_failed_searches_per_aisle = 3;
};

class Deliberation {
 public:
  explicit Deliberation(const DeliberationOptions& options = {});
  // One step: updates the state from 'input' and says what to do now. Keeps asking for the
  // same action until input.action_done.
  Action Step(const DeliberationInput& input);
  SearchState state() const { return state_; }
  const std::vector<Transition>& transitions() const { return transitions_; }

 private:
  void MoveTo(SearchState to, double time_s, std::string reason);
  // Times 'aisle' was searched: the input's count, or the searches this deliberation saw end.
  int Searches(const AisleStatus& aisle) const;
  static const AisleStatus* Find(const DeliberationInput& input, int aisle_id);
  enum class AisleFilter { kOfInterest, kUnsearched, kAny };
  // The nearest aisle searched fewer than max_searches_per_aisle times that passes 'filter'
  // (for kAny and kUnsearched the least searched first; for kUnsearched those whose signs were not
  // ruled out before those whose were), or -1.
  int NearestAisle(const DeliberationInput& input, AisleFilter filter) const;
  // The aisle the strategy searches next from Explore, or -1 (explore on, or finish); sets
  // next_reason_.
  int NextAisle(const DeliberationInput& input);

  DeliberationOptions options_;
  SearchState state_ = SearchState::kExplore;
  std::vector<Transition> transitions_;
  Action current_;
  std::map<int, int> completed_searches_;  // aisle id -> searches that ended
  std::map<int, int> failed_searches_;     // aisle id -> searches that did not get there
  std::string next_reason_;
};

}  // namespace contextslam::search
