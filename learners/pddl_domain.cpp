// Composing primitive PDDL actions along the generalized task tree.
#include "learners/pddl_domain.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace autoexp::learners {

namespace internal {
extern const char* const kPddlPrimitives;
}  // namespace internal

namespace {

// "FetchingAnObject" → "fetching-an-object", "ClosingAContainer" → "closing-a-container",
// "REPLACEABLE-FUNCTION-PICK" → "replaceable-function-pick".
std::string action_name(const std::string& task) {
  std::string out;
  for (std::size_t i = 0; i < task.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(task[i]);
    // A word starts at an upper-case letter after a lower-case one ("FetchAnd") or before
    // one ("AContainer").
    if (std::isupper(c) && i > 0) {
      const bool after_lower = std::islower(static_cast<unsigned char>(task[i - 1]));
      const bool before_lower = i + 1 < task.size() &&
                                std::isupper(static_cast<unsigned char>(task[i - 1])) &&
                                std::islower(static_cast<unsigned char>(task[i + 1]));
      if (after_lower || before_lower) out += '-';
    }
    out += std::isalnum(c) ? static_cast<char>(std::tolower(c)) : '-';
  }
  return out;
}

// A literal's atom and polarity.
std::pair<std::string, bool> atom_of(const std::string& literal) {
  const std::string neg = "(not ";
  if (literal.rfind(neg, 0) == 0 && literal.size() > neg.size() + 1) {
    return {literal.substr(neg.size(), literal.size() - neg.size() - 1), false};
  }
  return {literal, true};
}

std::string literal_of(const std::string& atom, bool positive) {
  return positive ? atom : "(not " + atom + ")";
}

std::vector<std::string> strings(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array()) throw std::invalid_argument(where + ": expected an array of strings");
  std::vector<std::string> out;
  for (const auto& s : j) {
    if (!s.is_string()) throw std::invalid_argument(where + ": expected an array of strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

// Composes `steps` in order into one action.
PddlAction compose(const std::string& task, const std::vector<const PddlAction*>& steps) {
  PddlAction a;
  a.task_type = task;
  a.name = action_name(task);
  std::set<std::string> parameters;
  std::map<std::string, bool> state;  // atom → holds after the steps so far
  std::set<std::string> required;
  for (const PddlAction* s : steps) {
    a.steps.push_back(s->name);
    parameters.insert(s->parameters.begin(), s->parameters.end());
    for (const auto& literal : s->precondition) {
      const auto [atom, positive] = atom_of(literal);
      auto it = state.find(atom);
      if (it != state.end()) continue;  // established (or undone) by an earlier step
      if (required.insert(literal).second) a.precondition.push_back(literal);
    }
    for (const auto& literal : s->effect) {
      const auto [atom, positive] = atom_of(literal);
      state[atom] = positive;
    }
  }
  a.parameters.assign(parameters.begin(), parameters.end());
  for (const auto& [atom, positive] : state) a.effect.push_back(literal_of(atom, positive));
  return a;
}

// The node's children with ignored (control-flow) nodes replaced by their own children.
void effective_children(const GttNode& node, const PddlPrimitives& p,
                        std::vector<const GttNode*>& out, double presence) {
  for (const GttNode* c : node.ordered_children()) {
    const double here = presence * c->presence;
    if (here < p.min_presence) continue;
    if (std::find(p.ignored.begin(), p.ignored.end(), c->task_type) != p.ignored.end()) {
      effective_children(*c, p, out, here);
    } else {
      out.push_back(c);
    }
  }
}

// Post-order: the action of `node` (nullopt when some step has none).
std::optional<PddlAction> learn(const GttNode& node, const PddlPrimitives& p,
                                std::map<std::string, PddlAction>& best,
                                std::set<std::string>& used_primitives) {
  std::vector<const GttNode*> children;
  effective_children(node, p, children, 1.0);
  std::vector<std::optional<PddlAction>> below;
  for (const GttNode* c : children) below.push_back(learn(*c, p, best, used_primitives));
  if (node.path.empty()) return std::nullopt;
  auto prim = p.actions.find(node.task_type);
  if (prim != p.actions.end()) {
    used_primitives.insert(node.task_type);
    PddlAction a = prim->second;
    a.instances = node.instances;
    return a;
  }
  if (children.empty()) return std::nullopt;
  std::vector<const PddlAction*> steps;
  for (const auto& b : below) {
    if (!b) return std::nullopt;
    steps.push_back(&*b);
  }
  PddlAction a = compose(node.task_type, steps);
  a.instances = node.instances;
  auto it = best.find(node.task_type);
  if (it == best.end() || it->second.instances < a.instances) best[node.task_type] = a;
  return a;
}

void append_list(std::string& out, const std::vector<std::string>& literals) {
  if (literals.empty()) {
    out += "(and)";
  } else if (literals.size() == 1) {
    out += literals[0];
  } else {
    out += "(and";
    for (const auto& l : literals) out += " " + l;
    out += ")";
  }
}

}  // namespace

PddlPrimitives PddlPrimitives::from_json(const nlohmann::json& json) {
  if (!json.is_object() || json.value("format", "") != "autoexp-pddl-primitives") {
    throw std::invalid_argument("format: expected \"autoexp-pddl-primitives\"");
  }
  PddlPrimitives p;
  if (!json.contains("types") || !json["types"].is_object()) {
    throw std::invalid_argument("types: expected an object");
  }
  for (const auto& [v, t] : json["types"].items()) {
    if (!t.is_string()) throw std::invalid_argument("types." + v + ": expected a string");
    p.types[v] = t.get<std::string>();
  }
  p.ignored = strings(json.value("ignored", nlohmann::json::array()), "ignored");
  if (!json.contains("primitives") || !json["primitives"].is_array()) {
    throw std::invalid_argument("primitives: expected an array");
  }
  for (std::size_t i = 0; i < json["primitives"].size(); ++i) {
    const auto& j = json["primitives"][i];
    const std::string where = fmt::format("primitives[{}]", i);
    if (!j.is_object() || !j.contains("task") || !j["task"].is_string()) {
      throw std::invalid_argument(where + ".task: expected a string");
    }
    PddlAction a;
    a.primitive = true;
    a.task_type = j["task"].get<std::string>();
    a.name = action_name(a.task_type);
    a.parameters = strings(j.value("parameters", nlohmann::json::array()), where + ".parameters");
    for (const auto& v : a.parameters) {
      if (!p.types.count(v)) throw std::invalid_argument(where + ": untyped parameter " + v);
    }
    std::sort(a.parameters.begin(), a.parameters.end());
    a.precondition =
        strings(j.value("precondition", nlohmann::json::array()), where + ".precondition");
    a.effect = strings(j.value("effect", nlohmann::json::array()), where + ".effect");
    p.actions[a.task_type] = std::move(a);
  }
  return p;
}

PddlPrimitives PddlPrimitives::builtin() {
  return from_json(nlohmann::json::parse(internal::kPddlPrimitives));
}

PddlDomain learn_pddl_domain(const GeneralizedTaskTree& tree, const PddlPrimitives& primitives,
                             const std::string& name) {
  std::map<std::string, PddlAction> best;
  std::set<std::string> used;
  learn(tree.root(), primitives, best, used);
  PddlDomain d;
  d.name = name;
  d.types = primitives.types;
  for (const auto& t : used) d.actions.push_back(primitives.actions.at(t));
  for (auto& [t, a] : best) d.actions.push_back(std::move(a));
  return d;
}

std::string PddlDomain::to_pddl() const {
  std::set<std::string> type_names;
  for (const auto& [v, t] : types) type_names.insert(t);
  // Predicates with typed arguments, as used by the actions.
  std::map<std::string, std::string> predicates;
  for (const auto& a : actions) {
    for (const auto* list : {&a.precondition, &a.effect}) {
      for (const auto& literal : *list) {
        std::string atom = atom_of(literal).first;
        atom = atom.substr(1, atom.size() - 2);
        std::string head, declared;
        std::size_t pos = 0;
        while (pos < atom.size()) {
          const std::size_t end = std::min(atom.find(' ', pos), atom.size());
          const std::string word = atom.substr(pos, end - pos);
          if (head.empty()) {
            head = word;
          } else {
            auto t = types.find(word);
            declared += " " + word + " - " + (t == types.end() ? "object" : t->second);
          }
          pos = end + 1;
        }
        predicates.emplace(head, "(" + head + declared + ")");
      }
    }
  }
  std::string out = fmt::format(
      "(define (domain {})\n  (:requirements :strips :typing "
      ":negative-preconditions)\n  (:types",
      name);
  for (const auto& t : type_names) out += " " + t;
  out += ")\n  (:predicates";
  for (const auto& [h, p] : predicates) out += "\n    " + p;
  out += ")\n";
  for (const auto& a : actions) {
    out += "\n";
    if (a.primitive) {
      out += fmt::format("  ; primitive: {}\n", a.task_type);
    } else {
      out += fmt::format("  ; constructed from {} ({} contexts):", a.task_type, a.instances);
      for (const auto& s : a.steps) out += " " + s;
      out += "\n";
    }
    out += fmt::format("  (:action {}\n    :parameters (", a.name);
    for (std::size_t i = 0; i < a.parameters.size(); ++i) {
      auto t = types.find(a.parameters[i]);
      out += (i ? " " : "") + a.parameters[i] + " - " + (t == types.end() ? "object" : t->second);
    }
    out += ")\n    :precondition ";
    append_list(out, a.precondition);
    out += "\n    :effect ";
    append_list(out, a.effect);
    out += ")\n";
  }
  out += ")\n";
  return out;
}

}  // namespace autoexp::learners
