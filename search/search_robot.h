#pragma once

// The product-search robot (the paper's Sections 3.1, 3.5 and 3.6): fed the robot's sensors one
// control cycle at a time, it maps with the online session, finds frontiers and aisles on the
// session's map, reads the aisles' signs through their context landmarks, decides what to do
// (search/deliberation.h), plans with OMPL and drives the plan. It sees only what a robot sees:
// scans, odometry, text and product tags; nothing of the simulator's truth.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "frontend/pose2.h"
#include "frontend/sensor_frame.h"
#include "pipeline/slam_session.h"
#include "search/aisles.h"
#include "search/deliberation.h"
#include "search/frontiers.h"
#include "search/path_follower.h"
#include "search/path_planner.h"
#include "search/product_catalog.h"
#include "search/travel_distance.h"
#include "search/traversability.h"

namespace contextslam::search {

struct SearchRobotOptions {
  pipeline::SessionOptions session;  // the online session the robot maps with
  RasterOptions raster;
  FrontierOptions frontiers;
  FrontierBlacklist::Options blacklist;
  AisleOptions aisles;
  DeliberationOptions deliberation;
  TraversabilityOptions traversability;
  PlannerOptions planner;
  FollowerOptions follower;
  // The map is read again (snapshot, frontiers, aisles, deliberation, path check) this often,
  // and whenever an action ends.
  double refresh_period_s = 1.0;
  // A frontier is driven to at the traversable point nearest its goal within this distance.
  double frontier_reach_m = 0.8;
  // Unknown cells this far beyond the robot's radius around it are taken as free (its footprint).
  double footprint_margin_m = 0.15;
  // An explore goal counts as reached when no frontier is left within this distance of it.
  double frontier_reached_radius_m = 0.6;
  // Stopped by an obstacle this long: plan around it; this long in all: the action failed.
  double blocked_replan_s = 3.0;
  double blocked_fail_s = 12.0;
  // Blocked, it first drives this far out along the nearest heading its scan shows free.
  double escape_distance_m = 0.3;
  double home_tolerance_m = 0.3;
  int home_attempts = 3;  // plans home that may fail before the robot stops where it is
  // A frontier whose reach point is this close is looked at by turning on the spot, to within
  // this heading.
  double look_instead_m = 0.3;
  double look_tolerance_rad = 0.2;
  // How far from an aisle's shelves its search lanes run, beyond the robot's clearance.
  double lane_margin_m = 0.05;
  // A search under way follows its aisle's far end when the map moves it by this much (and a
  // drive to read an aisle's signs, its middle).
  double search_extension_m = 0.5;
  // Exploring with the context strategy, the robot first drives into each aisle whose signs it
  // has not read (none names a category of the catalog), to its middle, once: a sign inside an
  // aisle is beyond the camera's range from its entrance, and which aisle to search is what the
  // signs are read for.
  bool read_aisle_signs = true;
  // When every frontier left is blacklisted and products are still wanted, the blacklist is
  // lifted, at most this many times a run.
  int frontier_ban_lifts = 2;
};

// A product tag seen by the robot's product camera, robot frame (x forward, y left), metres.
struct TagSighting {
  int tag = -1;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

// One wanted product and what became of it.
struct ProductOutcome {
  std::string name;
  bool found = false;
  double time_s = 0.0;  // when it was first seen
  // Aisle searches begun for it: while it was still wanted, of aisles the robot believed might
  // hold it (any aisle, for a strategy that reads no sign); a product seen without a search
  // of its own counts the look that found it as one.
  int attempts = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // map frame, where its tag was seen
};

// One aisle search.
struct AisleSearch {
  int aisle_id = -1;
  double start_s = 0.0;
  double end_s = -1.0;             // -1 while it runs
  bool completed = false;          // driven (else given up: not reached, or blocked in it)
  std::vector<std::string> texts;  // the aisle's context when the search began
};

// Something the robot did or met, for its record: "explore: drive 3.2 m to (4.1, 2.0)",
// "blocked 3 s: replanned", "plan failed to (1.0, 2.0)".
struct RobotEvent {
  double time_s = 0.0;
  std::string what;
};

class SearchRobot {
 public:
  // 'wanted' names products of 'catalog'; an unknown name is an error of the caller (checked by
  // UnknownProducts before).
  SearchRobot(const SearchRobotOptions& options, ProductCatalog catalog, const std::vector<std::string>& wanted);
  ~SearchRobot();

  // One control cycle at robot time 'time_s': 'frame' is the sensor frame that arrived since the
  // last cycle (null if none), 'tags' the product tags in view. Returns the command to drive
  // until the next cycle.
  VelocityCommand Update(double time_s, const frontend::SensorFrame* frame, const std::vector<TagSighting>& tags);

  // The search has ended: the deliberation is done, or the robot could not get home.
  bool Done() const { return stopped_ || deliberation_.state() == SearchState::kDone; }

  const std::vector<ProductOutcome>& products() const { return products_; }
  const std::vector<Transition>& transitions() const { return deliberation_.transitions(); }
  const std::vector<AisleSearch>& searches() const { return searches_; }
  const std::vector<Aisle>& aisles() const { return aisle_tracker_.aisles(); }
  // The robot's own estimate of where it drove: the session's pose at every cycle with a frame.
  const std::vector<frontend::StampedPose>& driven() const { return driven_; }
  // Wall time of every cycle, seconds (perception, mapping, planning and control).
  const std::vector<double>& cycle_seconds() const { return cycle_seconds_; }
  const std::vector<RobotEvent>& events() const { return events_; }
  // Planner calls, and how many found no path.
  int plans() const { return plans_; }
  int failed_plans() const { return failed_plans_; }
  // Texts of the landmarks that matched a wanted product's category (for the picture).
  std::vector<std::string> MatchedTexts() const;
  pipeline::SlamSession& session() { return *session_; }

