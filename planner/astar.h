// The A*-based planner for generalized actions (thesis 4.5, Figure 4.11): generic over a
// domain's state representation, transitions, heuristic cost and distance (the transitions'
// accumulated weights); it accepts several goal states (or generic goals that many states
// match) and returns several solutions in descending quality (ascending cost). Terminated by
// an expansion count, never by time; ties are broken by insertion order, so it is
// deterministic.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <vector>

namespace autoexp::planner {

/// A domain supplies (thesis 4.5.1):
///   using State = ...; using Action = ...; using Goal = ...;
///   std::vector<Step> successors(const State&) const;   // Step = AStarStep<State, Action>
///   double heuristic(const State&, const Goal&) const;  // never overestimates the distance
///   bool satisfies(const State&, const Goal&) const;     // the state is one of the goal's states
///   std::string key(const State&) const;                 // identity of a state
template <class State, class Action>
struct AStarStep {
  Action action;
  State next;
  double cost = 1.0;  ///< weight of the action (>= 0)
};

/// One action sequence from the start to a goal state.
template <class State, class Action>
struct AStarSolution {
  std::vector<Action> actions;
  std::vector<State> states;   ///< start first, goal state last
  double cost = 0.0;           ///< distance D(start, goal) under the action weights
  std::size_t goal_index = 0;  ///< which of the goals it reached
};

/// Settings of one search.
struct AStarOptions {
  std::size_t solutions = 1;            ///< how many action sequences to return
  std::size_t max_expansions = 200000;  ///< state expansions before giving up
};

/// Search outcome; `solutions` is sorted by cost (best first) and may be shorter than asked.
template <class State, class Action>
struct AStarResult {
  std::vector<AStarSolution<State, Action>> solutions;
  std::size_t expansions = 0;
  bool exhausted = false;  ///< the whole reachable space was searched (no more solutions exist)
};

/// A* with several goals and several solutions: each state may be expanded up to
/// `solutions` times (k-best search), and a path never revisits a state.
template <class Domain>
AStarResult<typename Domain::State, typename Domain::Action> astar_search(
    const Domain& domain, const typename Domain::State& start,
    const std::vector<typename Domain::Goal>& goals, const AStarOptions& options = {}) {
  using State = typename Domain::State;
  using Action = typename Domain::Action;
  struct Node {
    State state;
    Action action{};
    std::ptrdiff_t parent = -1;
    double g = 0.0;
    std::string key;
  };
  struct Entry {
    double f;
    double g;
    std::size_t order;
    std::size_t node;
    bool operator<(const Entry& other) const {  // priority_queue pops the largest
      if (f != other.f) return f > other.f;
      if (g != other.g) return g < other.g;  // deeper first among equals
      return order > other.order;
    }
  };
  AStarResult<State, Action> result;
  if (goals.empty() || options.solutions == 0) return result;

  auto h = [&](const State& s) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& goal : goals) best = std::min(best, domain.heuristic(s, goal));
    return best;
  };
  std::vector<Node> nodes;
  std::priority_queue<Entry> open;
  std::map<std::string, std::size_t> expansions;
  std::size_t order = 0;
  nodes.push_back(Node{start, Action{}, -1, 0.0, domain.key(start)});
  open.push(Entry{h(start), 0.0, order++, 0});

  auto on_path = [&](std::size_t node, const std::string& key) {
    for (auto n = static_cast<std::ptrdiff_t>(node); n >= 0;
         n = nodes[static_cast<std::size_t>(n)].parent)
      if (nodes[static_cast<std::size_t>(n)].key == key) return true;
    return false;
  };

  while (!open.empty()) {
    if (result.expansions >= options.max_expansions) return result;
    const Entry entry = open.top();
    open.pop();
    const std::size_t index = entry.node;
    std::size_t& count = expansions[nodes[index].key];
    if (count >= options.solutions) continue;
    ++count;
    ++result.expansions;

    // A goal state: record the path that reached it.
    for (std::size_t gi = 0; gi < goals.size(); ++gi) {
      if (!domain.satisfies(nodes[index].state, goals[gi])) continue;
      AStarSolution<State, Action> solution;
      solution.cost = nodes[index].g;
      solution.goal_index = gi;
      for (auto n = static_cast<std::ptrdiff_t>(index); n >= 0;
           n = nodes[static_cast<std::size_t>(n)].parent) {
        solution.states.insert(solution.states.begin(), nodes[static_cast<std::size_t>(n)].state);
        if (nodes[static_cast<std::size_t>(n)].parent >= 0)
          solution.actions.insert(solution.actions.begin(),
                                  nodes[static_cast<std::size_t>(n)].action);
      }
      result.solutions.push_back(std::move(solution));
      if (result.solutions.size() >= options.solutions) return result;
      break;
    }

    for (auto& step : domain.successors(nodes[index].state)) {
      std::string key = domain.key(step.next);
      if (on_path(index, key)) continue;
      auto seen = expansions.find(key);
      if (seen != expansions.end() && seen->second >= options.solutions) continue;
      const double g = nodes[index].g + step.cost;
      const double f = g + h(step.next);
      nodes.push_back(Node{std::move(step.next), std::move(step.action),
                           static_cast<std::ptrdiff_t>(index), g, std::move(key)});
      open.push(Entry{f, g, order++, nodes.size() - 1});
    }
  }
  result.exhausted = true;
  return result;
}

}  // namespace autoexp::planner
