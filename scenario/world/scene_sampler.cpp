// Sampling an episode's kitchen: object instances from the tasks and the availability factor,
// start places (usual with noise, sometimes unusual), distractors, clutter, floor obstacles,
// chairs; all without overlaps.
#include "scenario/world/scene_sampler.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenario/world/internal/mujoco_ptr.h"
#include "scenario/world/internal/rect2d.h"

namespace autoexp::scenario {
namespace {

using internal::Rect;

constexpr int kTriesPerLocation = 40;
constexpr int kLocationsPerObject = 10;
constexpr double kGap = 0.01;  // m between objects on a surface

/// Footprint of an object type in its own frame: centre offset and half extents.
struct Footprint {
  double cx = 0, cy = 0, hx = 0, hy = 0;
};

Footprint footprint(const ObjectType& t) {
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const auto& b : t.collision) {
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], b.pos[k] - b.size[k]);
      hi[k] = std::max(hi[k], b.pos[k] + b.size[k]);
    }
  }
  return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2};
}

/// The world rectangle of an object at (x, y, yaw).
Rect rect_at(const Footprint& f, double x, double y, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * f.cx - s * f.cy, y + s * f.cx + c * f.cy, yaw, f.hx, f.hy};
}

/// Everything placed so far, per support (location name or "floor").
struct Placed {
  std::map<std::string, std::vector<Rect>> by_support;

  bool free(const std::string& support, const Rect& r, double margin) const {
    auto it = by_support.find(support);
    if (it == by_support.end()) return true;
    return std::none_of(it->second.begin(), it->second.end(),
                        [&](const Rect& o) { return internal::overlap(o, r, margin); });
  }
};

struct Sampler {
  const KnowledgeBase& kb;
  const KitchenLayout& layout;
  Rng& rng;
  SceneSpec spec;
  Placed placed;
  std::map<std::string, int> next_index;
  int unplaced = 0;

  std::string next_name(const std::string& type) {
    return fmt::format("{}_{}", type, next_index[type]++);
  }

  /// Tries to put an object of `type` into `frame` (the whole footprint inside); `noise` > 0
  /// draws the position around the frame's centre with that spread, otherwise uniformly.
  /// `support` keys the overlap lists.
  bool place_in(const std::string& type, const KitchenLayout::Frame& frame,
                const std::string& support, double noise, ObjectInstance& out) {
    const ObjectType& t = kb.object_type(type);
    const Footprint f = footprint(t);
    const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
    // round things (square collision shapes) lie square to the frame, give or take a little;
    // everything else at any angle
    const bool round = t.shape == "cylinder" || t.shape == "round" || t.name == "plate";
    for (int attempt = 0; attempt < kTriesPerLocation; ++attempt) {
      const double yaw = round ? frame.yaw + M_PI / 2 * static_cast<double>(rng.uniform_int(0, 3)) +
                                     rng.uniform(-0.15, 0.15)
                               : rng.uniform(-M_PI, M_PI);
      // object rectangle relative to the frame centre, with its origin at (0, 0)
      const Rect local = rect_at(f, 0, 0, yaw - frame.yaw);
      const auto ext = internal::extents_in(local, 0.0);
      const double fx = frame.half[0] - ext[0], fy = frame.half[1] - ext[1];
      if (fx < 0 || fy < 0) continue;  // does not fit at this angle
      double u, v;
      if (noise > 0 && attempt < kTriesPerLocation / 2) {
        u = std::clamp(rng.normal(0, noise), -fx, fx) - local.x;
        v = std::clamp(rng.normal(0, noise), -fy, fy) - local.y;
      } else {
        u = rng.uniform(-fx, fx) - local.x;
        v = rng.uniform(-fy, fy) - local.y;
      }
      // keep the footprint (not the origin) inside the frame
      if (std::abs(u + local.x) > fx + 1e-9 || std::abs(v + local.y) > fy + 1e-9) continue;
      const double x = frame.pos[0] + c * u - s * v;
      const double y = frame.pos[1] + s * u + c * v;
      const Rect world = rect_at(f, x, y, yaw);
      if (!placed.free(support, world, kGap)) continue;
      placed.by_support[support].push_back(world);
      out.type = type;
      out.position = {x, y, frame.pos[2] + 0.0005};
      out.yaw = yaw;
      return true;
    }
    return false;
  }

