// The generalized table-setting plans (thesis 4.3.5 search-object, 4.3.6 fetch-object,
// 4.4.1 constrained fetch, Algorithm 6.10 transport, 7.2 set-table; hierarchy of Figure
// 7.5): set-table runs fetch-and-place for every task; fetch-and-place fetches (search the
// possible residence locations, approach, open, look, perceive; then base poses x lazy
// grasps), transports (monitored, re-grasping a lost object) and places the object in a free
// spot of its seat region, then closes the containers it left open. Every decision point
// annotates its RTPs and takes its candidates from the robot's DecisionSources.
#pragma once

#include <string>
#include <vector>

#include "scenario/plans/designator.h"
#include "scenario/plans/plan.h"

namespace autoexp::scenario::plans {

/// search-object ("FindingObjects"): the first object matching the designator at the
/// possible residence locations, in the decision sources' order. Returns the perceived
/// designator (name, type, location, pose). ObjectNotFound when no place shows one.
extern const Plan<Designator(const Designator&)> search_object;

/// One place of a search ("InspectingLocation"): approach it, open its container if it has
/// one (closed again when nothing is found), look at it and perceive. The location is a
/// location designator with "name"; the object designator says what to look for.
extern const Plan<Designator(const Designator&, const Designator&)> inspect_location;

/// fetch-object ("FetchingAnObject"): searches the object unless the designator already has
/// a perceived pose, then tries base poses and, at each, lazily the grasps of the valid arms
/// (with_context "valid-arms") until one pick-up works; closes the containers it opened
/// (close_searched_containers) unless a prototypical-experience strategy leaves them open and
/// no "close-containers" constraint requires closing. Returns the designator of the held
/// object (with "arm").
extern const Plan<Designator(const Designator&)> fetch_object;

/// The optional last step of fetching: closing what the search opened, with the free hand.
inline constexpr const char* kClosingSearchedContainers = "ClosingSearchedContainers";
extern const Plan<void()> close_searched_containers;

/// One pick-up attempt ("PickingUpAnObject") with the action designator's "arm" and
/// "grasp": open the gripper, pre-grasp, grasp, close, lift, carry. Abandoned, it releases
/// what it holds and parks the arm.
extern const Plan<Designator(const Designator&, const Designator&)> pick_up_object;

/// transport-object ("TransportingAnObject", Algorithm 6.10): drives the held object to a
/// base pose at the destination while the in-hand monitor watches it; a lost object is
/// found again and re-grasped, then the transport continues. Returns the held designator
/// (another one after a re-grasp).
extern const Plan<Designator(const Designator&, const Designator&)> transport_object;

/// place-object ("PlacingAnObject"): looks at the destination, picks a free placement of the
/// destination region (seat frame) and a base pose within reach, and puts the object down;
/// other placements and base poses on failure; NoPlacementPose when none is free.
extern const Plan<void(const Designator&, const Designator&)> place_object;

/// fetch-and-place ("FetchAndPlace"): (achieve '(object-placed-at ,obj ,loc)); tries other
/// instances of the object type when one cannot be fetched. Returns the placed object.
extern const Plan<Designator(const Designator&, const Designator&)> fetch_and_place;

/// set-table ("SettingATable"): an action designator with "tasks" (a list of {"object":
/// object designator JSON, "destination": location designator JSON}) and optionally
/// "allowed-arms" (with_context valid-arms for everything below) and "context" (further
/// with_context constraints, e.g. "search-locations"). Runs every task, gives up
/// a task that fails (recorded) and goes on; closes containers left open. Returns one entry
/// per task: {"object-type", "placed" (bool), "object" (name or ""), "failure" (class or "")}.
extern const Plan<nlohmann::json(const Designator&)> set_table;

/// Closes every container the robot left open ("ClosingContainers").
extern const Plan<void()> close_open_containers;

}  // namespace autoexp::scenario::plans
