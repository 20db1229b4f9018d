// Transitions, heuristic and goal test of the shopping-rack domain.
#include "planner/shopping_rack.h"

#include <fmt/format.h>

#include <stdexcept>

namespace autoexp::planner::shopping {

Rack::Rack(int columns, int levels, int capacity_per_shelf, std::vector<std::string> objects,
           Weights weights)
    : columns_(columns),
      levels_(levels),
      capacity_(capacity_per_shelf),
      objects_(std::move(objects)),
      weights_(weights) {
  if (columns < 1 || levels < 1 || capacity_per_shelf < 1)
    throw std::invalid_argument("shopping rack: columns, levels and capacity must be >= 1");
}

bool Rack::reaches(const State& state, Hand hand, const Location& location) const {
  const int offset = location.column - state.base;
  const bool column_ok =
      offset == 0 || (offset == 1 && hand == Hand::kLeft) || (offset == -1 && hand == Hand::kRight);
  const bool upper = location.level >= levels_ / 2;
  return column_ok && upper == state.torso_high;
}

int Rack::occupancy(const State& state, const Location& location) const {
  int n = 0;
  for (const auto& p : state.objects) n += (p.kind == Placement::kRack && p.location == location);
  return n;
}

std::vector<AStarStep<State, Action>> Rack::successors(const State& state) const {
  std::vector<AStarStep<State, Action>> out;
  auto holding = [&](Placement::Kind hand) {
    for (std::size_t i = 0; i < state.objects.size(); ++i)
      if (state.objects[i].kind == hand) return static_cast<int>(i);
    return -1;
  };
  const int left = holding(Placement::kLeftHand);
  const int right = holding(Placement::kRightHand);

  // pick(object, hand): an empty hand takes a reachable object from the rack.
  for (int hand = 0; hand < 2; ++hand) {
    if ((hand == 0 ? left : right) >= 0) continue;
    for (std::size_t i = 0; i < state.objects.size(); ++i) {
      const Placement& p = state.objects[i];
      if (p.kind != Placement::kRack || !reaches(state, static_cast<Hand>(hand), p.location))
        continue;
      State next = state;
      next.objects[i].kind = hand == 0 ? Placement::kLeftHand : Placement::kRightHand;
      Action a;
      a.kind = Action::kPick;
      a.object = static_cast<int>(i);
      a.hand = static_cast<Hand>(hand);
      out.push_back({a, std::move(next), weights_.pick});
    }
  }
  // place(object, location): a held object goes to a reachable shelf with space.
  for (int hand = 0; hand < 2; ++hand) {
    const int object = hand == 0 ? left : right;
    if (object < 0) continue;
    for (int column = 0; column < columns_; ++column)
      for (int level = 0; level < levels_; ++level) {
        const Location location{column, level};
        if (!reaches(state, static_cast<Hand>(hand), location)) continue;
        if (occupancy(state, location) >= capacity_) continue;
        State next = state;
        next.objects[static_cast<std::size_t>(object)] = Placement{Placement::kRack, location};
        Action a;
        a.kind = Action::kPlace;
        a.object = object;
        a.location = location;
        out.push_back({a, std::move(next), weights_.place});
      }
  }
  // handover: exactly one hand holds an object.
  if ((left >= 0) != (right >= 0)) {
    State next = state;
    const int object = left >= 0 ? left : right;
    next.objects[static_cast<std::size_t>(object)].kind =
        left >= 0 ? Placement::kRightHand : Placement::kLeftHand;
    Action a;
    a.kind = Action::kHandover;
    a.object = object;
    out.push_back({a, std::move(next), weights_.handover});
  }
  // move-torso(height) and move-base(position).
  {
    State next = state;
    next.torso_high = !state.torso_high;
    Action a;
    a.kind = Action::kMoveTorso;
    a.torso_high = next.torso_high;
    out.push_back({a, std::move(next), weights_.move_torso});
  }
  for (int base = 0; base < columns_; ++base) {
    if (base == state.base) continue;
    State next = state;
    next.base = base;
    Action a;
    a.kind = Action::kMoveBase;
    a.base = base;
    out.push_back({a, std::move(next), weights_.move_base});
  }
  return out;
}

bool Rack::placed_as(const Placement& p, const Goal::Entry& e) const {
  if (p.kind != Placement::kRack) return false;
  return (e.column < 0 || p.location.column == e.column) &&
         (e.level < 0 || p.location.level == e.level);
}

double Rack::heuristic(const State& state, const Goal& goal) const {
  int misplaced = 0;
  std::vector<char> has_entry(state.objects.size(), 0);
  for (const auto& e : goal.entries) {
    has_entry[static_cast<std::size_t>(e.object)] = 1;
    misplaced += placed_as(state.objects[static_cast<std::size_t>(e.object)], e) ? 0 : 1;
  }
  // Objects without a goal entry still have to be put down (hands end empty).
  for (std::size_t i = 0; i < state.objects.size(); ++i)
    if (!has_entry[i] && state.objects[i].kind != Placement::kRack) ++misplaced;
  return misplaced;
}

bool Rack::satisfies(const State& state, const Goal& goal) const {
  return heuristic(state, goal) == 0.0;
}

std::string Rack::key(const State& state) const {
  std::string k = fmt::format("{}{}", state.base, state.torso_high ? 'H' : 'L');
  for (const auto& p : state.objects)
    k += p.kind == Placement::kRack
             ? fmt::format("|{},{}", p.location.column, p.location.level)
             : (p.kind == Placement::kLeftHand ? std::string("|L") : std::string("|R"));
  return k;
}

std::string Rack::describe(const Action& a) const {
  switch (a.kind) {
    case Action::kPick:
      return fmt::format("pick({}, {})", objects_.at(static_cast<std::size_t>(a.object)),
                         a.hand == Hand::kLeft ? "left" : "right");
    case Action::kPlace:
      return fmt::format("place({}, {}/{})", objects_.at(static_cast<std::size_t>(a.object)),
                         a.location.column, a.location.level);
    case Action::kHandover:
      return "handover";
    case Action::kMoveTorso:
      return fmt::format("move-torso({})", a.torso_high ? "high" : "low");
    case Action::kMoveBase:
      return fmt::format("move-base({})", a.base);
  }
  return "?";
}

}  // namespace autoexp::planner::shopping
