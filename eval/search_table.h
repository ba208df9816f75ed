#pragma once

// The paper's search experiments (Tables 1 and 2) as one file each: a store, its catalog, the
// products whose combinations are searched for, how many trials, which have people, and the
// strategies compared.
//
//   world: ../worlds/store-like.yaml            # the store; paths relative to this file
//   people_world: ../worlds/store-like-walkers.yaml  # the same store with walkers (optional)
//   catalog: store-like-products.yaml
//   products: [tea, cereal, pasta, household]
//   combinations: [3, 4]     # every combination of 3, then of 4 products (default: all of them)
//   trials: 2                # per combination
//   people: 3                # trials with people walk 1, 2, … up to this many, cycling
//   people_trials: half      # none, half (the second half of each combination's trials) or all
//   strategies: [context, nearest-aisle, explore-all]
//   max_time: 1800           # robot seconds per trial

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frontend/input_error.h"

namespace contextslam::eval {

struct SearchTableSpec {
  std::string file;
  std::string world_path;
  std::string people_world_path;  // "" : trials with people use world_path
  std::string catalog_path;
  std::vector<std::string> products;
  std::vector<int> combination_sizes;
  int trials = 1;
  int people = 0;
  enum class PeopleTrials { kNone, kHalf, kAll } people_trials = PeopleTrials::kNone;
  std::vector<std::string> strategies = {"context"};
  double max_time_s = 1800.0;
};

frontend::Result<SearchTableSpec> LoadSearchTable(const std::string& path);

// One search of a table: a combination of products, a trial of it, a strategy.
struct SearchTrial {
  std::string key;  // "context-03-1": strategy, combination number, trial
  std::string strategy;
  std::vector<std::string> products;
  int combination = 0;
  int trial = 0;
  int people = 0;  // walkers in it (0: the world without people)
  std::uint64_t seed = 0;
};

// Every trial of the table, strategy by strategy, combinations in order; the same seed for the
// same combination and trial under every strategy, so that they meet the same world.
std::vector<SearchTrial> ExpandSearchTrials(const SearchTableSpec& spec);

// Runs the trials not yet done into DIR/trials/KEY/ (search.json last, so a folder with it is
// done), at most 'jobs' child processes at once.
frontend::Result<int> RunSearchTable(const SearchTableSpec& spec, const std::string& dir, int jobs,
                                     const std::function<void(int done, int total)>& progress);

// The table in the paper's layout per strategy (attempts per product and trial, total time),
// means and standard deviations, and the strategies side by side; from DIR/trials/*/search.json.
frontend::Result<std::string> SearchTableMarkdown(const SearchTableSpec& spec, const std::string& dir);

}  // namespace contextslam::eval
