// The table-setting plans: search, fetch, pick up, transport, place, fetch-and-place,
// set-table.
#include "scenario/plans/table_setting.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "recorder/value.h"
#include "scenario/plans/failure_handling.h"
#include "scenario/plans/footprint.h"
#include "scenario/plans/process_plans.h"
#include "scenario/plans/robot.h"

namespace autoexp::scenario::plans {

namespace {

double wrap(double a) { return planner::wrap_angle(a); }

double yaw_of(const Pose& p) {
  const auto& q = p.quaternion;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

/// World position of a designator's perceived pose.
Vec3 position_of(const Designator& object) {
  const nlohmann::json& p = object.at("pose");
  return {p.at("x").get<double>(), p.at("y").get<double>(), p.at("z").get<double>()};
}

/// The location designator of a base pose candidate.
Designator base_designator(const BasePoseCandidate& c, const std::string& for_what) {
  return Designator::location({{"name", for_what},
                               {"pose", {{"x", c.x}, {"y", c.y}, {"yaw", c.yaw}}},
                               {"source", c.source}});
}

/// RTPs of where the robot stands relative to the thing it acts on.
void annotate_base(const BasePoseCandidate& c) {
  rtp("base-source", c.source);
  rtp("robot-object-distance", c.distance);
  rtp("robot-object-angle", c.angle);
  rtp("base-yaw-offset", c.yaw_offset);
}

/// RTPs of the current base pose relative to a point (the object's frame yaw given).
void annotate_relative_pose(double ox, double oy, double object_yaw) {
  const Vec3 base = robot().world().base_pose();
  const double dx = base[0] - ox, dy = base[1] - oy;
  const double c = std::cos(object_yaw), s = std::sin(object_yaw);
  rtp("robot-object-distance", std::hypot(dx, dy));
  rtp("robot-object-angle", wrap(std::atan2(oy - base[1], ox - base[0]) - base[2]));
  rtp("base-x-in-object", c * dx + s * dy);
  rtp("base-y-in-object", -s * dx + c * dy);
  rtp("base-yaw-in-object", wrap(base[2] - object_yaw));
  // The same as one pose of base_footprint in the frame "object" (what the report reads).
  const double rel_yaw = wrap(base[2] - object_yaw);
  rtp("base_pose_relative", recorder::Pose{"object", c * dx + s * dy, -s * dx + c * dy, 0.0, 0.0,
                                           0.0, std::sin(rel_yaw / 2), std::cos(rel_yaw / 2)});
  rtp("torso-height", robot().world().joint_position("torso_lift_joint"));
}

/// Moves the torso to `height` unless it is there already (within 1 cm).
void set_torso(double height) {
  if (std::abs(robot().world().joint_position("torso_lift_joint") - height) > 0.01) {
    move_torso(height);
  }
}

/// The first valid arm (with_context "valid-arms") that holds nothing, or "".
std::string free_arm() {
  Robot& r = robot();
  for (const auto& arm : DecisionSources::valid_arms(r.arms())) {
    if (r.body().held_object(r.body().arm(arm)).empty()) return arm;
  }
  return {};
}

/// The free arm to open or close `c` with: the one on a door handle's side when it is valid
/// and free, else free_arm().
std::string opening_arm(const Container& c) {
  Robot& r = robot();
  const std::string preferred = handle_side_arm(c);
  if (!preferred.empty()) {
    const auto valid = DecisionSources::valid_arms(r.arms());
    if (std::find(valid.begin(), valid.end(), preferred) != valid.end() &&
        r.body().held_object(r.body().arm(preferred)).empty()) {
      return preferred;
    }
  }
  return free_arm();
}

/// The arm holding `object`, or "".
std::string holding_arm(const std::string& object) {
  Robot& r = robot();
  for (const auto& arm : r.arms()) {
    if (r.body().held_object(r.body().arm(arm)) == object) return arm;
  }
  return {};
}

/// Backs every arm that holds nothing and is not parked out of contact and parks it.
void retract_empty_arms() {
  Robot& r = robot();
  for (const auto& arm : r.arms()) {
    const int a = r.body().arm(arm);
    if (!r.body().held_object(a).empty()) continue;
    const planner::RobotModel& model = r.body().robot();
    if ((model.arm_positions(r.body().data(), a) - model.arm(a).park).cwiseAbs().maxCoeff() <
        r.body().config().park_tolerance) {
      continue;  // parked
    }
    with_failure_handling(
        [&] {
          move_arm(Designator::action({{"arm", arm}, {"motion", "retract"}}));
        },
        on<ManipulationFailure>("leave", [](const auto&) { return Recovery::kGiveUp; }));
  }
}

/// Drives to the first reachable base pose of `poses` for acting on something; returns it.
BasePoseCandidate approach(Lazy<BasePoseCandidate> poses, const std::string& for_what) {
  if (!poses.has_solutions()) {
    throw SolutionsExhausted("no base pose to approach " + for_what, {{"location", for_what}});
  }
  BasePoseCandidate chosen = poses.next_solution();
  RetryCounter retract(1);
  with_failure_handling(
      [&] {
        annotate_base(chosen);
        navigate(base_designator(chosen, for_what));
      },
      // An empty arm that cannot be parked (left touching a door or drawer): back it out.
      on<PlanningFailed>("retract-arms",
                         [&](const auto&) {
                           if (retract.do_retry() == Recovery::kEscalate) {
                             return Recovery::kEscalate;
                           }
                           retract_empty_arms();
                           return Recovery::kRetry;
                         }),
      on<NavigationFailure>("next-base-pose", [&](const auto&) {
        if (!poses.has_solutions()) return Recovery::kEscalate;
        chosen = poses.next_solution();
        return Recovery::kRetry;
      }));
  return chosen;
}

/// Points the head at a world point (a location designator) named `what`.
void look_towards(const Vec3& point, const std::string& what) {
  look_at(Designator::location({{"name", what}, {"point", {point[0], point[1], point[2]}}}));
}

/// True when the floor-plane point (x, y) lies in the arm's reach ring around the base pose
/// `base` (the heuristic layer's reach_min .. reach_max).
bool in_reach(const Vec3& base, double x, double y) {
  const double d = std::hypot(x - base[0], y - base[1]);
  const HeuristicConfig& h = robot().decisions().config();
  return d >= h.reach_min && d <= h.reach_max;
}

/// Puts a held object back where it was picked up, when that is within reach of where the
/// robot stands. True when the hand is empty afterwards.
bool put_back(const std::string& arm, const std::string& name) {
  Robot& r = robot();
  const auto from = r.picked_from().find(name);
  if (from == r.picked_from().end() || !from->second.has("pose")) return false;
  const Designator& picked = from->second;
  const Vec3 at = position_of(picked);
  if (!in_reach(r.world().base_pose(), at[0], at[1])) return false;
  const double yaw = yaw_of(r.world().object_pose(name));
  with_failure_handling(
      [&] {
        put_down_object(arm, Designator::location({{"name", picked.text("location")},
                                                   {"object-pose",
                                                    {{"x", at[0]},
                                                     {"y", at[1]},
                                                     {"z", at[2] + r.config().placement_lift},
                                                     {"yaw", yaw}}}}));
      },
      on<PlanFailure>("drop", [](const PlanFailure&) { return Recovery::kGiveUp; }));
  return r.body().held_object(r.body().arm(arm)).empty();
}

/// Sets what `arm` holds (`name`) down instead of dropping it: back where it was picked up
/// when that is in reach, else anywhere free on `table` (if given); released where it is only
/// when neither works. A dropped object lands on the floor or on its side, where no later task
/// can use it.
void set_down(const std::string& arm, const std::string& name, const std::string& table) {
  Robot& r = robot();
  const int a = r.body().arm(arm);
  bool done = put_back(arm, name);
  if (!done && !table.empty()) {
    const std::optional<Designator> belief = r.belief(name);
    const Designator object =
        Designator::object({{"name", name}, {"type", belief ? belief->text("type") : ""}});
    with_failure_handling(
        [&] {
          place_object(object, Designator::location(
                                   {{"table", table}, {"anywhere", true}, {"within-reach", true}}));
        },
        on<PlanFailure>("drop", [](const PlanFailure&) { return Recovery::kGiveUp; }));
    // Set down, not set: a later task may fetch it from there.
    r.placed().erase(name);
    done = r.body().held_object(a).empty();
  }
  if (!done) r.body().release(a);
  park_arm(arm);
}

/// Sets what the arms hold down (clean-up of abandoned manipulation), see set_down().
void set_down_everything(const std::string& table) {
  Robot& r = robot();
  for (const auto& arm : r.arms()) {
    const std::string name = r.body().held_object(r.body().arm(arm));
    if (!name.empty()) set_down(arm, name, table);
  }
}

/// Moves `clutter` (in the way at a seat) with the free arm to a free spot on `table` outside
/// the seat areas (set down where it can be when that fails).
void move_out_of_the_way(const Designator& clutter, const std::string& table) {
  Robot& r = robot();
  const std::string arm = free_arm();
  if (arm.empty()) return;
  const std::string name = clutter.text("name");
  with_failure_handling(
      [&] {
        const Designator held = fetch_object(clutter.with("action", {{"arm", arm}}));
        place_object(held, Designator::location({{"table", table}, {"anywhere", true}}));
      },
      on<PlanFailure>("leave-it", [](const PlanFailure&) { return Recovery::kGiveUp; }));
  r.placed().erase(name);  // set aside, not set
  const std::string holding = holding_arm(name);
  if (!holding.empty()) set_down(holding, name, table);
}

std::vector<std::string> excluded_names(const Designator& object) {
  std::vector<std::string> out;
  const nlohmann::json ex = object.properties().value("exclude", nlohmann::json::array());
  for (const auto& e : ex) {
    if (e.is_string()) out.push_back(e.get<std::string>());
  }
  return out;
}

/// The planning scene believes a perceived object where perception saw it (upright).
void believe_in_scene(const Designator& perceived) {
  planner::PlanningScene& scene = robot().body().scene();
  const std::string name = perceived.text("name");
  try {
    scene.object_state(name);
  } catch (const std::invalid_argument&) {
    scene.register_object(name);
  }
  const Vec3 at = position_of(perceived);
  scene.add_object(name, planner::make_pose_rpy(Eigen::Vector3d(at[0], at[1], at[2]), 0, 0,
                                                perceived.at("pose").at("yaw").get<double>()));
}

/// The wanted instance itself when it is among the perceived matches, else the first match
/// that is not excluded.
Designator first_allowed(const std::vector<Designator>& matches, const Designator& wanted) {
  const std::string name = wanted.text("name");
  for (const auto& m : matches) {
    if (!name.empty() && m.text("name") == name) return m;
  }
  const std::vector<std::string> excluded = excluded_names(wanted);
  for (const auto& m : matches) {
    if (std::find(excluded.begin(), excluded.end(), m.text("name")) == excluded.end()) return m;
  }
  throw ObjectNotFound(
      "only excluded instances of " + wanted.text("type") + " seen",
      {{"object-type", wanted.text("type")}, {"location", wanted.text("location")}});
}

/// A low handle (the bottom drawer's, 0.37 m) lies below the arm's reach from the working
/// torso height: the torso goes down as for grasping an object there.
void torso_for_handle(const Container& c) {
  set_torso(robot().config().grasp_torso(c.handle_position[2]));
}

/// Closes `container` with `arm`. A door that stopped part of the way (the arm could not
/// follow its handle to the frame from where the robot stood) is grasped again from where the
/// robot now stands, once: from there the rest is short (campaign 11: a fridge closed from
/// below 0.3 closed 109 times in 109; from the open degree, 103 in 487).
void close_fully(const std::string& container, const std::string& arm) {
  Robot& r = robot();
  RetryCounter regrasp(1);
  double degree_before = r.world().opening_degree(container);
  const Container& c = r.knowledge().container(container);
  if (c.kind == Container::Kind::kPrismatic && r.world().is_open(container)) {
    // Standing over the drawer (to look into it) the robot is too close to follow it in:
    // back to the stand pose at its handle first.
    const Vec3 handle = r.world().site_pose(c.handle_site).position;
    const Vec3 base = r.world().base_pose();
    if (std::hypot(base[0] - handle[0], base[1] - handle[1]) <
        r.decisions().config().drawer_look_distance + 0.05) {
      approach(
          r.decisions().base_poses(
              Designator::location({{"name", container},
                                    {"knowledge-base-pose", handle_stand_pose(c, handle, arm)}}),
              handle[0], handle[1], "grasp", r.situation()),
          container);
    }
  }
  torso_for_handle(c);
  with_failure_handling([&] { close_container(container, arm); },
                        on<ManipulationFailure>("partly-closed", [&](const PlanFailure&) {
                          const double degree = r.world().opening_degree(container);
                          if (degree > degree_before - 0.05) return Recovery::kEscalate;
                          degree_before = degree;
                          return regrasp.do_retry();
                        }));
  set_torso(r.config().torso_height);
}

/// Goes to `container`'s handle and closes it with a free arm (left open if that fails).
void close_at_its_handle(const std::string& container) {
  Robot& r = robot();
  with_failure_handling(
      [&] {
        const Container& c = r.knowledge().container(container);
        const std::string arm = opening_arm(c);
        if (arm.empty()) throw ArticulationFailed("no free arm", {{"location", container}});
        // A drawer's handle has moved out with it; a door is closed from where it was opened.
        const Vec3 handle = c.kind == Container::Kind::kPrismatic
                                ? r.world().site_pose(c.handle_site).position
                                : c.handle_position;
        approach(
            r.decisions().base_poses(
                Designator::location({{"name", container},
                                      {"knowledge-base-pose", handle_stand_pose(c, handle, arm)}}),
                handle[0], handle[1], "grasp", r.situation()),
            container);
        close_fully(container, arm);
      },
      on<PlanFailure>("leave-open", [](const PlanFailure&) { return Recovery::kGiveUp; }));
}

/// Containers standing open (the robot's or not) other than `keep`'s: doors and drawers that
/// may cover the floor in front of a place.
std::vector<std::string> other_open_containers(const std::string& keep) {
  Robot& r = robot();
  std::vector<std::string> out;
  for (const auto& name : r.knowledge().containers()) {
    if (name != keep && r.world().opening_degree(name) > 0.02) out.push_back(name);
  }
  return out;
}

/// Whether `failure` says the robot touched a container standing open other than `keep`.
bool names_open_container(const PlanFailure& failure, const std::string& keep) {
  const std::string what = failure.what();
  for (const auto& other : other_open_containers(keep)) {
    if (what.find("touches " + robot().knowledge().container(other).body) != std::string::npos)
      return true;
  }
  return false;
}

}  // namespace

// --- search ------------------------------------------------------------------------------

const Plan<Designator(const Designator&, const Designator&)> inspect_location{
    "InspectingLocation",
    {"object", "location"},
    [](const Designator& object, const Designator& where) -> Designator {
      Robot& r = robot();
      const std::string name = where.text("name");
      const Location& location = r.knowledge().location(name);
      Pose region = r.world().site_pose(location.site);
      rtp("object-type", object.text("type"));
      rtp("location", name);
      rtp("location-prior", where.get<double>("prior").value_or(0.0));
      rtp("location-source", where.text("source"));
      rtp("container-state", location.is_container()
                                 ? (r.world().is_open(location.container) ? "open" : "closed")
                                 : "none");
      // Approach the place: a pose from which the region can be seen (and reached); for a
      // closed container the semantic map's stand pose at its handle comes first.
      const bool closed = location.is_container() && !r.world().is_open(location.container);
      const std::string arm =
          closed ? opening_arm(r.knowledge().container(location.container)) : std::string();
      if (closed && arm.empty()) {
        throw ArticulationFailed("no free arm to open " + location.container, {{"location", name}});
      }
      Designator target = where;
      if (closed) {
        const Container& c = r.knowledge().container(location.container);
        target = where.with("knowledge-base-pose", handle_stand_pose(c, c.handle_position, arm));
      }
      // A closed container is approached to be opened; an open one (or a surface) only to be
      // looked into — from farther back, clear of a door standing open in front of it.
      approach(r.decisions().base_poses(target, region.position[0], region.position[1],
                                        closed ? "grasp" : "look", r.situation()),
               name);
      // Open its container if needed; closed again if the object is not found here.
      CleanupHandle close_again;
      if (closed) {
        // Drawers all the way (their inside comes out from under the counter top), doors a
        // little beyond the degree from which the inside is accessible (knowledge base). A door
        // that stops short of that but at it is good enough to look in: the search goes on.
        const Container& c = r.knowledge().container(location.container);
        const std::string container_name = location.container;
        // A door moved part of the way is grasped again from where the robot now stands.
        RetryCounter regrasp_door(1);
        double degree_before = r.world().opening_degree(container_name);
        auto open_it = [&] {
          torso_for_handle(c);
          with_failure_handling(
              [&] {
                open_container(container_name, arm,
                               c.kind == Container::Kind::kPrismatic
                                   ? 1.0
                                   : std::min(1.0, c.open_degree + r.config().door_margin));
              },
              on<ManipulationFailure>("partly-open", [&](const PlanFailure& f) {
                const double degree = r.world().opening_degree(container_name);
                if (!r.world().is_open(container_name)) {
                  // Run into another open container (an island drawer behind the robot at
                  // the fridge): a regrasp would run into it again; closing it comes first.
                  if (names_open_container(f, container_name)) {
                    if (degree > 0.02) r.opened(container_name);
                    return Recovery::kEscalate;
                  }
                  if (degree > degree_before + 0.05 &&
                      regrasp_door.do_retry() == Recovery::kRetry) {
                    degree_before = degree;
                    return Recovery::kRetry;
                  }
                  // Left ajar: the set-table's clean-up closes it again.
                  if (degree > 0.02) r.opened(container_name);
                  return Recovery::kEscalate;
                }
                const int a = r.body().arm(arm);
                if (r.body().held_object(a).empty()) r.body().release(a);
                r.opened(container_name);
                return Recovery::kGiveUp;
              }));
        };
        // A door or drawer standing open elsewhere (searched and left open, or a close that
        // failed) can keep the base from backing off with a door, or a door from swinging
        // (an island drawer behind the robot at the fridge): those are closed once, and the
        // robot goes back to this handle and tries again.
        bool closed_others = false;
        auto close_others = [&](const PlanFailure&) {
          if (closed_others || r.world().is_open(container_name)) return Recovery::kEscalate;
          const std::vector<std::string> open = other_open_containers(container_name);
          if (open.empty()) return Recovery::kEscalate;
          closed_others = true;
          for (const auto& other : open) close_at_its_handle(other);
          approach(r.decisions().base_poses(target, region.position[0], region.position[1], "grasp",
                                            r.situation()),
                   name);
          degree_before = r.world().opening_degree(container_name);
          return Recovery::kRetry;
        };
        with_failure_handling(open_it, on<ManipulationFailure>("close-others", close_others),
                              on<NavigationFailure>("close-others", close_others));
        const std::string container = location.container;
        close_again =
            on_abandon("close " + container, [container, arm] { close_fully(container, arm); });
        // A drawer's inside came out with it: the robot looks where it is now, not under the
        // counter top where it lay (campaign 13: 0.45 m off, knives in view at neither look).
        region = r.world().site_pose(location.site);
      }
      // Behind a door the shelves are hidden by the counter top or by the door itself from
      // where opening it ended: look from a pose for looking at the place. Beside a door on a
      // vertical hinge, the semantic map's pose in front of the opening (clear of the door)
      // comes first, and the robot goes there before it first looks.
      const Container* door =
          location.is_container() ? &r.knowledge().container(location.container) : nullptr;
      if (door && door->kind != Container::Kind::kRevolute) door = nullptr;
      const bool behind_door = door != nullptr;
      const bool beside_door = door && std::abs(door->axis[2]) > 0.5;
      // Goes to a pose for looking at the place (`at`: the place, or it with a pose of the
      // knowledge layer); where none is reached the robot looks from where it stands.
      auto look_from = [&](const Designator& at) {
        with_failure_handling(
            [&] {
              approach(r.decisions().base_poses(at, region.position[0], region.position[1], "look",
                                                r.situation()),
                       name);
            },
            on<PlanFailure>("look-from-here",
                            [](const PlanFailure&) { return Recovery::kGiveUp; }));
      };
      auto step_in_front = [&] {
        look_from(beside_door ? where.with("knowledge-base-pose",
                                           look_in_pose(*door, region.position,
                                                        r.decisions().config().look_distance))
                              : where);
      };
      // Over an open drawer: from farther back its front hides what lies flat close behind it
      // (a knife 13 cm behind the front, 0.68 m away: not one ray reached it).
      const Container* drawer =
          location.is_container() ? &r.knowledge().container(location.container) : nullptr;
      if (drawer && drawer->kind != Container::Kind::kPrismatic) drawer = nullptr;
      auto step_over_drawer = [&] {
        const Vec3 handle = r.world().site_pose(drawer->handle_site).position;
        look_from(where.with("knowledge-base-pose",
                             handle_stand_pose(*drawer, handle, "left",
                                               r.decisions().config().drawer_look_distance, 0.0)));
      };
      if (closed && beside_door) step_in_front();
      look_towards({region.position[0], region.position[1], region.position[2] + 0.05}, name);
      RetryCounter look_again(r.config().search_retries);
      const std::vector<Designator> matches = with_failure_handling(
          [&] {
            r.looked_for(object.text("type"), name);
            return perceive_objects(object.with("location", name));
          },
          on<ObjectNotFound>("look-again", [&](const auto&) {
            if (look_again.do_retry() == Recovery::kEscalate) return Recovery::kEscalate;
            if (behind_door || (drawer && r.world().is_open(drawer->name))) {
              if (behind_door) step_in_front();
              if (drawer) step_over_drawer();
              look_towards({region.position[0], region.position[1], region.position[2] + 0.05},
                           name);
            }
            return Recovery::kRetry;
          }));
      Designator found = first_allowed(matches, object);
      close_again.dismiss();  // found: the container stays open for the fetch
      return found;
    }};

const Plan<Designator(const Designator&)> search_object{
    "FindingObjects", {"object"}, [](const Designator& object) -> Designator {
      Robot& r = robot();
      rtp("object-type", object.text("type"));
      Lazy<ResidenceCandidate> places = r.decisions().residence_locations(object, r.situation());
      if (!places.has_solutions()) {
        throw ObjectNotFound("no place to search for " + object.text("type"),
                             {{"object-type", object.text("type")}});
      }
      // Places of the first round, with the looks there before it. When the first round
      // found nothing, a second one goes, in the same order, to the places looked into only
      // once (a learned escalation skipped looking again, or no retries were allowed) and to
      // those not looked into at all that were more than a guess (experience, knowledge, the
      // task: a drawer whose opening failed, a place not reached — from elsewhere that may
      // work). The general way comes back when the learned one yields nothing (thesis 6.1.3:
      // the search space is never closed for good).
      const std::string type = object.text("type");
      std::vector<std::pair<ResidenceCandidate, int>> first_round;
      std::size_t second_round = 0;  // next place of the first round to reconsider
      ResidenceCandidate place;
      auto visit = [&](ResidenceCandidate next) {
        first_round.emplace_back(next, r.looks_for(type, next.location));
        place = std::move(next);
      };
      visit(places.next_solution());
      Designator found = with_failure_handling(
          [&] {
            return inspect_location(object, Designator::location({{"name", place.location},
                                                                  {"prior", place.prior},
                                                                  {"source", place.source}}));
          },
          on<PlanFailure>("next-location", [&](const PlanFailure&) {
            if (places.has_solutions()) {
              visit(places.next_solution());
              return Recovery::kRetry;
            }
            while (second_round < first_round.size()) {
              const auto& [candidate, looks_before] = first_round[second_round++];
              const int looks = r.looks_for(type, candidate.location) - looks_before;
              if (looks == 1 || (looks == 0 && candidate.source != kFromHeuristic)) {
                place = candidate;
                return Recovery::kRetry;
              }
            }
            return Recovery::kEscalate;
          }));
      object.equate(found);
      return found;
    }};

// --- fetch -------------------------------------------------------------------------------

const Plan<Designator(const Designator&, const Designator&)> pick_up_object{
    "PickingUpAnObject",
    {"object", "action"},
    [](const Designator& object, const Designator& action) -> Designator {
      Robot& r = robot();
      const std::string arm = action.text("arm");
      const std::string grasp = action.text("grasp");
      const std::string name = object.text("name");
      const std::string type = object.text("type");
      const Vec3 at = position_of(object);
      const double yaw = object.at("pose").at("yaw").get<double>();
      const std::string location = object.text("location");
      rtp("object-type", type);
      rtp("location", location);
      rtp("arm", arm);
      rtp("grasp-type", grasp);
      rtp("grasp-source", action.text("source"));
      const Container* container =
          r.knowledge().has_location(location) ? r.knowledge().container_of(location) : nullptr;
      rtp("container-state",
          container ? (r.world().is_open(container->name) ? "open" : "closed") : "none");
      annotate_relative_pose(at[0], at[1], yaw);
      const Vec3 base = r.world().base_pose();
      // Side grasps come from slightly above (thesis 4.3.3; the embodiment's counter-edge tilt).
      const double tilt = r.config().side_grasp_tilt;
      rtp("grasp-tilt", tilt);
      const planner::Pose frame =
          grasp_frame(type, grasp, yaw, at[0], at[1], base[0], base[1], tilt);
      on_abandon("set down and park " + arm, [] { set_down_everything(""); });
      open_gripper(arm);
      const nlohmann::json frame_data = frame_json(frame);
      move_arm(Designator::action({{"arm", arm},
                                   {"motion", "pre-grasp"},
                                   {"object", name},
                                   {"grasp-frame", frame_data},
                                   {"grasp-width", knowledge_grasp(type, grasp).width}}));
      move_arm(Designator::action(
          {{"arm", arm}, {"motion", "grasp"}, {"object", name}, {"grasp-frame", frame_data}}));
      close_gripper(arm, name);
      lift_object(arm);
      carry_object(arm);
      // (A copy: the designator chain moves on with the object.)
      r.picked_from().insert_or_assign(name, Designator::object(object.properties()));
      Designator held = object.with_all({{"arm", arm}, {"grasp", grasp}});
      object.equate(held);
      r.believe(held);
      return held;
    }};

const Plan<void()> close_searched_containers{
    kClosingSearchedContainers, {}, [] {
      Robot& r = robot();
      // With the free hand, from where the robot stands (left open if that fails).
      const std::vector<std::string> open = r.open_containers();
      for (const auto& container : open) {
        const std::string arm = free_arm();
        if (arm.empty()) break;
        with_failure_handling(
            [&] { close_fully(container, arm); },
            on<PlanFailure>("leave-open", [](const PlanFailure&) { return Recovery::kGiveUp; }));
      }
    }};

const Plan<Designator(const Designator&)> fetch_object{
    "FetchingAnObject", {"object"}, [](const Designator& wanted) -> Designator {
      Robot& r = robot();
      rtp("object-type", wanted.text("type"));
      const Designator found = wanted.has("pose") ? wanted : search_object(wanted);
      const std::string name = found.text("name");
      const std::string type = found.text("type");
      const Vec3 at = position_of(found);
      rtp("location", found.text("location"));
      believe_in_scene(found);
      // Where the robot stands after finding the object (in front of the opened drawer, say)
      // comes first when the object is within reach from there.
      Lazy<BasePoseCandidate> bases =
          r.decisions().base_poses(found, at[0], at[1], "grasp", r.situation());
      {
        const Vec3 here = r.world().base_pose();
        if (!found.has("base-pose") && in_reach(here, at[0], at[1])) {
          BasePoseCandidate c;
          c.distance = std::hypot(here[0] - at[0], here[1] - at[1]);
          c.angle = std::atan2(here[1] - at[1], here[0] - at[0]);
          c.yaw_offset = wrap(here[2] - wrap(c.angle + M_PI));
          c.x = here[0];
          c.y = here[1];
          c.yaw = here[2];
          c.source = "current";
          bases = Lazy<BasePoseCandidate>::from({c}).then(bases);
        }
      }
      if (!bases.has_solutions()) {
        // A door or drawer left open (a close that failed, or left so on purpose) may cover
        // the floor in front of the object: close the others and look again.
        const Container* holder = r.knowledge().container_of(found.text("location"));
        const std::vector<std::string> open = other_open_containers(holder ? holder->name : "");
        for (const auto& container : open) close_at_its_handle(container);
        if (!open.empty())
          bases = r.decisions().base_poses(found, at[0], at[1], "grasp", r.situation());
      }
      if (!bases.has_solutions()) {
        throw SolutionsExhausted("no base pose for " + name,
                                 {{"object", name}, {"object-type", type}});
      }
      BasePoseCandidate base = bases.next_solution();
      auto next_base = [&](const PlanFailure&) {
        if (!bases.has_solutions()) return Recovery::kEscalate;
        base = bases.next_solution();
        return Recovery::kRetry;
      };
      Designator held = with_failure_handling(
          [&]() -> Designator {
            annotate_base(base);
            navigate(base_designator(base, name));
            set_torso(r.config().grasp_torso(at[2]));
            // Look again from here: refines the pose (or the object is hidden from here).
            look_towards(at, name);
            const Designator seen =
                first_allowed(perceive_objects(found.with_all({{"name", name}})), found);
            // (Another instance when this one is hidden from here: that one is picked up.)
            believe_in_scene(seen);
            Lazy<GraspCandidate> grasps = r.decisions().grasps(
                Designator::action(wanted.properties().value("action", nlohmann::json::object())),
                type, r.arms(), r.situation());
            if (!grasps.has_solutions()) {
              throw ManipulationPoseUnreachable("no valid arm and grasp for " + name,
                                                {{"object", name}, {"object-type", type}});
            }
            GraspCandidate grasp = grasps.next_solution();
            RetryCounter same_grasp(r.config().grasp_retries);
            return with_failure_handling(
                [&] {
                  return pick_up_object(seen, Designator::action({{"arm", grasp.arm},
                                                                  {"grasp", grasp.grasp},
                                                                  {"source", grasp.source}}));
                },
                on<ManipulationFailed>("same-grasp-again",
                                       [&](const auto&) {
                                         if (same_grasp.do_retry() == Recovery::kRetry) {
                                           return Recovery::kRetry;
                                         }
                                         if (!grasps.has_solutions()) return Recovery::kEscalate;
                                         grasp = grasps.next_solution();
                                         return Recovery::kRetry;
                                       }),
                on<ManipulationFailure>("next-grasp", [&](const auto&) {
                  if (!grasps.has_solutions()) return Recovery::kEscalate;
                  grasp = grasps.next_solution();
                  return Recovery::kRetry;
                }));
          },
          on<NavigationFailure>("next-base-pose", next_base),
          on<ManipulationFailure>("next-base-pose", next_base),
          on<ObjectNotFound>("next-base-pose", next_base));
      set_torso(r.config().torso_height);
      // Closing what the search opened is optional: a prototypical-experience strategy may
      // leave it open (set-table closes it at the end), unless the context requires closing.
      if (!r.open_containers().empty()) {
        if (r.decisions().leave_out_step(kClosingSearchedContainers, "close-containers")) {
          rtp("searched-containers", "left open");
        } else {
          close_searched_containers();
        }
      }
      return held;
    }};

// --- transport and place -----------------------------------------------------------------

namespace {

/// Where a destination designator's objects go: the frame (seat site, or the table's
/// surface for "anywhere") and the region box in it.
struct DestinationFrame {
  Vec3 origin{};
  double yaw = 0;
  Interval x, y;
  std::string table_location;
  bool anywhere = false;
};

DestinationFrame destination_frame(const Designator& destination) {
  Robot& r = robot();
  const KnowledgeBase& kb = r.knowledge();
  DestinationFrame f;
  const Table& table = kb.table(destination.text("table"));
  f.table_location = table.locations.front();
  f.anywhere = destination.get<bool>("anywhere").value_or(false);
  if (f.anywhere) {
    const Location& l = kb.location(f.table_location);
    const Pose site = r.world().site_pose(l.site);
    f.origin = site.position;
    f.yaw = yaw_of(site);
    f.x = {-l.extent[0], l.extent[0]};
    f.y = {-l.extent[1], l.extent[1]};
    return f;
  }
  const Pose seat = r.world().site_pose(destination.text("seat"));
  f.origin = seat.position;
  f.yaw = yaw_of(seat);
  std::vector<std::string> regions;
  for (const auto& reg : destination.properties().value("regions", nlohmann::json::array())) {
    regions.push_back(reg.get<std::string>());
  }
  std::tie(f.x, f.y) = kb.seat_region_box(regions);
  return f;
}

Vec3 to_world(const DestinationFrame& f, double x, double y) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  return {f.origin[0] + c * x - s * y, f.origin[1] + s * x + c * y, f.origin[2]};
}

/// True when (x, y) of the destination frame lies in a seat area of the table.
bool in_seat_area(const Vec3& point, const std::string& table_name) {
  Robot& r = robot();
  const KnowledgeBase& kb = r.knowledge();
  const auto [ax, ay] = kb.seat_area();
  for (const auto& seat : kb.table(table_name).seats) {
    const Pose s = r.world().site_pose(seat);
    const double yaw = yaw_of(s);
    const double dx = point[0] - s.position[0], dy = point[1] - s.position[1];
    const double lx = std::cos(yaw) * dx + std::sin(yaw) * dy;
    const double ly = -std::sin(yaw) * dx + std::cos(yaw) * dy;
    if (lx >= ax.first && lx <= ax.second && ly >= ay.first && ly <= ay.second) return true;
  }
  return false;
}

}  // namespace

const Plan<Designator(const Designator&, const Designator&)> transport_object{
    "TransportingAnObject",
    {"object", "destination"},
    [](const Designator& object, const Designator& destination) -> Designator {
      Robot& r = robot();
      const DestinationFrame f = destination_frame(destination);
      const Vec3 centre =
          to_world(f, 0.5 * (f.x.first + f.x.second), 0.5 * (f.y.first + f.y.second));
      rtp("object-type", object.text("type"));
      rtp("arm", object.text("arm"));
      Designator held = object;
      RetryCounter regrasps(r.config().regrasp_retries);
      with_failure_handling(
          [&] {
            approach(r.decisions().base_poses(destination.with("type", held.text("type")),
                                              centre[0], centre[1], "place", r.situation()),
                     destination.text("seat", f.table_location));
          },
          on<ObjectLost>("regrasp", [&](const ObjectLost& lost) {
            if (regrasps.do_retry() == Recovery::kEscalate) return Recovery::kEscalate;
            // The object fell: find it near the robot and pick it up again (Algorithm 6.10).
            const std::string name = held.text("name");
            const std::string arm = holding_arm(name);
            if (!arm.empty()) r.body().release(r.body().arm(arm));
            const Pose where = r.world().object_pose(name);  // where the hand lost it
            (void)lost;
            look_towards(where.position, "lost " + name);
            const Designator again = first_allowed(
                perceive_objects(Designator::object({{"type", held.text("type")}, {"name", name}})),
                held);
            held = fetch_object(
                again.with("action", held.properties().value("action", nlohmann::json::object())));
            return Recovery::kRetry;
          }));
      return held;
    }};

const Plan<void(const Designator&, const Designator&)> place_object{
    "PlacingAnObject",
    {"object", "destination"},
    [](const Designator& object, const Designator& destination) {
      Robot& r = robot();
      const std::string name = object.text("name");
      const std::string type = object.text("type");
      const std::string arm = holding_arm(name);
      if (arm.empty()) throw ObjectLost("not holding " + name, {{"object-type", type}});
      const DestinationFrame f = destination_frame(destination);
      rtp("object-type", type);
      rtp("arm", arm);
      rtp("destination", destination.text("seat", f.table_location));
      // Scan the destination for space before putting down (6.1 (a)).
      const Vec3 centre =
          to_world(f, 0.5 * (f.x.first + f.x.second), 0.5 * (f.y.first + f.y.second));
      auto scan = [&] {
        look_towards(centre, destination.text("seat", f.table_location));
        return with_failure_handling(
            [&] {
              return perceive_objects(Designator::object({{"include-placed", true}}));
            },
            on<ObjectNotFound>("empty", [](const auto&) { return Recovery::kGiveUp; }));
      };
      std::vector<Designator> occupied = scan();
      const double clearance = r.config().placement_clearance;
      const Pose in_hand = r.world().object_pose(name);
      // The height the object, put down at `w` with yaw `yaw`, would stand at when it keeps
      // clear of what is there: the surface's, or the top of a newspaper it stands on
      // (a tenth of the seats have one lying there). None when the spot is not free.
      auto stand_height = [&](const Vec3& w, double yaw) -> std::optional<double> {
        const Footprint mine = footprint_of(r.knowledge(), type, w[0], w[1], yaw);
        double height = w[2];
        for (const auto& o : occupied) {
          if (o.text("name") == name) continue;
          const Vec3 p = position_of(o);
          const Footprint theirs = footprint_of(r.knowledge(), o.text("type"), p[0], p[1],
                                                o.at("pose").value("yaw", 0.0));
          if (!too_close(mine, theirs, clearance)) continue;
          const ObjectType& kind = r.knowledge().object_type(o.text("type"));
          if (!can_be_stood_upon(kind) || !stands_on(mine, theirs)) return {};
          height = std::max(height, p[2] + kind.dimensions[2]);
        }
        return height;
      };
      auto clear_at = [&](const Vec3& w, double yaw) { return stand_height(w, yaw).has_value(); };
      // Setting an object down out of the way (a clean-up) takes any free spot within reach,
      // seat areas included.
      const bool within_reach = destination.get<bool>("within-reach").value_or(false);
      const Vec3 stand = r.world().base_pose();
      auto free_at = [&](const PlacementCandidate& c) {
        const Vec3 w = to_world(f, c.x, c.y);
        if (f.anywhere && !within_reach && in_seat_area(w, destination.text("table"))) {
          return false;
        }
        if (within_reach && !in_reach(stand, w[0], w[1])) return false;
        return clear_at(w, yaw_of(in_hand));
      };
      auto free_spots = [&] {
        return r.decisions()
            .placements(destination.with("held-yaw", wrap(yaw_of(in_hand) - f.yaw)), type, f.x, f.y,
                        r.situation())
            .filter(free_at);
      };
      Lazy<PlacementCandidate> spots = free_spots();
      // Something that can be picked up (a vase, a napkin holder) keeping the object from its
      // region is moved out of the way with the free arm, the one nearest the region first.
      auto clutter_in_the_way =
          [&](const std::set<std::string>& tried) -> std::optional<Designator> {
        std::optional<Designator> nearest;
        double best = 1e9;
        for (const auto& o : occupied) {
          const std::string other = o.text("name"), other_type = o.text("type");
          if (other == name || r.placed().count(other) > 0 || tried.count(other) > 0) continue;
          if (!r.knowledge().has_object_type(other_type)) continue;
          const ObjectType& kind = r.knowledge().object_type(other_type);
          if (kind.grasps.empty() || can_be_stood_upon(kind)) continue;
          const Vec3 p = position_of(o);
          const Footprint theirs =
              footprint_of(r.knowledge(), other_type, p[0], p[1], o.at("pose").value("yaw", 0.0));
          bool in_the_way = false;
          for (const double u : {f.x.first, 0.5 * (f.x.first + f.x.second), f.x.second}) {
            for (const double v : {f.y.first, 0.5 * (f.y.first + f.y.second), f.y.second}) {
              const Vec3 w = to_world(f, u, v);
              in_the_way = in_the_way ||
                           too_close(footprint_of(r.knowledge(), type, w[0], w[1], yaw_of(in_hand)),
                                     theirs, clearance);
            }
          }
          const double d = std::hypot(p[0] - centre[0], p[1] - centre[1]);
          if (in_the_way && d < best) {
            best = d;
            nearest = o;
          }
        }
        return nearest;
      };
      // Each at most once: what could not be moved (or fell over on the way) is not tried again.
      std::set<std::string> tried;
      constexpr std::size_t kMostMovedAway = 2;
      while (!f.anywhere && !spots.has_solutions() && tried.size() < kMostMovedAway) {
        const std::optional<Designator> clutter = clutter_in_the_way(tried);
        if (!clutter) break;
        tried.insert(clutter->text("name"));
        move_out_of_the_way(*clutter, destination.text("table"));
        occupied = scan();
        spots = free_spots();
      }
      if (!spots.has_solutions()) {
        throw NoPlacementPose(
            "no free spot for " + type + " at " + destination.text("seat", f.table_location),
            {{"object-type", type}, {"location", f.table_location}});
      }
      PlacementCandidate spot = spots.next_solution();
      // After a failed put-down the next spot is approached anew (the arm may not reach it
      // from here either); at most placement_attempts spots are tried.
      bool reapproach = false;
      RetryCounter attempts(r.config().placement_attempts - 1);
      auto next_spot = [&](const PlanFailure&) {
        if (!spots.has_solutions() || attempts.do_retry() == Recovery::kEscalate) {
          return Recovery::kEscalate;
        }
        spot = spots.next_solution();
        return Recovery::kRetry;
      };
      with_failure_handling(
          [&] {
            const Vec3 w = to_world(f, spot.x, spot.y);
            rtp("placement-x", spot.x);
            rtp("placement-y", spot.y);
            rtp("placement-source", spot.source);
            // Stay where we are when the spot is within reach, else approach it.
            if (reapproach || !in_reach(r.world().base_pose(), w[0], w[1])) {
              approach(r.decisions().base_poses(destination.with("type", type), w[0], w[1], "place",
                                                r.situation()),
                       destination.text("seat", f.table_location));
            }
            annotate_relative_pose(w[0], w[1], f.yaw);
            // The object keeps its yaw in the hand; when the arm cannot reach that orientation
            // it is turned a little about its vertical axis (the spot stays the same).
            const std::vector<double> turns = r.config().placement_turns;
            std::size_t turn = 0;
            with_failure_handling(
                [&] {
                  // Turns that would push the object into a neighbour are skipped.
                  while (turn > 0 && turn + 1 < turns.size() &&
                         !clear_at(w, wrap(yaw_of(in_hand) + turns.at(turn)))) {
                    ++turn;
                  }
                  const double object_yaw = wrap(yaw_of(in_hand) + turns.at(turn));
                  rtp("placement-yaw", wrap(object_yaw - f.yaw));
                  const double z = stand_height(w, object_yaw).value_or(w[2]);
                  put_down_object(arm, Designator::location({{"name", f.table_location},
                                                             {"object-pose",
                                                              {{"x", w[0]},
                                                               {"y", w[1]},
                                                               {"z", z + r.config().placement_lift},
                                                               {"yaw", object_yaw}}}}));
                },
                on<ManipulationPoseUnreachable>("turn-object", [&](const PlanFailure&) {
                  if (holding_arm(name).empty() || ++turn >= turns.size()) {
                    return Recovery::kEscalate;
                  }
                  return Recovery::kRetry;
                }));
          },
          on<ManipulationFailure>("next-placement",
                                  [&](const PlanFailure&) {
                                    if (holding_arm(name).empty() || !spots.has_solutions() ||
                                        attempts.do_retry() == Recovery::kEscalate) {
                                      return Recovery::kEscalate;
                                    }
                                    spot = spots.next_solution();
                                    reapproach = true;
                                    return Recovery::kRetry;
                                  }),
          on<NavigationFailure>("next-placement", next_spot),
          // No free floor within reach of this spot (the middle of the table, say): the next.
          on<SolutionsExhausted>("next-placement", next_spot));
      r.placed().insert(name);
    }};

// --- fetch and place, set table --------------------------------------------------------

const Plan<void()> close_open_containers{"ClosingContainers", {}, [] {
                                           const std::vector<std::string> open =
                                               robot().open_containers();
                                           for (const auto& container : open)
                                             close_at_its_handle(container);
                                         }};

const Plan<Designator(const Designator&, const Designator&)> fetch_and_place{
    "FetchAndPlace",
    {"object", "destination"},
    [](const Designator& object, const Designator& destination) -> Designator {
      Robot& r = robot();
      rtp("object-type", object.text("type"));
      rtp("destination", destination.text("seat", destination.text("table")));
      const std::string table = destination.text("table");
      on_abandon("set down held objects", [table] { set_down_everything(table); });
      std::vector<std::string> excluded;
      RetryCounter other_instance(1);
      RetryCounter same_instance(1);
      std::optional<Designator> again;  // the instance to fetch once more, where it was seen
      bool fetched = false;
      // After a failure in transport or placing, the instance that was held is still good
      // (set down on the table): it is not excluded — searching the kitchen twice for another
      // one, of which there is rarely any, ended such tasks.
      auto another_instance = [&](const PlanFailure& f) {
        const std::string name = f.details().value("object", std::string());
        if (!name.empty() && !fetched) excluded.push_back(name);
        set_down_everything(table);
        return other_instance.do_retry();
      };
      Designator placed = with_failure_handling(
          [&] {
            const Designator wanted = again ? *again : object.with("exclude", excluded);
            again.reset();
            fetched = false;
            Designator held = fetch_object(wanted);
            fetched = true;
            held = transport_object(held, destination);
            place_object(held, destination);
            return held;
          },
          on<ObjectNotFound>("escalate", [](const auto&) { return Recovery::kEscalate; }),
          // Picking up the instance found failed from every stand and with every grasp
          // tried: once more (new samples), going straight to where it was seen, before
          // another instance is searched for — often there is none, and the search that
          // excludes this one then ends the task.
          on<PlanFailure>("same-instance-again",
                          [&](const PlanFailure& f) {
                            const std::string name = f.details().value("object", std::string());
                            const std::optional<Designator> seen =
                                name.empty() ? std::nullopt : r.belief(name);
                            if (fetched || !seen || same_instance.remaining() == 0) {
                              return another_instance(f);
                            }
                            set_down_everything(table);
                            again = *seen;
                            return same_instance.do_retry();
                          }),
          on<PlanFailure>("other-instance", another_instance));
      object.equate(placed);
      return placed;
    }};

const Plan<nlohmann::json(const Designator&)> set_table{
    "SettingATable", {"action"}, [](const Designator& action) -> nlohmann::json {
      Robot& r = robot();
      Constraints constraints;
      if (action.has("allowed-arms")) constraints["valid-arms"] = action.at("allowed-arms");
      if (action.has("context")) {
        for (const auto& [key, value] : action.at("context").items()) constraints[key] = value;
      }
      return with_context(constraints, [&] {
        nlohmann::json results = nlohmann::json::array();
        const nlohmann::json tasks = action.properties().value("tasks", nlohmann::json::array());
        rtp("task-count", static_cast<double>(tasks.size()));
        move_torso(r.config().torso_height);
        for (const auto& task : tasks) {
          const Designator object =
              Designator::object(task.at("object").value("properties", nlohmann::json::object()));
          const Designator destination = Designator::location(
              task.at("destination").value("properties", nlohmann::json::object()));
          nlohmann::json result = {{"object-type", object.text("type")},
                                   {"placed", false},
                                   {"object", ""},
                                   {"failure", ""}};
          auto give_up = [&](const PlanFailure& f) {
            result["failure"] = f.failure_class();
            return Recovery::kGiveUp;
          };
          // A robot boxed in by the doors and drawers it left open reaches nothing more:
          // close them and try the task once more.
          RetryCounter unblock(1);
          with_failure_handling(
              [&] {
                // Still boxed in after that, every drive of every later task would fail at
                // once, location after location: those tasks are given up untried.
                if (r.boxed_in()) {
                  throw LocationNotReached("boxed in: the task is given up untried",
                                           {{"object-type", object.text("type")}});
                }
                const Designator placed = fetch_and_place(object, destination);
                result["placed"] = true;
                result["object"] = placed.text("name");
              },
              on<LocationNotReached>("close-containers",
                                     [&](const PlanFailure& f) {
                                       if (r.open_containers().empty() ||
                                           unblock.do_retry() == Recovery::kEscalate) {
                                         return give_up(f);
                                       }
                                       close_open_containers();
                                       return Recovery::kRetry;
                                     }),
              on<PlanFailure>("give-up-task", give_up));
          results.push_back(result);
        }
        close_open_containers();
        return results;
      });
    }};

}  // namespace autoexp::scenario::plans
