#include "search/deliberation.h"

#include <gtest/gtest.h>

namespace contextslam::search {
namespace {

using Kind = Action::Kind;
using State = SearchState;

AisleStatus Aisle(int id, bool of_interest, double travel_m, int searches = 0) {
  AisleStatus aisle;
  aisle.id = id;
  aisle.of_interest = of_interest;
  aisle.travel_m = travel_m;
  aisle.searches = searches;
  return aisle;
}

DeliberationInput Input(double time_s, std::vector<AisleStatus> aisles, bool frontier_left = true,
                        bool action_done = false) {
  DeliberationInput input;
  input.time_s = time_s;
  input.aisles = std::move(aisles);
  input.frontier_left = frontier_left;
  input.action_done = action_done;
  return input;
}

// Runs one step and checks the action it asks for.
void ExpectAction(Deliberation* d, const DeliberationInput& input, Kind kind, int aisle_id = -1) {
  const Action action = d->Step(input);
  EXPECT_EQ(action.kind, kind) << "at t = " << input.time_s;
  if (kind == Kind::kSearchAisle) {
    EXPECT_EQ(action.aisle_id, aisle_id) << "at t = " << input.time_s;
  }
}

// A transition expected: when, between which states, and a part of its reason.
struct Expected {
  double time_s;
  State from, to;
  std::string reason_part;
};

void ExpectTransitions(const Deliberation& d, const std::vector<Expected>& expected) {
  const std::vector<Transition>& got = d.transitions();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].time_s, expected[i].time_s) << i;
    EXPECT_EQ(got[i].from, expected[i].from) << i << ": " << SearchStateName(got[i].from);
    EXPECT_EQ(got[i].to, expected[i].to) << i << ": " << SearchStateName(got[i].to);
    EXPECT_NE(got[i].reason.find(expected[i].reason_part), std::string::npos) << i << ": " << got[i].reason;
  }
}

TEST(Deliberation, NamesItsStates) {
  EXPECT_STREQ(SearchStateName(State::kExplore), "explore");
  EXPECT_STREQ(SearchStateName(State::kAisleFound), "aisle-found");
  EXPECT_STREQ(SearchStateName(State::kSearchAisle), "search-aisle");
  EXPECT_STREQ(SearchStateName(State::kFinishSearch), "finish-search");
  EXPECT_STREQ(SearchStateName(State::kDone), "done");
}

TEST(Deliberation, ContextSearchesAislesOfInterestNearestFirstThenTheRestBeforeFinishing) {
  DeliberationOptions options;
  options.strategy = SearchStrategy::kContext;
  options.max_searches_per_aisle = 2;
  Deliberation d(options);
  ExpectAction(&d, Input(0, {}), Kind::kExplore);
  ExpectAction(&d, Input(1, {Aisle(0, false, 2.0)}), Kind::kExplore);  // nothing of interest yet
  EXPECT_EQ(d.state(), State::kExplore);
  // Two aisles of interest appear: the nearer first, at once, though exploring had not ended.
  ExpectAction(&d, Input(2, {Aisle(0, false, 2.0), Aisle(1, true, 8.0), Aisle(2, true, 5.0)}), Kind::kSearchAisle, 2);
  EXPECT_EQ(d.state(), State::kSearchAisle);
  ExpectAction(&d, Input(3, {Aisle(0, false, 2.0), Aisle(1, true, 7.0), Aisle(2, true, 0.0)}), Kind::kSearchAisle, 2);
  // Its product found (no longer of interest): the other aisle of interest.
  ExpectAction(&d, Input(4, {Aisle(0, false, 2.0), Aisle(1, true, 3.0), Aisle(2, false, 0.0, 1)}, true, true),
               Kind::kSearchAisle, 1);
  // Still wanted after one search: searched again (n = 2); the input's counts lag behind.
  ExpectAction(&d, Input(5, {Aisle(0, false, 2.0), Aisle(1, true, 0.0), Aisle(2, false, 3.0)}, true, true),
               Kind::kSearchAisle, 1);
  // After n searches it is given up; frontiers remain, so explore.
  ExpectAction(&d, Input(6, {Aisle(0, false, 2.0), Aisle(1, true, 0.0), Aisle(2, false, 3.0)}, true, true),
               Kind::kExplore);
  // No frontier left: the unsearched aisle, though not of interest.
  ExpectAction(&d, Input(7, {Aisle(0, false, 2.0), Aisle(1, true, 0.0), Aisle(2, false, 3.0)}, false),
               Kind::kSearchAisle, 0);
  ExpectAction(&d, Input(8, {Aisle(0, false, 0.0), Aisle(1, true, 2.0), Aisle(2, false, 3.0)}, false, true),
               Kind::kReturnHome);
  ExpectAction(&d, Input(9, {}, false), Kind::kReturnHome);
  DeliberationInput home = Input(10, {}, false);
  home.at_home = true;
  ExpectAction(&d, home, Kind::kStop);
  home.time_s = 11;
  ExpectAction(&d, home, Kind::kStop);
  EXPECT_EQ(d.state(), State::kDone);
  ExpectTransitions(d, {
                           {2, State::kExplore, State::kAisleFound, "aisle 2 may hold"},
                           {2, State::kAisleFound, State::kSearchAisle, "aisle 2"},
                           {4, State::kSearchAisle, State::kExplore, "aisle 2 searched"},
                           {4, State::kExplore, State::kAisleFound, "aisle 1 may hold"},
                           {4, State::kAisleFound, State::kSearchAisle, "aisle 1"},
                           {5, State::kSearchAisle, State::kSearchAisle, "aisle 1 searched 1 of 2 times"},
                           {6, State::kSearchAisle, State::kExplore, "aisle 1 searched"},
                           {7, State::kExplore, State::kAisleFound, "no frontier left"},
                           {7, State::kAisleFound, State::kSearchAisle, "aisle 0"},
                           {8, State::kSearchAisle, State::kExplore, "aisle 0 searched"},
                           {8, State::kExplore, State::kFinishSearch, "no frontier left"},
                           {10, State::kFinishSearch, State::kDone, "at home"},
                       });
}

