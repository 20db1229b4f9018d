// Designators (thesis 4.2, CRAM): vague descriptions of objects, locations and actions as
// nested key/value trees. A designator is a handle: copies describe the same entity. When
// perception or reasoning refines a description, the plan makes a new designator and
// equates it with the old one (equate), so that the chain old -> new is recorded and
// current() always gives the newest description.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "recorder/recorder.h"

namespace autoexp::scenario::plans {

/// What a designator describes.
enum class DesignatorKind { kObject, kLocation, kAction };

/// "object", "location", "action".
std::string_view to_string(DesignatorKind kind);

/// A designator: kind plus properties (a JSON object whose values may be nested objects,
/// arrays or other designators' JSON). Properties are immutable; refine by with() + equate().
class Designator {
 public:
  /// Throws std::invalid_argument when `properties` is not a JSON object.
  Designator(DesignatorKind kind, nlohmann::json properties);
  static Designator object(nlohmann::json properties) {
    return Designator(DesignatorKind::kObject, std::move(properties));
  }
  static Designator location(nlohmann::json properties) {
    return Designator(DesignatorKind::kLocation, std::move(properties));
  }
  static Designator action(nlohmann::json properties) {
    return Designator(DesignatorKind::kAction, std::move(properties));
  }

  DesignatorKind kind() const { return data_->kind; }
  /// This description's own properties (not the newest of its chain; see current()).
  const nlohmann::json& properties() const { return data_->properties; }
  bool has(std::string_view key) const;
  /// The property `key`; throws std::out_of_range naming the key when absent.
  const nlohmann::json& at(std::string_view key) const;
  /// The property as T, or nullopt when absent or of another type.
  template <typename T>
  std::optional<T> get(std::string_view key) const {
    const auto it = data_->properties.find(key);
    if (it == data_->properties.end()) return std::nullopt;
    try {
      return it->template get<T>();
    } catch (const nlohmann::json::exception&) {
      return std::nullopt;
    }
  }
  /// A string property, or `fallback`.
  std::string text(std::string_view key, std::string fallback = {}) const;

  /// A new designator (not yet equated) with `key` set to `value` (other properties copied).
  Designator with(std::string_view key, nlohmann::json value) const;
  /// A new designator with every key of `more` (a JSON object) set.
  Designator with_all(const nlohmann::json& more) const;

  /// equate-designators: `later` describes the same entity as this designator (or its
  /// newest refinement). Records the link when a plan runtime with a recorder is active.
  void equate(const Designator& later) const;
  /// The newest designator of this one's equate chain (this one when never equated).
  Designator current() const;
  /// The designator this one was refined from, if any.
  std::optional<Designator> previous() const;
  /// True when both handles are the same description.
  bool same_as(const Designator& other) const { return data_ == other.data_; }

  /// {"kind": ..., "properties": {...}} (nested designators appear in their JSON form).
  nlohmann::json to_json() const;
  /// CRAM notation, e.g. (an object (type "cup") (at (a location (on "counter")))).
  std::string to_string() const;
  /// A short nominal value for parameter annotations: the "type", else "name", else the kind.
  std::string summary() const;

  /// Recording state: the id this description has in the episode (0 until recorded).
  recorder::DesignatorId recorded_id() const { return data_->id; }
  void set_recorded_id(recorder::DesignatorId id) const { data_->id = id; }

 private:
  struct Data {
    DesignatorKind kind;
    nlohmann::json properties;
    recorder::DesignatorId id;
    std::shared_ptr<Data> next;  // refinement (equate)
    std::weak_ptr<Data> prev;
  };
  explicit Designator(std::shared_ptr<Data> data) : data_(std::move(data)) {}
  std::shared_ptr<Data> data_;
};

}  // namespace autoexp::scenario::plans
