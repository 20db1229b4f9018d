// Robot: the episode's process modules and belief state, and the current-robot scope.
#include "scenario/plans/robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoexp::scenario::plans {

namespace {
thread_local Robot* g_robot = nullptr;
}  // namespace

Robot::Robot(World& world, Embodiment& body, scenario::Perception& perception,
             DecisionSources& decisions, Situation situation, PlanConfig config)
    : world_(&world),
      body_(&body),
      perception_(&perception),
      decisions_(&decisions),
      situation_(std::move(situation)),
      config_(config) {
  for (int a = 0; a < body.robot().arm_count(); ++a) arms_.push_back(body.arm_name(a));
}

void Robot::believe(const Designator& object) {
  const std::string name = object.text("name");
  if (name.empty()) return;
  const auto it = beliefs_.find(name);
  if (it == beliefs_.end()) {
    beliefs_.emplace(name, object);
  } else {
    it->second = object;
  }
}

std::optional<Designator> Robot::belief(const std::string& name) const {
  const auto it = beliefs_.find(name);
  if (it == beliefs_.end()) return std::nullopt;
  return it->second.current();
}

void Robot::opened(const std::string& container) {
  if (std::find(opened_.begin(), opened_.end(), container) == opened_.end()) {
    opened_.push_back(container);
  }
}

void Robot::closed(const std::string& container) {
  opened_.erase(std::remove(opened_.begin(), opened_.end(), container), opened_.end());
  no_path_drives_ = 0;  // the way may be free now
}

void Robot::looked_for(const std::string& type, const std::string& location) {
  ++looks_[{type, location}];
}

int Robot::looks_for(const std::string& type, const std::string& location) const {
  const auto it = looks_.find({type, location});
  return it == looks_.end() ? 0 : it->second;
}

bool no_drive_from_here(const Outcome& navigation) {
  if (navigation.motion != planner::MotionStatus::kPlanningFailed) return false;
  // (The base planner's words for an exhausted search and for a start it could not back out
  // of, not a blocked goal; navigate's for an arm it could not park.)
  return navigation.detail.rfind("no path", 0) == 0 ||
         navigation.detail.rfind("start in collision", 0) == 0 ||
         navigation.detail.rfind("parking the ", 0) == 0;
}

namespace {
bool same_stand(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]) < 0.02 && std::abs(a[2] - b[2]) < 0.05;
}
}  // namespace

void Robot::note_drive(const Vec3& from, bool found_no_path) {
  if (!found_no_path) {
    no_path_drives_ = 0;
    return;
  }
  if (no_path_drives_ == 0 || !same_stand(from, no_path_from_)) {
    no_path_from_ = from;
    no_path_drives_ = 0;
  }
  ++no_path_drives_;
}

int Robot::drives_without_path(const Vec3& from) const {
  return no_path_drives_ > 0 && same_stand(from, no_path_from_) ? no_path_drives_ : 0;
}

bool Robot::boxed_in() {
  return drives_without_path(world_->base_pose()) >= config_.boxed_in_drives;
}

Robot& robot() {
  if (!g_robot) throw std::logic_error("a table-setting plan ran without a current robot");
  return *g_robot;
}

RobotScope::RobotScope(Robot& robot) : previous_(g_robot) { g_robot = &robot; }
RobotScope::~RobotScope() { g_robot = previous_; }

}  // namespace autoexp::scenario::plans