// No frontier left and nothing of interest: an aisle whose signs name other categories waits
// behind one whose signs say nothing of what it holds, though that one is farther.
TEST(Deliberation, ContextSearchesAnAisleOfUnreadSignsBeforeOneItsSignsRuleOut) {
  DeliberationOptions options;
  options.strategy = SearchStrategy::kContext;
  options.max_searches_per_aisle = 1;
  Deliberation d(options);
  AisleStatus frozen = Aisle(0, false, 2.0);
  frozen.ruled_out = true;
  const AisleStatus unread = Aisle(1, false, 9.0);
  ExpectAction(&d, Input(0, {frozen, unread}), Kind::kExplore);  // frontiers first
  ExpectAction(&d, Input(1, {frozen, unread}, false), Kind::kSearchAisle, 1);
  ExpectAction(&d, Input(2, {frozen, Aisle(1, false, 0.0, 1)}, false, true), Kind::kSearchAisle, 0);
  // The baselines read no signs: the nearest first.
  options.strategy = SearchStrategy::kExploreAll;
  Deliberation blind(options);
  ExpectAction(&blind, Input(0, {frozen, unread}, false), Kind::kSearchAisle, 0);
}

TEST(Deliberation, FinishesAtOnceWhenAllProductsAreFound) {
  for (const SearchStrategy strategy :
       {SearchStrategy::kContext, SearchStrategy::kNearestAisle, SearchStrategy::kExploreAll}) {
    DeliberationOptions options;
    options.strategy = strategy;
    Deliberation d(options);
    ExpectAction(&d, Input(0, {Aisle(0, true, 1.0)}, false), Kind::kSearchAisle, 0);
    DeliberationInput found = Input(1, {Aisle(0, true, 1.0)}, false);  // mid-aisle: the search is not done
    found.all_products_found = true;
    ExpectAction(&d, found, Kind::kReturnHome);
    found.time_s = 2;
    found.at_home = true;
    ExpectAction(&d, found, Kind::kStop);
    ExpectTransitions(d, {
                             {0, State::kExplore, State::kAisleFound, "aisle 0"},
                             {0, State::kAisleFound, State::kSearchAisle, "aisle 0"},
                             {1, State::kSearchAisle, State::kFinishSearch, "all products found"},
                             {2, State::kFinishSearch, State::kDone, "at home"},
                         });
  }
}

TEST(Deliberation, AllProductsFoundWhileExploringFinishesToo) {
  Deliberation d;
  ExpectAction(&d, Input(0, {}), Kind::kExplore);
  DeliberationInput found = Input(1, {});
  found.all_products_found = true;
  found.at_home = true;  // already there: Done in the same step
  ExpectAction(&d, found, Kind::kStop);
  ExpectTransitions(d, {
                           {1, State::kExplore, State::kFinishSearch, "all products found"},
                           {1, State::kFinishSearch, State::kDone, "at home"},
                       });
}