 private:
  void Refresh(double time_s, const frontend::Pose2& pose);
  void Deliberate(double time_s, const frontend::Pose2& pose, bool action_done);
  void StartAction(const Action& action, double time_s, const frontend::Pose2& pose);
  bool StartExplore(double time_s, const frontend::Pose2& pose);
  // Drives into the nearest aisle whose signs are unread (SearchRobotOptions::read_aisle_signs);
  // false when there is none, or no path into it.
  bool StartReadingSigns(const frontend::Pose2& pose);
  bool StartAisleSearch(int aisle_id, double time_s, const frontend::Pose2& pose);
  struct AisleSearchPlan {
    int aisle_id = -1;
    Eigen::Vector2d near_m, far_m;  // the centre line's ends, the robot entering at near
    double width_m = 0.0;
    int leg = 0;           // 0: to the first lane, 1: along it, 2: across, 3: back along the second
    bool entered = false;  // the robot reached the first lane: the search has begun
    // The first lane's start had no path: entering at the other end (once; the choice of end
    // by path length in StartAisleSearch does not count).
    bool reversed = false;
  };
  Eigen::Vector2d SearchLegTarget(const AisleSearchPlan& plan, int leg) const;
  bool StartSearchLeg(const frontend::Pose2& pose);
  void ExtendSearch(const frontend::Pose2& pose);
  void CountAttempts(const Aisle& aisle);
  // Closes the search under way; 'completed' counts it as one of the aisle's searches.
  void EndSearch(double time_s, bool completed);
  const Aisle* FindAisle(int id) const;
  bool DriveTo(const Eigen::Vector2d& goal_m, const frontend::Pose2& pose);
  // Whether the action under way has ended (an explore goal that ends with its frontier still
  // there counts as a failure against it).
  bool ActionDone(double time_s, const frontend::Pose2& pose);
  bool FrontierStillThere() const;
  // Getting out of a corner: turning to the nearest heading the last scan shows free, then
  // forwards.
  struct Escape {
    double heading_rad = 0.0;
    Eigen::Vector2d from_m = Eigen::Vector2d::Zero();
    bool done = false;
  };
  std::optional<Escape> StartEscape(const frontend::Pose2& pose) const;
  VelocityCommand EscapeCommand(const frontend::Pose2& pose);
  // Whether the aisle search under way may end early: the aisle's sign is read and matches
  // nothing still wanted (context strategy only).
  bool SearchNoLongerUseful(const frontend::Pose2& pose) const;
  void SeeTags(double time_s, const frontend::Pose2& pose, const std::vector<TagSighting>& tags);
  std::vector<std::string> WantedCategories() const;
  bool MayHoldWanted(const Aisle& aisle) const;

  SearchRobotOptions options_;
  ProductCatalog catalog_;
  std::vector<std::string> catalog_categories_;  // every category it names
  std::vector<const CatalogProduct*> wanted_;
  std::vector<ProductOutcome> products_;
  std::unique_ptr<pipeline::SlamSession> session_;
  Deliberation deliberation_;
  AisleTracker aisle_tracker_;
  FrontierBlacklist blacklist_;
  int ban_lifts_ = 0;
  PathFollower follower_;

  std::optional<frontend::Pose2> home_;
  std::optional<frontend::LaserScan> last_scan_;
  std::shared_ptr<TraversabilityMap> map_;
  // Path lengths over map_ from the robot's pose at the refresh that made map_: deliberation
  // and the action it starts read the same field in the same cycle.
  std::optional<TravelDistanceField> field_;
  struct ReachableFrontier {
    Frontier frontier;
    Eigen::Vector2d reach_m;  // the traversable point nearest its goal
  };
  std::vector<ReachableFrontier> frontiers_;
  std::vector<mapping::ContextLandmark> landmarks_;
  double last_refresh_s_ = -1e9;
  Action action_;
  bool acting_ = false;
  std::optional<Eigen::Vector2d> explore_goal_;
  std::optional<int> reading_aisle_;    // exploring: driving into this aisle to read its signs
  Eigen::Vector2d reading_target_m_;    // the aisle's middle it drives to
  int reading_retargets_ = 0;           // times that middle moved as the map showed more of the aisle
  std::vector<int> read_aisles_;        // the aisles driven into for their signs (one try each)
  std::optional<double> look_heading_;  // turning on the spot to look at a frontier
  std::optional<AisleSearchPlan> search_plan_;
  std::optional<Escape> escape_;
  int home_failures_ = 0;
  bool action_failed_ = false;  // the action under way could not be carried out
  bool stopped_ = false;
  std::vector<int> searches_per_aisle_;  // by aisle id
  std::vector<AisleSearch> searches_;
  double blocked_since_s_ = -1.0;
  bool replanned_while_blocked_ = false;
  int plans_ = 0;
  int failed_plans_ = 0;
  std::uint32_t plan_seed_ = 0;
  std::vector<frontend::StampedPose> driven_;
  std::vector<double> cycle_seconds_;
  std::vector<RobotEvent> events_;
  double now_s_ = 0.0;  // the time of the cycle under way, for events
  void Note(std::string what) { events_.push_back({now_s_, std::move(what)}); }
};

// The names in 'wanted' that 'catalog' does not list.
std::vector<std::string> UnknownProducts(const ProductCatalog& catalog, const std::vector<std::string>& wanted);

}  // namespace contextslam::search