  /// A location for an object: with the unusual probability one it fits in but the household
  /// does not keep it at, otherwise one of the household's places by its prior (the robot's
  /// knowledge base may expect it elsewhere: household.yaml).
  std::string choose_location(const std::string& type, bool& usual) {
    const std::vector<ResidenceEntry> usual_locations = kb.household_locations(type);
    auto kept_at = [&](const std::string& name) {
      return std::any_of(usual_locations.begin(), usual_locations.end(),
                         [&](const ResidenceEntry& e) { return e.location == name; });
    };
    std::vector<std::string> unusual;
    for (const auto& name : kb.locations()) {
      if (kb.fits(type, name) && !kept_at(name)) unusual.push_back(name);
    }
    usual = !rng.bernoulli(kb.scene_config().unusual_place_probability) || unusual.empty();
    if (!usual) {
      return unusual[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(unusual.size()) - 1))];
    }
    double total = 0;
    for (const auto& e : usual_locations) total += e.prior;
    double r = rng.uniform(0, total);
    for (const auto& e : usual_locations) {
      if (r < e.prior) return e.location;
      r -= e.prior;
    }
    return usual_locations.back().location;
  }

  /// Adds one object of `type` somewhere in the kitchen.
  void add_object(const std::string& type, const std::string& role) {
    ObjectInstance o;
    for (int tries = 0; tries < kLocationsPerObject; ++tries) {
      bool usual = true;
      const std::string location = choose_location(type, usual);
      const double noise = usual ? kb.scene_config().position_noise : 0.0;
      if (place_in(type, layout.region(location), location, noise, o)) {
        o.name = next_name(type);
        o.location = location;
        o.usual = usual;
        o.role = role;
        spec.objects.push_back(o);
        return;
      }
    }
    ++unplaced;
  }

  /// Clutter: on one of the clutter locations, or inside a seat area of the table.
  void add_clutter(const std::string& type, const Problem& problem) {
    const SceneConfig& c = kb.scene_config();
    const Table& table = kb.table(problem.table);
    ObjectInstance o;
    for (int tries = 0; tries < kLocationsPerObject; ++tries) {
      bool ok = false;
      std::string support;
      if (rng.bernoulli(c.clutter_seat_area_probability)) {
        const std::string& seat = table.seats[static_cast<std::size_t>(
            rng.uniform_int(0, static_cast<std::int64_t>(table.seats.size()) - 1))];
        KitchenLayout::Frame area = layout.seat(seat);
        const auto [ax, ay] = kb.seat_area();
        area.half = {(ax.second - ax.first) / 2, (ay.second - ay.first) / 2, 0};
        support = table.locations.front();
        ok = place_in(type, area, support, 0.0, o);
      } else {
        support = c.clutter_locations[static_cast<std::size_t>(
            rng.uniform_int(0, static_cast<std::int64_t>(c.clutter_locations.size()) - 1))];
        ok = place_in(type, layout.region(support), support, 0.0, o);
      }
      if (ok) {
        o.name = next_name(type);
        o.location = support;
        o.usual = kb.is_usual_location(type, support);
        o.role = "clutter";
        spec.objects.push_back(o);
        return;
      }
    }
    ++unplaced;
  }

  /// Floor obstacles in the free floor areas, clear of the robot's start and the chairs.
  void add_obstacle(const std::string& type) {
    const SceneConfig& c = kb.scene_config();
    const ObjectType& t = kb.object_type(type);
    const Footprint f = footprint(t);
    double total = 0;
    for (const auto& a : c.obstacle_areas) total += (a[2] - a[0]) * (a[3] - a[1]);
    for (int attempt = 0; attempt < kTriesPerLocation * kLocationsPerObject; ++attempt) {
      double r = rng.uniform(0, total);
      std::array<double, 4> area = c.obstacle_areas.back();
      for (const auto& a : c.obstacle_areas) {
        const double size = (a[2] - a[0]) * (a[3] - a[1]);
        if (r < size) {
          area = a;
          break;
        }
        r -= size;
      }
      const double yaw = rng.uniform(-M_PI, M_PI);
      const double x = rng.uniform(area[0], area[2]);
      const double y = rng.uniform(area[1], area[3]);
      const Rect rect = rect_at(f, x, y, yaw);
      const auto ext = internal::extents_in(rect, 0.0);
      if (rect.x - ext[0] < area[0] || rect.x + ext[0] > area[2] || rect.y - ext[1] < area[1] ||
          rect.y + ext[1] > area[3]) {
        continue;
      }
      const double dx = rect.x - spec.robot_start[0], dy = rect.y - spec.robot_start[1];
      if (std::sqrt(dx * dx + dy * dy) < c.keep_clear_radius + std::hypot(f.hx, f.hy)) continue;
      if (!placed.free("floor", rect, 0.05)) continue;
      placed.by_support["floor"].push_back(rect);
      ObjectInstance o;
      o.name = next_name(type);
      o.type = type;
      o.location = "floor";
      o.position = {x, y, 0.0005};
      o.yaw = yaw;
      o.usual = true;
      o.role = "obstacle";
      spec.objects.push_back(o);
      return;
    }
    ++unplaced;
  }

  /// Chairs pulled out, shifted and turned; their footprints block the floor for obstacles.
  void add_chairs() {
    const SceneConfig& c = kb.scene_config();
    for (const ChairPose& base : layout.chairs()) {
      ChairPose p = base;
      const double pull = rng.uniform(c.chair_pull_out.first, c.chair_pull_out.second);
      p.x += rng.uniform(c.chair_lateral.first, c.chair_lateral.second);
      p.y += pull;  // the chairs stand north of the meal table; pulled out = towards +y
      p.yaw += rng.uniform(c.chair_yaw.first, c.chair_yaw.second);
      spec.chairs.push_back(p);
      placed.by_support["floor"].push_back({p.x, p.y, p.yaw, 0.24, 0.24});
    }
  }
};

