// The shopping-rack re-arrangement domain of thesis 4.5.2 (Figure 4.12, Tables 4.3 and 4.4)
// for astar_search: a rack of columns × shelf levels with limited space per shelf, a robot
// with two hands, fixed base positions in front of the columns and a torso that is low or
// high. At base position p the robot reaches column p with both hands, column p+1 with the
// left and column p-1 with the right hand; a low torso reaches the lower half of the levels,
// a high torso the upper half.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "planner/astar.h"

namespace autoexp::planner::shopping {

/// A place on the rack.
struct Location {
  int column = 0;
  int level = 0;
  bool operator==(const Location& other) const = default;
};

/// Where an object is: on the rack, or in a hand.
struct Placement {
  enum Kind { kRack, kLeftHand, kRightHand } kind = kRack;
  Location location;
  bool operator==(const Placement& other) const = default;
};

/// Which hand.
enum class Hand { kLeft = 0, kRight = 1 };

/// Rack state (thesis: occupancy, hands, base position, torso height).
struct State {
  std::vector<Placement> objects;  ///< indexed like Rack::objects
  int base = 0;                    ///< base position = the column in front of it
  bool torso_high = false;
  bool operator==(const State& other) const = default;
};

/// One action primitive of Table 4.3.
struct Action {
  enum Kind { kPick, kPlace, kHandover, kMoveTorso, kMoveBase } kind = kPick;
  int object = -1;          ///< pick, place
  Hand hand = Hand::kLeft;  ///< pick
  Location location;        ///< place
  bool torso_high = false;  ///< move-torso
  int base = 0;             ///< move-base
};

/// Weights of Table 4.4.
struct Weights {
  double pick = 1.2;
  double place = 1.2;
  double move_torso = 2.0;
  double move_base = 1.0;
  double handover = 1.5;
};

/// A goal: where objects must be. column or level -1 = any (generic goals match many
/// states); objects without an entry may be anywhere on the rack. Hands end empty.
struct Goal {
  struct Entry {
    int object = -1;
    int column = -1;
    int level = -1;
  };
  std::vector<Entry> entries;
};

/// The domain: rack geometry, object names and weights.
class Rack {
 public:
  using State = shopping::State;
  using Action = shopping::Action;
  using Goal = shopping::Goal;

  Rack(int columns, int levels, int capacity_per_shelf, std::vector<std::string> objects,
       Weights weights = {});

  std::vector<AStarStep<State, Action>> successors(const State& state) const;
  /// Thesis equation 4.1: number of objects not where the goal wants them.
  double heuristic(const State& state, const Goal& goal) const;
  bool satisfies(const State& state, const Goal& goal) const;
  std::string key(const State& state) const;

  /// "pick(cup, left)", "place(cup, 2/1)", "handover", "move-torso(high)", "move-base(1)".
  std::string describe(const Action& action) const;
  /// True if `hand` at `state` reaches `location`.
  bool reaches(const State& state, Hand hand, const Location& location) const;
  int occupancy(const State& state, const Location& location) const;
  const std::vector<std::string>& objects() const { return objects_; }

 private:
  bool placed_as(const Placement& p, const Goal::Entry& e) const;

  int columns_;
  int levels_;
  int capacity_;
  std::vector<std::string> objects_;
  Weights weights_;
};

}  // namespace autoexp::planner::shopping
