// Loading the knowledge base from its YAML files, with every problem reported as
// FILE:LINE:COL and the names cross-checked between the files.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "autoexp/build_info.h"
#include "scenario/knowledge/internal/yaml_reader.h"
#include "scenario/knowledge/knowledge.h"

namespace autoexp::scenario {

using internal::YamlReader;

KnowledgeError::KnowledgeError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p;
        return text;
      }()),
      problems_(std::move(problems)) {}

std::filesystem::path KnowledgeBase::default_dir() {
  return std::filesystem::path(autoexp::kSourceDir) / "scenario" / "knowledge";
}

/// Builds a KnowledgeBase file by file (friend of KnowledgeBase).
struct KnowledgeLoader {
  KnowledgeBase kb;
  std::filesystem::path dir;
  std::vector<std::string> problems;

  YAML::Node open(const char* name, YamlReader& r) {
    const auto path = dir / name;
    std::ifstream in(path);
    if (!in) {
      r.error(fmt::format("cannot read {}; expected the knowledge file to exist", path.string()));
      return YAML::Node();
    }
    std::stringstream text;
    text << in.rdbuf();
    YAML::Node root = r.parse(text.str());
    if (root && !r.expect_map(root, name)) return YAML::Node();
    return root;
  }

  std::string file(const char* name) const { return (dir / name).string(); }

  void persons() {
    YamlReader r(file("persons.yaml"), &problems);
    YAML::Node root = open("persons.yaml", r);
    if (!root) return;
    r.check_keys(root, {"day-types", "meals", "persons"}, "persons.yaml");
    YAML::Node day_types = r.require(root, "day-types", "persons.yaml");
    if (r.expect_map(day_types, "day-types")) {
      for (const auto& entry : day_types) {
        const std::string type = r.string(entry.first, "day type");
        for (const auto& day : r.strings(entry.second, "days of " + type)) {
          kb.day_types_[day] = type;
        }
      }
    }
    kb.meal_names_ = r.strings(r.require(root, "meals", "persons.yaml"), "meals");
    YAML::Node people = r.require(root, "persons", "persons.yaml");
    if (!r.expect_map(people, "persons")) return;
    for (const auto& entry : people) {
      const std::string name = r.string(entry.first, "person");
      const YAML::Node& p = entry.second;
      if (!r.expect_map(p, "person " + name)) continue;
      KnowledgeBase::Person person;
      person.seat = r.integer(r.require(p, "seat", "person " + name), 0, "seat of " + name);
      for (const auto& field : p) {
        const std::string key = field.first.as<std::string>("");
        if (key == "seat") continue;
        if (!kb.day_types_.empty() &&
            std::none_of(kb.day_types_.begin(), kb.day_types_.end(),
                         [&](const auto& d) { return d.second == key; })) {
          r.error(field.first, fmt::format("'{}' of person {} is not a day type; expected one of "
                                           "the day-types keys (workday, weekend)",
                                           key, name));
          continue;
        }
        if (!r.expect_map(field.second, fmt::format("{} {}", name, key))) continue;
        for (const auto& meal : field.second) {
          const std::string meal_name = r.string(meal.first, "meal");
          if (std::find(kb.meal_names_.begin(), kb.meal_names_.end(), meal_name) ==
              kb.meal_names_.end()) {
            r.error(meal.first,
                    fmt::format("unknown meal '{}'; expected one of the meals list", meal_name));
          }
          MealPreference pref;
          if (meal.second.IsScalar()) {
            if (meal.second.Scalar() == "eats-out") {
              pref.eats_out = true;
            } else {
              r.error(meal.second, fmt::format("'{}' for {} {} {}; expected a list of dishes or "
                                               "eats-out",
                                               meal.second.Scalar(), name, key, meal_name));
            }
          } else {
            pref.dishes = r.strings(meal.second, fmt::format("{} {} {}", name, key, meal_name));
          }
          person.meals[key][meal_name] = pref;
        }
      }
      kb.person_names_.push_back(name);
      kb.persons_[name] = person;
    }
  }

