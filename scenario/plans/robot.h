// The robot the plans of one episode act on (thesis 4.2: CRAM's process modules and belief
// state): the world, the process modules (Embodiment), perception, the decision sources, the
// situation learned models see, and the robot's belief — objects it has perceived, containers
// it opened. Plans reach it through robot(), like CRAM's global process modules; a RobotScope
// makes one current for the plan thread.
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenario/plans/decision_sources.h"
#include "scenario/plans/designator.h"
#include "scenario/process/embodiment.h"
#include "scenario/world/perception.h"
#include "scenario/world/world.h"

namespace autoexp::scenario::plans {

/// Tunable settings of the table-setting plans (metres, radians, counts).
struct PlanConfig {
  int search_retries = 1;      ///< looks again at a place after a miss (perception noise)
  int boxed_in_drives = 6;     ///< drives without a path from one pose before it counts as boxed in
  int grasp_retries = 1;       ///< same grasp again after a manipulation failure
  int regrasp_retries = 2;     ///< re-grasps of a lost object during transport
  int placement_attempts = 6;  ///< spots (each approached anew) tried per placement
  double torso_height = 0.25;  ///< torso lift used while working (m)
  /// Grasping low (below about 0.6 m: the lower drawers, shelves and racks) the torso goes
  /// down to the object's height plus this (the shoulders then ~0.45 m above the object).
  double grasp_torso_offset = -0.34;
  double side_grasp_tilt = 0.5;       ///< side grasps tipped down by this (rad)
  double placement_clearance = 0.02;  ///< free margin around a placed object's footprint
  double placement_lift = 0.002;      ///< put-down height above the surface (m)
  double door_margin = 0.04;          ///< doors are opened this far beyond their open degree
  /// Turns (rad about the vertical) of a held object tried in turn when putting it down fails
  /// for an unreachable orientation.
  std::vector<double> placement_turns{0.0, 0.4, -0.4, 0.8, -0.8};

  /// The torso lift for grasping an object that rests at height `z` (m).
  double grasp_torso(double z) const {
    return std::clamp(z + grasp_torso_offset, 0.0, torso_height);
  }
};

/// True when a drive failed without the base moving because none can start from where it
/// stands: the path search from there was exhausted, the base touches something it could not
/// back away from (a cup fallen against it), or an empty arm could not be parked for driving
/// (beside an open drawer). Such drives count towards being boxed in.
bool no_drive_from_here(const Outcome& navigation);

/// Everything the plans of one episode act on. The references must outlive it.
class Robot {
 public:
  Robot(World& world, Embodiment& body, scenario::Perception& perception,
        DecisionSources& decisions, Situation situation, PlanConfig config = {});

  World& world() { return *world_; }
  const KnowledgeBase& knowledge() const { return world_->knowledge(); }
  Embodiment& body() { return *body_; }
  scenario::Perception& perception() { return *perception_; }
  DecisionSources& decisions() { return *decisions_; }
  const Situation& situation() const { return situation_; }
  const PlanConfig& config() const { return config_; }
  /// Arm names of the robot ("left", "right").
  const std::vector<std::string>& arms() const { return arms_; }

  // --- belief state ---
  /// Remembers a perceived object (by its name) with its newest designator.
  void believe(const Designator& object);
  /// The newest designator of a perceived object, if any.
  std::optional<Designator> belief(const std::string& name) const;
  /// Containers the robot opened and has not closed yet, in opening order.
  const std::vector<std::string>& open_containers() const { return opened_; }
  void opened(const std::string& container);
  void closed(const std::string& container);
  /// Objects already placed at their destination (not to be fetched again).
  std::set<std::string>& placed() { return placed_; }
  /// Counts the drives from `from` that found no path; the count starts afresh when the robot
  /// stands elsewhere or closes a container.
  void note_drive(const Vec3& from, bool found_no_path);
  /// Drives from `from` that found no path, in a row.
  int drives_without_path(const Vec3& from) const;
  /// True when the last `boxed_in_drives` drives from where the robot stands found no path.
  bool boxed_in();
  /// Where each held object was picked up (its perceived designator then), by object name:
  /// where it goes back when a fetch is abandoned.
  std::map<std::string, Designator>& picked_from() { return picked_from_; }
  /// Counts one look for objects of `type` at `location` (each perception of a search).
  void looked_for(const std::string& type, const std::string& location);
  /// Looks for objects of `type` at `location` so far in the episode.
  int looks_for(const std::string& type, const std::string& location) const;

 private:
  World* world_;
  Embodiment* body_;
  scenario::Perception* perception_;
  DecisionSources* decisions_;
  Situation situation_;
  PlanConfig config_;
  std::vector<std::string> arms_;
  std::map<std::string, Designator> beliefs_;
  std::vector<std::string> opened_;
  std::set<std::string> placed_;
  std::map<std::string, Designator> picked_from_;
  std::map<std::pair<std::string, std::string>, int> looks_;  // by (object type, location)
  Vec3 no_path_from_{};
  int no_path_drives_ = 0;
};

/// The current robot; throws std::logic_error when no RobotScope is active.
Robot& robot();

/// Makes `robot` the current one until destroyed (nests).
class RobotScope {
 public:
  explicit RobotScope(Robot& robot);
  ~RobotScope();
  RobotScope(const RobotScope&) = delete;
  RobotScope& operator=(const RobotScope&) = delete;

 private:
  Robot* previous_;
};

}  // namespace autoexp::scenario::plans