TEST(Deliberation, NearestAisleSearchesEveryAisleAsFoundIgnoringSigns) {
  DeliberationOptions options;
  options.strategy = SearchStrategy::kNearestAisle;
  Deliberation d(options);
  ExpectAction(&d, Input(0, {}), Kind::kExplore);
  ExpectAction(&d, Input(1, {Aisle(0, true, 9.0), Aisle(1, false, 4.0)}), Kind::kSearchAisle, 1);
  ExpectAction(&d, Input(2, {Aisle(0, true, 3.0), Aisle(1, false, 0.0)}, true, true), Kind::kSearchAisle, 0);
  ExpectAction(&d, Input(3, {Aisle(0, true, 0.0), Aisle(1, false, 3.0)}, true, true), Kind::kExplore);
  ExpectAction(&d, Input(4, {Aisle(0, true, 0.0), Aisle(1, false, 3.0), Aisle(2, false, 6.0)}), Kind::kSearchAisle, 2);
  ExpectAction(&d, Input(5, {Aisle(0, true, 6.0), Aisle(1, false, 3.0), Aisle(2, false, 0.0)}, false, true),
               Kind::kReturnHome);  // n = 1: each searched once
  ExpectTransitions(d, {
                           {1, State::kExplore, State::kAisleFound, "nearest unsearched aisle 1"},
                           {1, State::kAisleFound, State::kSearchAisle, "aisle 1"},
                           {2, State::kSearchAisle, State::kExplore, "aisle 1 searched"},
                           {2, State::kExplore, State::kAisleFound, "aisle 0"},
                           {2, State::kAisleFound, State::kSearchAisle, "aisle 0"},
                           {3, State::kSearchAisle, State::kExplore, "aisle 0 searched"},
                           {4, State::kExplore, State::kAisleFound, "aisle 2"},
                           {4, State::kAisleFound, State::kSearchAisle, "aisle 2"},
                           {5, State::kSearchAisle, State::kExplore, "aisle 2 searched"},
                           {5, State::kExplore, State::kFinishSearch, "no frontier left"},
                       });
}

TEST(Deliberation, ExploreAllExploresFirstThenSearchesAislesNearestFirstUpToNTimes) {
  DeliberationOptions options;
  options.strategy = SearchStrategy::kExploreAll;
  options.max_searches_per_aisle = 2;
  Deliberation d(options);
  ExpectAction(&d, Input(0, {Aisle(0, true, 2.0), Aisle(1, false, 5.0)}), Kind::kExplore);
  ExpectAction(&d, Input(1, {Aisle(0, true, 2.0), Aisle(1, false, 5.0)}, true, true), Kind::kExplore);
  ExpectAction(&d, Input(2, {Aisle(0, true, 6.0), Aisle(1, false, 5.0)}, false), Kind::kSearchAisle, 1);
  // The searched aisle is nearest now, but the other one has its first search before.
  ExpectAction(&d, Input(3, {Aisle(0, true, 6.0), Aisle(1, false, 0.0, 1)}, false, true), Kind::kSearchAisle, 0);
  ExpectAction(&d, Input(4, {Aisle(0, true, 0.0, 1), Aisle(1, false, 6.0, 1)}, false, true), Kind::kSearchAisle, 0);
  ExpectAction(&d, Input(5, {Aisle(0, true, 0.0, 2), Aisle(1, false, 6.0, 1)}, false, true), Kind::kSearchAisle, 1);
  ExpectAction(&d, Input(6, {Aisle(0, true, 6.0, 2), Aisle(1, false, 0.0, 2)}, false, true), Kind::kReturnHome);
  ASSERT_EQ(d.transitions().size(), 2u + 3 * 3 + 2);  // the first search, three more, and the finish
  EXPECT_EQ(d.transitions().front().time_s, 2);
  EXPECT_NE(d.transitions().front().reason.find("no frontier left"), std::string::npos);
  EXPECT_EQ(d.transitions().back().to, State::kFinishSearch);
  EXPECT_EQ(d.transitions().back().time_s, 6);
}

}  // namespace
}  // namespace contextslam::search

namespace contextslam::search {
namespace {

// A search that never got to its aisle (no path, blocked on the way) is not a search: the
// aisle is tried again, and given up on after max_failed_searches_per_aisle failures.
TEST(Deliberation, ASearchThatFailedIsTriedAgainThenGivenUp) {
  DeliberationOptions options;
  options.max_failed_searches_per_aisle = 2;
  Deliberation d(options);
  ExpectAction(&d, Input(1.0, {Aisle(0, true, 4.0)}), Kind::kSearchAisle, 0);
  DeliberationInput failed = Input(2.0, {Aisle(0, true, 4.0)}, true, true);
  failed.action_failed = true;
  ExpectAction(&d, failed, Kind::kSearchAisle, 0);  // not searched: tried again
  failed.time_s = 3.0;
  ExpectAction(&d, failed, Kind::kExplore);  // two failures: given up, as if searched
  ExpectTransitions(d, {{1.0, State::kExplore, State::kAisleFound, "aisle 0"},
                        {1.0, State::kAisleFound, State::kSearchAisle, "aisle 0"},
                        {2.0, State::kSearchAisle, State::kExplore, "not reached (1 of 2"},
                        {2.0, State::kExplore, State::kAisleFound, "aisle 0"},
                        {2.0, State::kAisleFound, State::kSearchAisle, "aisle 0"},
                        {3.0, State::kSearchAisle, State::kExplore, "not reached (2 of 2"}});
}

}  // namespace
}  // namespace contextslam::search