  void meals() {
    YamlReader r(file("meals.yaml"), &problems);
    YAML::Node root = open("meals.yaml", r);
    if (!root) return;
    r.check_keys(root, {"dishes"}, "meals.yaml");
    YAML::Node dishes = r.require(root, "dishes", "meals.yaml");
    if (!r.expect_map(dishes, "dishes")) return;
    for (const auto& entry : dishes) {
      const std::string dish = r.string(entry.first, "dish");
      kb.dishes_[dish] = r.strings(entry.second, "tableware of " + dish);
      for (std::size_t i = 0; i < entry.second.size(); ++i) {
        pending_types.push_back({kb.dishes_[dish][i], entry.second[i], "meals.yaml"});
      }
    }
  }

  void seat_places() {
    YamlReader r(file("seat_places.yaml"), &problems);
    YAML::Node root = open("seat_places.yaml", r);
    if (!root) return;
    r.check_keys(root, {"seat-area", "neutral", "regions", "places", "anywhere"},
                 "seat_places.yaml");
    auto xy = [&](const YAML::Node& n, const std::string& what) {
      std::pair<Interval, Interval> out{};
      if (!r.expect_map(n, what)) return out;
      r.check_keys(n, {"x", "y"}, what);
      out.first = r.interval(r.require(n, "x", what), what + " x");
      out.second = r.interval(r.require(n, "y", what), what + " y");
      return out;
    };
    kb.seat_area_ = xy(r.require(root, "seat-area", "seat_places.yaml"), "seat-area");
    kb.neutral_ = xy(r.require(root, "neutral", "seat_places.yaml"), "neutral");
    YAML::Node regions = r.require(root, "regions", "seat_places.yaml");
    if (r.expect_map(regions, "regions")) {
      for (const auto& entry : regions) {
        const std::string name = r.string(entry.first, "region");
        SeatRegion region;
        if (r.expect_map(entry.second, "region " + name)) {
          r.check_keys(entry.second, {"x", "y"}, "region " + name);
          if (entry.second["x"]) region.x = r.interval(entry.second["x"], name + " x");
          if (entry.second["y"]) region.y = r.interval(entry.second["y"], name + " y");
          if (!region.x && !region.y) {
            r.error(entry.second,
                    fmt::format("region {} constrains no axis; expected x and/or y", name));
          }
        }
        kb.regions_[name] = region;
      }
    }
    YAML::Node places = r.require(root, "places", "seat_places.yaml");
    if (r.expect_map(places, "places")) {
      for (const auto& entry : places) {
        const std::string type = r.string(entry.first, "object type");
        pending_types.push_back({type, entry.first, "seat_places.yaml"});
        auto names = r.strings(entry.second, "places of " + type);
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (!kb.regions_.count(names[i])) {
            r.error(entry.second[i], fmt::format("unknown seat region '{}'; expected one of the "
                                                 "regions above",
                                                 names[i]));
          }
        }
        kb.places_[type] = names;
      }
    }
    if (root["anywhere"]) {
      kb.anywhere_ = r.strings(root["anywhere"], "anywhere");
      for (std::size_t i = 0; i < kb.anywhere_.size(); ++i) {
        pending_types.push_back({kb.anywhere_[i], root["anywhere"][i], "seat_places.yaml"});
      }
    }
  }

  void objects() {
    YamlReader r(file("objects.yaml"), &problems);
    YAML::Node root = open("objects.yaml", r);
    if (!root) return;
    r.check_keys(root, {"types"}, "objects.yaml");
    YAML::Node types = r.require(root, "types", "objects.yaml");
    if (!r.expect_map(types, "types")) return;
    static const std::set<std::string> kCategories = {
        "tableware", "cutlery", "food", "perishable", "decoration", "misc", "obstacle"};
    static const std::set<std::string> kShapes = {"cylinder", "flat", "round", "elongated", "box"};
    static const std::set<std::string> kVisualTypes = {"box", "cylinder", "capsule", "ellipsoid",
                                                       "sphere"};
    for (const auto& entry : types) {
      ObjectType t;
      t.name = r.string(entry.first, "object type");
      const YAML::Node& n = entry.second;
      const std::string what = "object type " + t.name;
      if (!r.expect_map(n, what)) continue;
      r.check_keys(n,
                   {"label", "category", "shape", "color", "mass", "dimensions", "shared",
                    "two-handed", "collision", "visual", "grasps"},
                   what);
      t.label = r.string(r.require(n, "label", what), what + " label");
      t.category = r.string(r.require(n, "category", what), what + " category");
      if (n["category"] && !kCategories.count(t.category)) {
        r.error(n["category"], fmt::format("unknown category '{}'; expected tableware, cutlery, "
                                           "food, perishable, decoration, misc or obstacle",
                                           t.category));
      }
      t.shape = r.string(r.require(n, "shape", what), what + " shape");
      if (n["shape"] && !kShapes.count(t.shape)) {
        r.error(n["shape"], fmt::format("unknown shape '{}'; expected cylinder, flat, round, "
                                        "elongated or box",
                                        t.shape));
      }
      YAML::Node color = r.require(n, "color", what);
      if (r.expect_map(color, what + " color")) {
        r.check_keys(color, {"name", "rgb"}, what + " color");
        t.color_name = r.string(r.require(color, "name", what + " color"), "colour name");
        t.color_rgb = r.vec3(r.require(color, "rgb", what + " color"), "colour rgb");
      }
      t.mass = r.number_in(r.require(n, "mass", what), 1e-3, 100.0, what + " mass");
      t.dimensions = r.vec3(r.require(n, "dimensions", what), what + " dimensions");
      if (n["shared"]) t.shared = r.boolean(n["shared"], what + " shared");
      if (n["two-handed"]) t.two_handed = r.boolean(n["two-handed"], what + " two-handed");
      YAML::Node collision = r.require(n, "collision", what);
      if (r.expect_sequence(collision, what + " collision")) {
        for (const auto& b : collision) {
          if (!r.expect_map(b, what + " collision box")) continue;
          r.check_keys(b, {"pos", "size"}, what + " collision box");
          Box box;
          box.pos = r.vec3(r.require(b, "pos", "collision box"), "collision pos");
          box.size = r.vec3(r.require(b, "size", "collision box"), "collision size");
          for (double s : box.size) {
            if (s <= 0) r.error(b, "collision box size must be positive half extents");
          }
          t.collision.push_back(box);
        }
        if (collision.size() == 0) r.error(collision, what + " has no collision box; expected one");
      }
      YAML::Node visual = r.require(n, "visual", what);
      if (r.expect_sequence(visual, what + " visual")) {
        for (const auto& v : visual) {
          if (!r.expect_map(v, what + " visual")) continue;
          r.check_keys(v, {"type", "pos", "size", "fromto", "rgba"}, what + " visual");
          VisualGeom g;
          g.type = r.string(r.require(v, "type", "visual"), "visual type");
          if (!kVisualTypes.count(g.type)) {
            r.error(v["type"], fmt::format("unknown visual type '{}'; expected box, cylinder, "
                                           "capsule, ellipsoid or sphere",
                                           g.type));
          }
          if (v["pos"]) g.pos = r.vec3(v["pos"], "visual pos");
          if (v["fromto"]) {
            auto f = r.numbers(v["fromto"], 6, "visual fromto");
            g.fromto = std::array<double, 6>{f[0], f[1], f[2], f[3], f[4], f[5]};
          }
          YAML::Node size = r.require(v, "size", "visual");
          if (r.expect_sequence(size, "visual size")) {
            for (const auto& s : size) g.size.push_back(r.number(s, "visual size"));
          }
          if (v["rgba"]) {
            auto c = r.numbers(v["rgba"], 4, "visual rgba");
            g.rgba = {c[0], c[1], c[2], c[3]};
          }
          t.visual.push_back(g);
        }
      }
      YAML::Node grasps = r.require(n, "grasps", what);
      if (r.expect_sequence(grasps, what + " grasps")) {
        for (const auto& gn : grasps) {
          if (!r.expect_map(gn, what + " grasp")) continue;
          r.check_keys(gn,
                       {"name", "position", "approach", "closing", "width", "symmetry", "pregrasp"},
                       what + " grasp");
          Grasp g;
          g.name = r.string(r.require(gn, "name", "grasp"), "grasp name");
          g.position = r.vec3(r.require(gn, "position", "grasp " + g.name), "grasp position");
          g.approach = r.direction(r.require(gn, "approach", "grasp " + g.name), "approach");
          g.closing = r.direction(r.require(gn, "closing", "grasp " + g.name), "closing");
          const double dot = g.approach[0] * g.closing[0] + g.approach[1] * g.closing[1] +
                             g.approach[2] * g.closing[2];
          if (std::abs(dot) > 1e-3) {
            r.error(gn, fmt::format("grasp {} of {}: approach and closing are not orthogonal; "
                                    "expected perpendicular unit vectors",
                                    g.name, t.name));
          }
          g.width = r.number_in(r.require(gn, "width", "grasp " + g.name), 0.0, 0.08,
                                "grasp width (the gripper opens 0-0.08 m)");
          g.symmetry = r.integer(r.require(gn, "symmetry", "grasp " + g.name), 0, "symmetry");
          if (gn["pregrasp"]) g.pregrasp = r.number_in(gn["pregrasp"], 0.0, 0.5, "pregrasp");
          t.grasps.push_back(g);
        }
      }
      if (kb.types_.count(t.name)) r.error(entry.first, "duplicate object type " + t.name);
      kb.type_names_.push_back(t.name);
      kb.types_[t.name] = t;
    }
  }

  void furniture() {
    YamlReader r(file("furniture.yaml"), &problems);
    YAML::Node root = open("furniture.yaml", r);
    if (!root) return;
    r.check_keys(root, {"furniture", "containers", "locations", "tables"}, "furniture.yaml");
    std::set<std::string> furniture;
    YAML::Node f = r.require(root, "furniture", "furniture.yaml");
    if (r.expect_map(f, "furniture")) {
      for (const auto& entry : f) furniture.insert(r.string(entry.first, "furniture"));
    }
    auto check_furniture = [&](const YAML::Node& node, const std::string& name) {
      if (node && !furniture.count(name)) {
        r.error(node,
                fmt::format("unknown furniture '{}'; expected one of the furniture keys", name));
      }
    };
    YAML::Node containers = r.require(root, "containers", "furniture.yaml");
    if (r.expect_map(containers, "containers")) {
      for (const auto& entry : containers) {
        Container c;
        c.name = r.string(entry.first, "container");
        const YAML::Node& n = entry.second;
        const std::string what = "container " + c.name;
        if (!r.expect_map(n, what)) continue;
        r.check_keys(n,
                     {"label", "furniture", "kind", "joint", "body", "axis", "anchor", "range",
                      "handle", "open-degree", "self-closing"},
                     what);
        c.label = r.string(r.require(n, "label", what), "label");
        c.furniture = r.string(r.require(n, "furniture", what), "furniture");
        check_furniture(n["furniture"], c.furniture);
        const std::string kind = r.string(r.require(n, "kind", what), "kind");
        if (kind == "prismatic") {
          c.kind = Container::Kind::kPrismatic;
        } else if (kind == "revolute") {
          c.kind = Container::Kind::kRevolute;
        } else if (n["kind"]) {
          r.error(n["kind"],
                  fmt::format("unknown kind '{}'; expected prismatic or revolute", kind));
        }
        c.joint = r.string(r.require(n, "joint", what), "joint");
        c.body = r.string(r.require(n, "body", what), "body");
        c.axis = r.direction(r.require(n, "axis", what), what + " axis");
        c.anchor = r.vec3(r.require(n, "anchor", what), what + " anchor");
        c.range = r.interval(r.require(n, "range", what), what + " range");
        YAML::Node h = r.require(n, "handle", what);
        if (r.expect_map(h, what + " handle")) {
          r.check_keys(h, {"site", "position", "approach", "closing"}, what + " handle");
          c.handle_site = r.string(r.require(h, "site", "handle"), "handle site");
          c.handle_position = r.vec3(r.require(h, "position", "handle"), "handle position");
          c.handle_approach = r.direction(r.require(h, "approach", "handle"), "handle approach");
          c.handle_closing = r.direction(r.require(h, "closing", "handle"), "handle closing");
        }
        if (n["open-degree"])
          c.open_degree = r.number_in(n["open-degree"], 0.0, 1.0, "open-degree");
        if (YAML::Node sc = n["self-closing"]; sc && r.expect_map(sc, what + " self-closing")) {
          r.check_keys(sc, {"below", "torque"}, what + " self-closing");
          c.self_closing_degree =
              r.number_in(r.require(sc, "below", "self-closing"), 0.0, 1.0, "self-closing below");
          c.self_closing_torque = r.number_in(r.require(sc, "torque", "self-closing"), 0.0, 100.0,
                                              "self-closing torque");
          if (c.kind != Container::Kind::kRevolute)
            r.error(sc, "self-closing applies to revolute doors; expected kind: revolute");
        }
        kb.container_names_.push_back(c.name);
        kb.containers_[c.name] = c;
      }
    }
    YAML::Node locations = r.require(root, "locations", "furniture.yaml");
    if (r.expect_map(locations, "locations")) {
      for (const auto& entry : locations) {
        Location l;
        l.name = r.string(entry.first, "location");
        const YAML::Node& n = entry.second;
        const std::string what = "location " + l.name;
        if (!r.expect_map(n, what)) continue;
        r.check_keys(n, {"label", "furniture", "site", "extent", "container", "clearance"}, what);
        l.label = r.string(r.require(n, "label", what), "label");
        l.furniture = r.string(r.require(n, "furniture", what), "furniture");
        check_furniture(n["furniture"], l.furniture);
        l.site = r.string(r.require(n, "site", what), "site");
        auto e = r.numbers(r.require(n, "extent", what), 2, what + " extent");
        l.extent = {e[0], e[1]};
        if (n["container"]) {
          l.container = r.string(n["container"], "container");
          if (!kb.containers_.count(l.container)) {
            r.error(n["container"], fmt::format("unknown container '{}'; expected one of the "
                                                "containers keys",
                                                l.container));
          }
        }
        l.clearance = r.number_in(r.require(n, "clearance", what), 0.0, 3.0, "clearance");
        kb.location_names_.push_back(l.name);
        kb.locations_[l.name] = l;
      }
    }
    YAML::Node tables = r.require(root, "tables", "furniture.yaml");
    if (r.expect_map(tables, "tables")) {
      for (const auto& entry : tables) {
        Table t;
        t.name = r.string(entry.first, "table");
        const std::string what = "table " + t.name;
        if (!r.expect_map(entry.second, what)) continue;
        r.check_keys(entry.second, {"locations", "seats"}, what);
        YAML::Node locs = r.require(entry.second, "locations", what);
        t.locations = r.strings(locs, what + " locations");
        for (std::size_t i = 0; i < t.locations.size(); ++i) {
          if (!kb.locations_.count(t.locations[i])) {
            r.error(locs[i], fmt::format("unknown location '{}'; expected one of the locations",
                                         t.locations[i]));
          }
        }
        t.seats = r.strings(r.require(entry.second, "seats", what), what + " seats");
        kb.table_names_.push_back(t.name);
        kb.tables_[t.name] = t;
      }
    }
  }

  /// residence.yaml (the robot's knowledge) or household.yaml (where the simulated household
  /// really keeps things): `categories` and `types` with prior-weighted location lists.
  void residence_lists(const char* name, bool with_unusual_prior,
                       std::map<std::string, std::vector<ResidenceEntry>>& by_category,
                       std::map<std::string, std::vector<ResidenceEntry>>& by_type) {
    YamlReader r(file(name), &problems);
    YAML::Node root = open(name, r);
    if (!root) return;
    if (with_unusual_prior) {
      r.check_keys(root, {"categories", "types", "unusual-prior"}, name);
    } else {
      r.check_keys(root, {"categories", "types"}, name);
    }
    auto entries = [&](const YAML::Node& list, const std::string& what) {
      std::vector<ResidenceEntry> out;
      if (!r.expect_sequence(list, what)) return out;
      double sum = 0;
      for (const auto& item : list) {
        if (!r.expect_map(item, what)) continue;
        r.check_keys(item, {"location", "prior"}, what);
        ResidenceEntry e;
        e.location = r.string(r.require(item, "location", what), "location");
        if (!kb.locations_.count(e.location)) {
          r.error(item["location"], fmt::format("unknown location '{}' in {}; expected one of "
                                                "furniture.yaml locations",
                                                e.location, what));
        }
        e.prior = r.number_in(r.require(item, "prior", what), 0.0, 1.0, "prior");
        sum += e.prior;
        out.push_back(e);
      }
      if (!out.empty() && std::abs(sum - 1.0) > 1e-6) {
        r.error(list, fmt::format("priors of {} sum to {}; expected 1", what, sum));
      }
      return out;
    };
    if (root["categories"] && r.expect_map(root["categories"], "categories")) {
      for (const auto& entry : root["categories"]) {
        const std::string c = r.string(entry.first, "category");
        by_category[c] = entries(entry.second, "category " + c);
      }
    }
    if (root["types"] && r.expect_map(root["types"], "types")) {
      for (const auto& entry : root["types"]) {
        const std::string t = r.string(entry.first, "object type");
        pending_types.push_back({t, entry.first, name});
        by_type[t] = entries(entry.second, "type " + t);
      }
    }
    if (with_unusual_prior && root["unusual-prior"]) {
      kb.unusual_prior_ = r.number_in(root["unusual-prior"], 0.0, 1.0, "unusual-prior");
    }
  }

  void residence() {
    residence_lists("residence.yaml", true, kb.residence_by_category_, kb.residence_by_type_);
  }
  void household() {
    residence_lists("household.yaml", false, kb.household_by_category_, kb.household_by_type_);
  }

  void sampler() {
    YamlReader r(file("sampler.yaml"), &problems);
    YAML::Node root = open("sampler.yaml", r);
    if (!root) return;
    r.check_keys(root, {"guests", "days", "meals", "meet-probability", "never-together", "table"},
                 "sampler.yaml");
    SamplerRules& s = kb.sampler_;
    s.guests = r.strings(r.require(root, "guests", "sampler.yaml"), "guests");
    for (std::size_t i = 0; i < s.guests.size(); ++i) {
      if (!kb.persons_.count(s.guests[i])) {
        r.error(root["guests"][i], fmt::format("unknown guest '{}'; expected a person of "
                                               "persons.yaml",
                                               s.guests[i]));
      }
    }
    if (s.guests.empty()) r.error(root, "guests is empty; expected at least one guest");
    s.days = r.strings(r.require(root, "days", "sampler.yaml"), "days");
    for (std::size_t i = 0; i < s.days.size(); ++i) {
      if (!kb.day_types_.count(s.days[i])) {
        r.error(root["days"][i], fmt::format("unknown day '{}'; expected a day of persons.yaml "
                                             "day-types",
                                             s.days[i]));
      }
    }
    s.meals = r.strings(r.require(root, "meals", "sampler.yaml"), "meals");
    YAML::Node meet = r.require(root, "meet-probability", "sampler.yaml");
    if (r.expect_map(meet, "meet-probability")) {
      r.check_keys(meet, {"workday", "weekend"}, "meet-probability");
      s.meet_probability_workday = r.number_in(r.require(meet, "workday", "meet-probability"), 0.0,
                                               1.0, "workday meet probability");
      s.meet_probability_weekend = r.number_in(r.require(meet, "weekend", "meet-probability"), 0.0,
                                               1.0, "weekend meet probability");
    }
    if (root["never-together"] && r.expect_sequence(root["never-together"], "never-together")) {
      for (const auto& item : root["never-together"]) {
        if (!r.expect_map(item, "never-together entry")) continue;
        r.check_keys(item, {"day-type", "meal"}, "never-together entry");
        s.never_together.emplace_back(
            r.string(r.require(item, "day-type", "never-together"), "day-type"),
            r.string(r.require(item, "meal", "never-together"), "meal"));
      }
    }
    if (root["table"]) s.table = r.string(root["table"], "table");
    if (!kb.tables_.empty() && !kb.tables_.count(s.table)) {
      r.error(root["table"], fmt::format("unknown table '{}'; expected one of furniture.yaml "
                                         "tables",
                                         s.table));
    }
  }

  void scene() {
    YamlReader r(file("scene.yaml"), &problems);
    YAML::Node root = open("scene.yaml", r);
    if (!root) return;
    r.check_keys(root,
                 {"availability-factor", "unusual-place-probability", "position-noise",
                  "distractor-probability", "distractor-types", "clutter", "floor-obstacles",
                  "chairs", "robot-start", "settle-time"},
                 "scene.yaml");
    SceneConfig& c = kb.scene_;
    auto count = [&](const YAML::Node& n, const std::string& what) {
      auto v = r.interval(n, what);
      if (v.first < 0 || v.first != static_cast<int>(v.first) ||
          v.second != static_cast<int>(v.second)) {
        r.error(n, what + ": expected [min, max] non-negative integers");
      }
      return std::pair<int, int>(static_cast<int>(v.first), static_cast<int>(v.second));
    };
    c.availability_factor = r.number_in(r.require(root, "availability-factor", "scene.yaml"), 0, 10,
                                        "availability-factor");
    c.unusual_place_probability = r.number_in(
        r.require(root, "unusual-place-probability", "scene.yaml"), 0, 1, "probability");
    c.position_noise =
        r.number_in(r.require(root, "position-noise", "scene.yaml"), 0, 1, "position-noise");
    c.distractor_probability = r.number_in(r.require(root, "distractor-probability", "scene.yaml"),
                                           0, 1, "distractor-probability");
    YAML::Node dt = r.require(root, "distractor-types", "scene.yaml");
    c.distractor_types = r.strings(dt, "distractor-types");
    for (std::size_t i = 0; i < c.distractor_types.size(); ++i) {
      pending_types.push_back({c.distractor_types[i], dt[i], "scene.yaml"});
    }
    YAML::Node clutter = r.require(root, "clutter", "scene.yaml");
    if (r.expect_map(clutter, "clutter")) {
      r.check_keys(clutter, {"count", "types", "locations", "seat-area-probability"}, "clutter");
      c.clutter_count = count(r.require(clutter, "count", "clutter"), "clutter count");
      YAML::Node types = r.require(clutter, "types", "clutter");
      c.clutter_types = r.strings(types, "clutter types");
      for (std::size_t i = 0; i < c.clutter_types.size(); ++i) {
        pending_types.push_back({c.clutter_types[i], types[i], "scene.yaml"});
      }
      YAML::Node locs = r.require(clutter, "locations", "clutter");
      c.clutter_locations = r.strings(locs, "clutter locations");
      for (std::size_t i = 0; i < c.clutter_locations.size(); ++i) {
        if (!kb.locations_.count(c.clutter_locations[i])) {
          r.error(locs[i], fmt::format("unknown location '{}'; expected a furniture.yaml location",
                                       c.clutter_locations[i]));
        }
      }
      c.clutter_seat_area_probability = r.number_in(
          r.require(clutter, "seat-area-probability", "clutter"), 0, 1, "seat-area-probability");
    }
    YAML::Node obstacles = r.require(root, "floor-obstacles", "scene.yaml");
    if (r.expect_map(obstacles, "floor-obstacles")) {
      r.check_keys(obstacles, {"count", "types", "areas", "keep-clear-radius"}, "floor-obstacles");
      c.obstacle_count = count(r.require(obstacles, "count", "floor-obstacles"), "obstacle count");
      YAML::Node types = r.require(obstacles, "types", "floor-obstacles");
      c.obstacle_types = r.strings(types, "obstacle types");
      for (std::size_t i = 0; i < c.obstacle_types.size(); ++i) {
        pending_types.push_back({c.obstacle_types[i], types[i], "scene.yaml"});
      }
      YAML::Node areas = r.require(obstacles, "areas", "floor-obstacles");
      if (r.expect_sequence(areas, "areas")) {
        for (const auto& a : areas) {
          auto v = r.numbers(a, 4, "obstacle area [x0, y0, x1, y1]");
          if (v[0] >= v[2] || v[1] >= v[3])
            r.error(a, "obstacle area: expected x0 < x1 and y0 < y1");
          c.obstacle_areas.push_back({v[0], v[1], v[2], v[3]});
        }
      }
      c.keep_clear_radius = r.number_in(
          r.require(obstacles, "keep-clear-radius", "floor-obstacles"), 0, 5, "keep-clear-radius");
    }
    YAML::Node chairs = r.require(root, "chairs", "scene.yaml");
    if (r.expect_map(chairs, "chairs")) {
      r.check_keys(chairs, {"pull-out", "lateral", "yaw"}, "chairs");
      c.chair_pull_out = r.interval(r.require(chairs, "pull-out", "chairs"), "pull-out");
      c.chair_lateral = r.interval(r.require(chairs, "lateral", "chairs"), "lateral");
      c.chair_yaw = r.interval(r.require(chairs, "yaw", "chairs"), "yaw");
    }
    c.robot_start = r.vec3(r.require(root, "robot-start", "scene.yaml"), "robot-start");
    c.settle_time = r.number_in(r.require(root, "settle-time", "scene.yaml"), 0, 10, "settle-time");
  }

  void perception() {
    YamlReader r(file("perception.yaml"), &problems);
    YAML::Node root = open("perception.yaml", r);
    if (!root) return;
    r.check_keys(
        root,
        {"camera", "range", "aspect", "rays-per-box", "min-visible-fraction", "false-negative-rate",
         "position-noise", "height-noise", "yaw-noise", "dimension-noise"},
        "perception.yaml");
    PerceptionConfig& p = kb.perception_;
    p.camera = r.string(r.require(root, "camera", "perception.yaml"), "camera");
    p.range = r.interval(r.require(root, "range", "perception.yaml"), "range");
    p.aspect = r.number_in(r.require(root, "aspect", "perception.yaml"), 0.1, 10, "aspect");
    p.rays_per_box =
        r.integer(r.require(root, "rays-per-box", "perception.yaml"), 1, "rays-per-box");
    if (p.rays_per_box > 9) {
      r.error(root["rays-per-box"], "rays-per-box: expected 1..9 (centre and 8 corners)");
    }
    p.min_visible_fraction = r.number_in(r.require(root, "min-visible-fraction", "perception.yaml"),
                                         0, 1, "min-visible-fraction");
    p.false_negative_rate = r.number_in(r.require(root, "false-negative-rate", "perception.yaml"),
                                        0, 1, "false-negative-rate");
    p.position_noise =
        r.number_in(r.require(root, "position-noise", "perception.yaml"), 0, 1, "position-noise");
    p.height_noise =
        r.number_in(r.require(root, "height-noise", "perception.yaml"), 0, 1, "height-noise");
    p.yaw_noise = r.number_in(r.require(root, "yaw-noise", "perception.yaml"), 0, 3.2, "yaw-noise");
    p.dimension_noise =
        r.number_in(r.require(root, "dimension-noise", "perception.yaml"), 0, 1, "dimension-noise");
  }

  /// Object-type names mentioned in other files, checked once objects.yaml is loaded.
  struct PendingType {
    std::string name;
    YAML::Node node;
    const char* file;
  };
  std::vector<PendingType> pending_types;

  void cross_check() {
    for (const auto& p : pending_types) {
      if (!kb.types_.count(p.name)) {
        YamlReader r(file(p.file), &problems);
        r.error(p.node,
                fmt::format("unknown object type '{}'; expected a type of objects.yaml", p.name));
      }
    }
    YamlReader r(file("persons.yaml"), &problems);
    for (const auto& [name, person] : kb.persons_) {
      for (const auto& [day_type, meals] : person.meals) {
        for (const auto& [meal, pref] : meals) {
          for (const auto& dish : pref.dishes) {
            if (!kb.dishes_.count(dish)) {
              r.error(fmt::format("{} {} {}: unknown dish '{}'; expected a dish of meals.yaml",
                                  name, day_type, meal, dish));
            }
          }
        }
      }
    }
    YamlReader rr(file("residence.yaml"), &problems);
    for (const auto& t : kb.type_names_) {
      const auto& type = kb.types_.at(t);
      if (type.category == "obstacle") continue;
      if (!kb.residence_by_type_.count(t) && !kb.residence_by_category_.count(type.category)) {
        rr.error(
            fmt::format("object type {} (category {}) has no usual location; expected an "
                        "entry under types or categories",
                        t, type.category));
      }
    }
  }
};

KnowledgeBase KnowledgeBase::load(const std::filesystem::path& dir) {
  KnowledgeLoader loader;
  loader.dir = dir;
  loader.persons();
  loader.meals();
  loader.seat_places();
  loader.objects();
  loader.furniture();
  loader.residence();
  loader.household();
  loader.sampler();
  loader.scene();
  loader.perception();
  loader.cross_check();
  if (!loader.problems.empty()) throw KnowledgeError(std::move(loader.problems));
  return std::move(loader.kb);
}

}  // namespace autoexp::scenario