double number_in(const nlohmann::json& v, const char* key, double lo, double hi) {
  if (!v.is_number()) {
    throw ProblemError(fmt::format("variance.{}: expected a number, got {}", key, v.dump()));
  }
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi)) {
    throw ProblemError(
        fmt::format("variance.{}: {} is out of range; expected {} .. {}", key, x, lo, hi));
  }
  return x;
}

}  // namespace

SceneVariance SceneVariance::from_json(const nlohmann::json& variance) {
  if (!variance.is_object()) throw ProblemError("variance: expected a JSON object");
  SceneVariance v;
  if (variance.contains("object-availability-factor")) {
    v.availability_factor = number_in(variance.at("object-availability-factor"),
                                      "object-availability-factor", 0.0, 10.0);
  }
  if (variance.contains("floor-obstacles")) {
    const auto& n = variance.at("floor-obstacles");
    if (!n.is_number_integer()) {
      throw ProblemError("variance.floor-obstacles: expected an integer, got " + n.dump());
    }
    v.floor_obstacles = static_cast<int>(number_in(n, "floor-obstacles", 0, 10));
  }
  return v;
}

KitchenLayout::KitchenLayout(const KnowledgeBase& kb, const std::filesystem::path& models_dir) {
  const std::string xml = build_scene_xml(kb, SceneSpec{}, models_dir);
  internal::ModelPtr model = internal::load_model_from_string(xml, "empty kitchen");
  internal::DataPtr data(mj_makeData(model.get()));
  const mjModel* m = model.get();
  mjData* d = data.get();
  mj_forward(m, d);
  auto frame = [&](const std::string& site) {
    const int s = mj_name2id(m, mjOBJ_SITE, site.c_str());
    if (s < 0) throw std::runtime_error("kitchen.xml has no site " + site);
    Frame f;
    std::copy(d->site_xpos + 3 * s, d->site_xpos + 3 * s + 3, f.pos.begin());
    f.yaw = std::atan2(d->site_xmat[9 * s + 3], d->site_xmat[9 * s]);
    std::copy(m->site_size + 3 * s, m->site_size + 3 * s + 3, f.half.begin());
    return f;
  };
  for (const auto& name : kb.locations()) regions_[name] = frame(kb.location(name).site);
  for (const auto& table : kb.tables()) {
    for (const auto& seat : kb.table(table).seats) seats_[seat] = frame(seat);
  }
  for (int i = 0;; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, fmt::format("chair_{}", i).c_str());
    if (b < 0) break;
    chairs_.push_back(
        {d->xpos[3 * b], d->xpos[3 * b + 1], std::atan2(d->xmat[9 * b + 3], d->xmat[9 * b])});
  }
}

const KitchenLayout::Frame& KitchenLayout::region(const std::string& location) const {
  auto it = regions_.find(location);
  if (it == regions_.end()) throw std::out_of_range("no region for location '" + location + "'");
  return it->second;
}

const KitchenLayout::Frame& KitchenLayout::seat(const std::string& seat) const {
  auto it = seats_.find(seat);
  if (it == seats_.end()) throw std::out_of_range("no seat '" + seat + "'");
  return it->second;
}

