// Designator: properties, refinement chains and the CRAM notation.
#include "scenario/plans/designator.h"

#include <stdexcept>

#include "scenario/plans/plan.h"

namespace autoexp::scenario::plans {

std::string_view to_string(DesignatorKind kind) {
  switch (kind) {
    case DesignatorKind::kObject:
      return "object";
    case DesignatorKind::kLocation:
      return "location";
    case DesignatorKind::kAction:
      return "action";
  }
  return "unknown";
}

Designator::Designator(DesignatorKind kind, nlohmann::json properties)
    : data_(std::make_shared<Data>()) {
  if (properties.is_null()) properties = nlohmann::json::object();
  if (!properties.is_object()) {
    throw std::invalid_argument("designator properties must be a JSON object, got " +
                                properties.dump());
  }
  data_->kind = kind;
  data_->properties = std::move(properties);
}

bool Designator::has(std::string_view key) const { return data_->properties.contains(key); }

const nlohmann::json& Designator::at(std::string_view key) const {
  const auto it = data_->properties.find(key);
  if (it == data_->properties.end()) {
    throw std::out_of_range("designator " + to_string() + " has no property '" + std::string(key) +
                            "'");
  }
  return *it;
}

std::string Designator::text(std::string_view key, std::string fallback) const {
  const auto it = data_->properties.find(key);
  if (it == data_->properties.end() || !it->is_string()) return fallback;
  return it->get<std::string>();
}

Designator Designator::with(std::string_view key, nlohmann::json value) const {
  nlohmann::json props = data_->properties;
  props[std::string(key)] = std::move(value);
  return Designator(data_->kind, std::move(props));
}

Designator Designator::with_all(const nlohmann::json& more) const {
  nlohmann::json props = data_->properties;
  for (const auto& [key, value] : more.items()) props[key] = value;
  return Designator(data_->kind, std::move(props));
}

void Designator::equate(const Designator& later) const {
  std::shared_ptr<Data> last = data_;
  while (last->next) last = last->next;
  if (last == later.data_) return;
  last->next = later.data_;
  later.data_->prev = last;
  if (PlanRuntime* runtime = PlanRuntime::active()) {
    runtime->record_equate(Designator(last), later);
  }
}

Designator Designator::current() const {
  std::shared_ptr<Data> last = data_;
  while (last->next) last = last->next;
  return Designator(last);
}

std::optional<Designator> Designator::previous() const {
  if (auto p = data_->prev.lock()) return Designator(p);
  return std::nullopt;
}

nlohmann::json Designator::to_json() const {
  return {{"kind", plans::to_string(data_->kind)}, {"properties", data_->properties}};
}

namespace {

// Values in CRAM notation: nested designator JSON becomes (a kind ...), objects become
// property lists, arrays space-separated lists.
std::string cram_value(const nlohmann::json& v);

std::string cram_properties(const nlohmann::json& props) {
  std::string out;
  for (const auto& [key, value] : props.items()) {
    out.append(" (").append(key).append(" ").append(cram_value(value)).append(")");
  }
  return out;
}

std::string cram_value(const nlohmann::json& v) {
  std::string out;
  if (v.is_object() && v.contains("kind") && v.contains("properties") && v.size() == 2 &&
      v.at("kind").is_string()) {
    const std::string kind = v.at("kind").get<std::string>();
    out.append(kind == "object" || kind == "action" ? "(an " : "(a ");
    out.append(kind).append(cram_properties(v.at("properties"))).append(")");
    return out;
  }
  if (v.is_object()) {
    const std::string inner = cram_properties(v);
    out.append("(").append(inner.empty() ? inner : inner.substr(1)).append(")");
    return out;
  }
  if (v.is_array()) {
    out.append("(");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out.append(" ");
      out.append(cram_value(v[i]));
    }
    out.append(")");
    return out;
  }
  return v.dump();
}

}  // namespace

std::string Designator::to_string() const { return cram_value(to_json()); }

std::string Designator::summary() const {
  for (const char* key : {"type", "name"}) {
    const std::string t = text(key);
    if (!t.empty()) return t;
  }
  return std::string(plans::to_string(data_->kind));
}

}  // namespace autoexp::scenario::plans
