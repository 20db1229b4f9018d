// Queries over the loaded knowledge base: preferences, tableware, seat places, object types,
// the semantic map and residence locations.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scenario/knowledge/knowledge.h"

namespace autoexp::scenario {
namespace {

template <typename Map>
const typename Map::mapped_type& find_or_throw(const Map& map, const std::string& key,
                                               const char* what) {
  auto it = map.find(key);
  if (it == map.end()) {
    throw std::out_of_range(fmt::format("unknown {} '{}' in the knowledge base", what, key));
  }
  return it->second;
}

}  // namespace

double Container::degree(double q) const {
  const double span = range.second - range.first;
  if (span <= 0) return 0.0;
  return std::clamp((q - range.first) / span, 0.0, 1.0);
}

double Container::joint_value(double d) const {
  return range.first + std::clamp(d, 0.0, 1.0) * (range.second - range.first);
}

const std::string& KnowledgeBase::day_type(const std::string& day) const {
  return find_or_throw(day_types_, day, "day");
}

MealPreference KnowledgeBase::preference(const std::string& person, const std::string& day,
                                         const std::string& meal) const {
  const Person& p = find_or_throw(persons_, person, "person");
  const auto& by_meal = find_or_throw(p.meals, day_type(day), "day type of person");
  return find_or_throw(by_meal, meal, "meal");
}

int KnowledgeBase::seat_number(const std::string& person) const {
  return find_or_throw(persons_, person, "person").seat;
}

const std::vector<std::string>& KnowledgeBase::tableware(const std::string& dish) const {
  return find_or_throw(dishes_, dish, "dish");
}

std::vector<std::string> KnowledgeBase::objects_for(const std::string& person,
                                                    const std::string& day,
                                                    const std::string& meal) const {
  std::vector<std::string> out;
  const MealPreference pref = preference(person, day, meal);
  if (pref.eats_out) return out;
  for (const auto& dish : pref.dishes) {
    for (const auto& type : tableware(dish)) {
      if (std::find(out.begin(), out.end(), type) == out.end()) out.push_back(type);
    }
  }
  return out;
}

std::vector<std::string> KnowledgeBase::seat_places(const std::string& type) const {
  auto it = places_.find(type);
  if (it != places_.end()) return it->second;
  if (!types_.count(type)) throw std::out_of_range("unknown object type '" + type + "'");
  return {};
}

bool KnowledgeBase::goes_anywhere(const std::string& type) const { return !places_.count(type); }

std::pair<Interval, Interval> KnowledgeBase::seat_region_box(
    const std::vector<std::string>& regions) const {
  std::optional<Interval> x, y;
  auto intersect = [](std::optional<Interval>& acc, const Interval& v) {
    if (!acc) {
      acc = v;
    } else {
      acc = Interval{std::max(acc->first, v.first), std::min(acc->second, v.second)};
    }
  };
  for (const auto& name : regions) {
    const SeatRegion& r = find_or_throw(regions_, name, "seat region");
    if (r.x) intersect(x, *r.x);
    if (r.y) intersect(y, *r.y);
  }
  const Interval bx = x.value_or(neutral_.first);
  const Interval by = y.value_or(neutral_.second);
  if (bx.first > bx.second || by.first > by.second) {
    std::string list;
    for (const auto& r : regions) list += (list.empty() ? "" : ", ") + r;
    throw std::invalid_argument("seat regions {" + list + "} do not intersect");
  }
  return {bx, by};
}

bool can_be_stood_upon(const ObjectType& type) {
  constexpr double kThinnest = 0.015;  // m: a newspaper (1.2 cm), not a plate (2.5 cm)
  return type.shape == "flat" && type.category != "tableware" && type.dimensions[2] <= kThinnest;
}

const ObjectType& KnowledgeBase::object_type(const std::string& name) const {
  return find_or_throw(types_, name, "object type");
}

bool KnowledgeBase::has_object_type(const std::string& name) const {
  return types_.count(name) > 0;
}

const ObjectType& KnowledgeBase::object_type_by_label(const std::string& label) const {
  for (const auto& name : type_names_) {
    const ObjectType& t = types_.at(name);
    if (t.label == label) return t;
  }
  throw std::out_of_range("unknown object label '" + label + "' in the knowledge base");
}

const std::vector<Grasp>& KnowledgeBase::grasps(const std::string& type) const {
  return object_type(type).grasps;
}

const Location& KnowledgeBase::location(const std::string& name) const {
  return find_or_throw(locations_, name, "location");
}

bool KnowledgeBase::has_location(const std::string& name) const {
  return locations_.count(name) > 0;
}

const Container& KnowledgeBase::container(const std::string& name) const {
  return find_or_throw(containers_, name, "container");
}

const Container* KnowledgeBase::container_of(const std::string& location_name) const {
  const Location& l = location(location_name);
  if (!l.is_container()) return nullptr;
  return &containers_.at(l.container);
}

const Table& KnowledgeBase::table(const std::string& name) const {
  return find_or_throw(tables_, name, "table");
}

bool KnowledgeBase::fits(const std::string& type, const std::string& location_name) const {
  const ObjectType& t = object_type(type);
  const Location& l = location(location_name);
  if (t.dimensions[2] > l.clearance) return false;
  // the footprint must fit the site in some orientation (half extents bound the centre, so the
  // whole usable area is the site plus a margin of the object's own half size; we require the
  // object to fit inside the site itself to keep it off the edges)
  const double a = std::max(t.dimensions[0], t.dimensions[1]);
  const double b = std::min(t.dimensions[0], t.dimensions[1]);
  const double ex = 2 * std::max(l.extent[0], l.extent[1]);
  const double ey = 2 * std::min(l.extent[0], l.extent[1]);
  return a <= ex && b <= ey;
}

std::vector<ResidenceEntry> KnowledgeBase::usual_locations(const std::string& type) const {
  auto it = residence_by_type_.find(type);
  if (it != residence_by_type_.end()) return it->second;
  const ObjectType& t = object_type(type);
  auto ct = residence_by_category_.find(t.category);
  if (ct != residence_by_category_.end()) return ct->second;
  return {};
}

std::vector<ResidenceEntry> KnowledgeBase::possible_residence_locations(
    const std::string& type) const {
  std::vector<ResidenceEntry> out = usual_locations(type);
  for (const auto& name : location_names_) {
    const bool listed = std::any_of(out.begin(), out.end(),
                                    [&](const ResidenceEntry& e) { return e.location == name; });
    if (!listed && fits(type, name)) out.push_back({name, unusual_prior_});
  }
  return out;
}

std::vector<ResidenceEntry> KnowledgeBase::household_locations(const std::string& type) const {
  auto it = household_by_type_.find(type);
  if (it != household_by_type_.end()) return it->second;
  auto ct = household_by_category_.find(object_type(type).category);
  if (ct != household_by_category_.end()) return ct->second;
  return usual_locations(type);
}

bool KnowledgeBase::is_usual_location(const std::string& type,
                                      const std::string& location_name) const {
  const auto usual = usual_locations(type);
  return std::any_of(usual.begin(), usual.end(),
                     [&](const ResidenceEntry& e) { return e.location == location_name; });
}

}  // namespace autoexp::scenario