SceneSpec sample_scene(const KnowledgeBase& kb, const KitchenLayout& layout, const Problem& problem,
                       const std::vector<Task>& tasks, const SceneVariance& variance, Rng& rng,
                       int* unplaced) {
  const SceneConfig& c = kb.scene_config();
  Sampler s{kb, layout, rng, {}, {}, {}, 0};
  s.spec.robot_start = c.robot_start;
  s.add_chairs();

  // needed objects and their extra instances: round(factor x needed)
  std::vector<std::string> needed_types;
  std::map<std::string, int> needed;
  for (const auto& t : tasks) {
    if (!needed.count(t.object.type)) needed_types.push_back(t.object.type);
    ++needed[t.object.type];
  }
  const double factor = variance.availability_factor.value_or(c.availability_factor);
  for (const auto& type : needed_types) {
    const int count = static_cast<int>(std::floor(factor * needed[type] + 0.5));
    for (int i = 0; i < count; ++i) s.add_object(type, i < needed[type] ? "needed" : "extra");
  }
  // distractors of types no task needs
  for (const auto& type : c.distractor_types) {
    if (!needed.count(type) && rng.bernoulli(c.distractor_probability)) {
      s.add_object(type, "distractor");
    }
  }
  // clutter on tables and counters
  if (!c.clutter_types.empty()) {
    const auto n = rng.uniform_int(c.clutter_count.first, c.clutter_count.second);
    for (std::int64_t i = 0; i < n; ++i) {
      s.add_clutter(c.clutter_types[static_cast<std::size_t>(
                        rng.uniform_int(0, static_cast<std::int64_t>(c.clutter_types.size()) - 1))],
                    problem);
    }
  }
  // floor obstacles
  if (!c.obstacle_types.empty()) {
    const std::int64_t n = variance.floor_obstacles
                               ? *variance.floor_obstacles
                               : rng.uniform_int(c.obstacle_count.first, c.obstacle_count.second);
    for (std::int64_t i = 0; i < n; ++i) {
      s.add_obstacle(c.obstacle_types[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(c.obstacle_types.size()) - 1))]);
    }
  }
  if (unplaced) *unplaced = s.unplaced;
  return s.spec;
}

EpisodeSetup sample_episode(const KnowledgeBase& kb, const KitchenLayout& layout,
                            const nlohmann::json& variance, std::uint64_t seed) {
  EpisodeSetup e;
  const nlohmann::json v = variance.is_null() ? nlohmann::json::object() : variance;
  Rng problem_rng(stream_seed(seed, "problem"));
  e.problem = problem_from_variance(kb, v, problem_rng);
  e.tasks = tasks_for(kb, e.problem);
  Rng scene_rng(stream_seed(seed, "scene"));
  e.scene = sample_scene(kb, layout, e.problem, e.tasks, SceneVariance::from_json(v), scene_rng,
                         &e.unplaced);
  return e;
}

Placement destination_pose(const KnowledgeBase& kb, const KitchenLayout& layout, const Task& task,
                           int anywhere_index) {
  const KitchenLayout::Frame& seat = layout.seat(task.destination.seat);
  double u = 0, v = 0;
  if (task.destination.anywhere) {
    // beyond the seat area, side by side
    u = kb.seat_area().first.second + 0.14;
    v = -0.2 + 0.2 * anywhere_index;
  } else {
    const auto [x, y] = kb.seat_region_box(task.destination.regions);
    u = 0.5 * (x.first + x.second);
    v = 0.5 * (y.first + y.second);
  }
  const double c = std::cos(seat.yaw), s = std::sin(seat.yaw);
  Placement p;
  p.position = {seat.pos[0] + c * u - s * v, seat.pos[1] + s * u + c * v, seat.pos[2] + 0.0005};
  p.yaw = seat.yaw;
  return p;
}

SceneSpec goal_scene(const KnowledgeBase& kb, const KitchenLayout& layout,
                     const std::vector<Task>& tasks) {
  SceneSpec spec;
  spec.robot_start = kb.scene_config().robot_start;
  std::map<std::string, int> index, anywhere;
  for (const auto& t : tasks) {
    const int k = t.destination.anywhere ? anywhere[t.destination.seat]++ : 0;
    const Placement p = destination_pose(kb, layout, t, k);
    ObjectInstance o;
    o.name = fmt::format("{}_{}", t.object.type, index[t.object.type]++);
    o.type = t.object.type;
    o.location = kb.table(t.destination.table).locations.front();
    o.position = p.position;
    o.yaw = p.yaw;
    o.usual = kb.is_usual_location(o.type, o.location);
    o.role = "needed";
    spec.objects.push_back(o);
  }
  return spec;
}

}  // namespace autoexp::scenario
