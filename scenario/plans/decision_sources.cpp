// DecisionSources: the layered candidate sequences of the plans' decision points.
#include "scenario/plans/decision_sources.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "scenario/plans/learned_experience.h"
#include "scenario/plans/plan.h"

namespace autoexp::scenario::plans {

// --- the empty experience layer ---

std::vector<ResidenceCandidate> ExperienceModels::residence_locations(const std::string&,
                                                                      const Situation&) const {
  return {};
}
std::vector<BasePoseCandidate> ExperienceModels::base_poses(const std::string&, const std::string&,
                                                            const Situation&, Rng&, int) const {
  return {};
}
std::vector<GraspCandidate> ExperienceModels::rank_grasps(const std::string&,
                                                          const std::vector<GraspCandidate>&,
                                                          const Situation&) const {
  return {};
}
std::vector<PlacementCandidate> ExperienceModels::rank_placements(
    const std::string&, const std::vector<PlacementCandidate>&, const Situation&) const {
  return {};
}
std::optional<bool> ExperienceModels::skip_optional_step(const std::vector<std::string>&) const {
  return std::nullopt;
}

namespace {

class DirectoryModels : public ExperienceModels {
 public:
  explicit DirectoryModels(std::string version) : version_(std::move(version)) {}
  std::string version() const override { return version_; }

 private:
  std::string version_;
};

// Fisher-Yates with the seeded generator.
template <typename T>
void shuffle(std::vector<T>& items, Rng& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(i) - 1));
    std::swap(items[i - 1], items[j]);
  }
}

std::vector<std::string> strings_of(const nlohmann::json& value) {
  std::vector<std::string> out;
  if (value.is_string()) out.push_back(value.get<std::string>());
  if (value.is_array()) {
    for (const auto& v : value) {
      if (v.is_string()) out.push_back(v.get<std::string>());
    }
  }
  return out;
}

double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

std::unique_ptr<ExperienceModels> load_experience_models(const std::filesystem::path& dir) {
  if (dir.empty()) return std::make_unique<ExperienceModels>();
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error("models directory " + dir.string() + " does not exist");
  }
  // A model version written by `autoexp learn` (scenario/plans/learned_experience.h).
  return LearnedExperience::load(dir);
}

nlohmann::json handle_stand_pose(const Container& c, const Vec3& handle, const std::string& arm,
                                 double distance, double shoulder) {
  const double n = std::hypot(c.handle_approach[0], c.handle_approach[1]);
  const double ax = n > 1e-9 ? c.handle_approach[0] / n : 1.0;
  const double ay = n > 1e-9 ? c.handle_approach[1] / n : 0.0;
  const double yaw = std::atan2(ay, ax);
  if (c.kind == Container::Kind::kRevolute) {
    // 85 % of the way from the handle towards the hinge, across the approach direction (a
    // door hinged at its bottom has no such offset).
    const double hx = c.anchor[0] - handle[0], hy = c.anchor[1] - handle[1];
    const double across = 0.85 * (-ay * hx + ax * hy);
    return {{"x", handle[0] - distance * ax - across * ay},
            {"y", handle[1] - distance * ay + across * ax},
            {"yaw", yaw}};
  }
  // The robot's left is (-ay, ax); the handle sits on the arm's side of the base centre.
  const double side = arm == "left" ? shoulder : -shoulder;
  return {{"x", handle[0] - distance * ax + side * ay},
          {"y", handle[1] - distance * ay - side * ax},
          {"yaw", yaw}};
}

nlohmann::json look_in_pose(const Container& c, const Vec3& region, double distance, double aside) {
  const double n = std::hypot(c.handle_approach[0], c.handle_approach[1]);
  const double ax = n > 1e-9 ? c.handle_approach[0] / n : 1.0;
  const double ay = n > 1e-9 ? c.handle_approach[1] / n : 0.0;
  // The hinge-to-handle direction across the front (doors hinged at the bottom have none).
  const double hx = c.handle_position[0] - c.anchor[0], hy = c.handle_position[1] - c.anchor[1];
  const double across = -ay * hx + ax * hy;
  const double side = std::abs(across) > 1e-6 ? (across > 0 ? aside : -aside) : 0.0;
  return {{"x", region[0] - distance * ax - side * ay},
          {"y", region[1] - distance * ay + side * ax}};
}

std::string handle_side_arm(const Container& c) {
  if (c.kind != Container::Kind::kRevolute) return {};
  const double n = std::hypot(c.handle_approach[0], c.handle_approach[1]);
  if (n < 1e-9) return {};
  const double ax = c.handle_approach[0] / n, ay = c.handle_approach[1] / n;
  // Component of hinge → handle along the robot's left (-ay, ax).
  const double left =
      -ay * (c.handle_position[0] - c.anchor[0]) + ax * (c.handle_position[1] - c.anchor[1]);
  if (std::abs(left) < 0.05) return {};
  return left > 0 ? "left" : "right";
}

DecisionSources::DecisionSources(const KnowledgeBase& kb, const ExperienceModels& experience,
                                 Rng& rng, HeuristicConfig config)
    : kb_(&kb), experience_(&experience), rng_(&rng), config_(config) {}

std::vector<std::string> DecisionSources::valid_arms(const std::vector<std::string>& robot_arms) {
  const nlohmann::json* constraint = context_constraint("valid-arms");
  if (!constraint) return robot_arms;
  const std::vector<std::string> allowed = strings_of(*constraint);
  std::vector<std::string> out;
  for (const auto& a : robot_arms) {
    if (std::find(allowed.begin(), allowed.end(), a) != allowed.end()) out.push_back(a);
  }
  return out;
}

Lazy<ResidenceCandidate> DecisionSources::residence_locations(const Designator& object,
                                                              const Situation& situation) {
  const std::string type = object.text("type");
  std::vector<ResidenceCandidate> all;
  std::set<std::string> seen;
  auto add = [&](const std::string& location, double prior, const char* source) {
    if (!kb_->has_location(location) || !seen.insert(location).second) return;
    all.push_back({location, prior, source});
  };
  for (const auto& l : strings_of(object.properties().value("at", nlohmann::json()))) {
    add(l, 1.0, kFromTask);
  }
  // The context may restrict the search to some places ("only look in the kitchen").
  if (const nlohmann::json* c = context_constraint("search-locations")) {
    for (const auto& l : strings_of(*c)) add(l, 1.0, kFromContext);
    return Lazy<ResidenceCandidate>::from(std::move(all));
  }
  for (const auto& r : experience_->residence_locations(type, situation)) {
    add(r.location, r.prior, kFromExperience);
  }
  if (kb_->has_object_type(type)) {
    for (const auto& r : kb_->usual_locations(type)) add(r.location, r.prior, kFromKnowledge);
    for (const auto& r : kb_->possible_residence_locations(type)) {
      add(r.location, r.prior, kFromHeuristic);
    }
  }
  return Lazy<ResidenceCandidate>::from(std::move(all));
}

BasePoseCandidate DecisionSources::at_relative(double x, double y, double distance, double angle,
                                               double yaw_offset, const std::string& source) const {
  BasePoseCandidate c;
  c.distance = distance;
  c.angle = wrap(angle);
  c.yaw_offset = yaw_offset;
  c.x = x + distance * std::cos(angle);
  c.y = y + distance * std::sin(angle);
  c.yaw = wrap(angle + M_PI + yaw_offset);  // facing the point, then the offset
  c.source = source;
  return c;
}

namespace {

constexpr double kBaseStepBack = 0.04;  ///< steps of a learned base pose backing off (m)

// Whether `c` is within a few centimetres and degrees of one of `poses`: trying it after
// them would repeat a try.
bool near_any(const BasePoseCandidate& c, const std::vector<BasePoseCandidate>& poses) {
  return std::any_of(poses.begin(), poses.end(), [&c](const BasePoseCandidate& p) {
    return std::hypot(p.x - c.x, p.y - c.y) < 0.04 && std::abs(wrap(p.yaw - c.yaw)) < 0.1;
  });
}

}  // namespace

Lazy<BasePoseCandidate> DecisionSources::base_poses(const Designator& target, double x, double y,
                                                    const std::string& purpose,
                                                    const Situation& situation) {
  std::vector<BasePoseCandidate> fixed;
  auto from_pose = [&](const nlohmann::json& p, const char* source) {
    if (!p.is_object() || !p.contains("x") || !p.contains("y")) return;
    const double bx = p.at("x").get<double>(), by = p.at("y").get<double>();
    const double facing = std::atan2(y - by, x - bx);
    const double yaw = p.value("yaw", facing);
    BasePoseCandidate c = at_relative(x, y, std::hypot(bx - x, by - y), std::atan2(by - y, bx - x),
                                      wrap(yaw - facing), source);
    fixed.push_back(c);
  };
  from_pose(target.properties().value("base-pose", nlohmann::json()), kFromTask);
  if (const nlohmann::json* c = context_constraint("base-pose")) from_pose(*c, kFromContext);
  const std::string type = target.text("type");
  // Where the object is picks the costmap learned at that location (standing in front of a
  // counter differs from standing beside an open drawer).
  Situation at = situation;
  if (target.has("location") && !(at.is_object() && at.contains("location"))) {
    at["location"] = target.text("location");
  }
  // A learned pose is relative to the object: where this one lies farther back than those
  // it was learned from (the back of a fridge shelf), it may put the base into the furniture.
  // Such a pose steps back along its learned direction, within reach, until it is free (after
  // the learned poses that are free as they are; one of each place).
  std::vector<BasePoseCandidate> stepped_back;
  const double farthest = purpose == "look" ? config_.look_max : config_.reach_max;
  for (const auto& e : experience_->base_poses(type, purpose, at, *rng_, config_.base_samples)) {
    const BasePoseCandidate c =
        at_relative(x, y, e.distance, e.angle, e.yaw_offset, kFromExperience);
    if (!base_check_ || base_check_(c)) {
      fixed.push_back(c);
      continue;
    }
    for (double d = e.distance + kBaseStepBack; d <= farthest + 1e-9; d += kBaseStepBack) {
      const BasePoseCandidate back = at_relative(x, y, d, e.angle, e.yaw_offset, kFromExperience);
      if (!base_check_(back)) continue;
      if (!near_any(back, fixed) && !near_any(back, stepped_back)) stepped_back.push_back(back);
      break;
    }
  }
  fixed.insert(fixed.end(), stepped_back.begin(), stepped_back.end());
  from_pose(target.properties().value("knowledge-base-pose", nlohmann::json()), kFromKnowledge);
  // The heuristic: a Gaussian around the point, rejected outside the reach ring.
  const bool look = purpose == "look";
  const double sigma = look ? config_.look_sigma : config_.base_sigma;
  const double lo = look ? config_.look_min : config_.reach_min;
  const double hi = look ? config_.look_max : config_.reach_max;
  const double centre = look ? config_.look_distance : 0.0;
  Rng* rng = rng_;
  auto tries = std::make_shared<int>(0);
  const auto free_space = free_space_;
  const auto base_check = base_check_;
  Lazy<BasePoseCandidate> heuristic([this, rng, x, y, sigma, lo, hi, centre, tries, free_space,
                                     base_check]() -> std::optional<BasePoseCandidate> {
    // A ring-shaped Gaussian for looking (mean distance `centre`), a plain one otherwise.
    while (*tries < 1000) {
      ++*tries;
      double dx = 0, dy = 0;
      if (centre > 0) {
        const double angle = rng->uniform(-M_PI, M_PI);
        const double r = rng->normal(centre, sigma);
        dx = r * std::cos(angle);
        dy = r * std::sin(angle);
      } else {
        dx = rng->normal(0.0, sigma);
        dy = rng->normal(0.0, sigma);
      }
      const double d = std::hypot(dx, dy);
      if (d < lo || d > hi) continue;
      if (free_space && !free_space(x + dx, y + dy)) continue;
      BasePoseCandidate c = at_relative(x, y, d, std::atan2(dy, dx), 0.0, kFromHeuristic);
      if (base_check && !base_check(c)) continue;
      return c;
    }
    return std::nullopt;
  });
  return Lazy<BasePoseCandidate>::from(std::move(fixed)).then(heuristic.take(config_.base_samples));
}

Lazy<GraspCandidate> DecisionSources::grasps(const Designator& action,
                                             const std::string& object_type,
                                             const std::vector<std::string>& robot_arms,
                                             const Situation& situation) {
  const std::vector<std::string> arms = valid_arms(robot_arms);
  std::vector<std::string> grasp_names;
  if (kb_->has_object_type(object_type)) {
    for (const auto& g : kb_->grasps(object_type)) grasp_names.push_back(g.name);
  }
  // The task description narrows arm and grasp.
  const std::vector<std::string> task_arms =
      strings_of(action.properties().value("arm", nlohmann::json()));
  const std::vector<std::string> task_grasps =
      strings_of(action.properties().value("grasp", nlohmann::json()));
  std::vector<GraspCandidate> valid;
  for (const auto& g : grasp_names) {
    for (const auto& a : arms) {
      const bool arm_ok =
          task_arms.empty() || std::find(task_arms.begin(), task_arms.end(), a) != task_arms.end();
      const bool grasp_ok = task_grasps.empty() || std::find(task_grasps.begin(), task_grasps.end(),
                                                             g) != task_grasps.end();
      if (arm_ok && grasp_ok) {
        valid.push_back(
            {a, g, task_arms.empty() && task_grasps.empty() ? kFromKnowledge : kFromTask});
      }
    }
  }
  // The heuristic: random among the syntactically valid options (batch 0's order). The
  // experience reorders them where its predictions tell them apart.
  shuffle(valid, *rng_);
  std::vector<GraspCandidate> ranked = experience_->rank_grasps(object_type, valid, situation);
  if (!ranked.empty()) {
    for (auto& r : ranked) r.source = kFromExperience;
    return Lazy<GraspCandidate>::from(std::move(ranked));
  }
  return Lazy<GraspCandidate>::from(std::move(valid));
}

namespace {

// The points of a grid with spacing `step` over the box x_range x y_range, coarse to fine
// (those of the 8-step lattice first, then of the 4-, 2- and 1-step ones), each lattice's
// nearest the box's centre first: successive points lie apart where there is room, so that a
// spot that failed is not followed by its neighbour.
std::vector<PlacementCandidate> grid_over(const Interval& x_range, const Interval& y_range,
                                          double step) {
  struct Point {
    int coarseness;
    double centre_distance;
    PlacementCandidate candidate;
  };
  std::vector<Point> points;
  const double cx = 0.5 * (x_range.first + x_range.second);
  const double cy = 0.5 * (y_range.first + y_range.second);
  const int nx = static_cast<int>(std::floor((x_range.second - x_range.first) / step + 1e-9));
  const int ny = static_cast<int>(std::floor((y_range.second - y_range.first) / step + 1e-9));
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      int coarseness = 8;
      while (i % coarseness != 0 || j % coarseness != 0) coarseness /= 2;
      const double x = x_range.first + i * step, y = y_range.first + j * step;
      points.push_back({coarseness, std::hypot(x - cx, y - cy), {x, y, 0.0, kFromHeuristic}});
    }
  }
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    if (a.coarseness != b.coarseness) return a.coarseness > b.coarseness;
    return a.centre_distance < b.centre_distance;
  });
  std::vector<PlacementCandidate> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.candidate);
  return out;
}

}  // namespace

Lazy<PlacementCandidate> DecisionSources::placements(const Designator& destination,
                                                     const std::string& object_type,
                                                     const Interval& x_range,
                                                     const Interval& y_range,
                                                     const Situation& situation) {
  std::vector<PlacementCandidate> fixed;
  const nlohmann::json p = destination.properties().value("placement", nlohmann::json());
  if (p.is_object() && p.contains("x") && p.contains("y")) {
    fixed.push_back(
        {p.at("x").get<double>(), p.at("y").get<double>(), p.value("yaw", 0.0), kFromTask});
  }
  // The yaw in the seat frame the object is put down with (as held), what the model is asked
  // about with each spot.
  const double yaw = destination.properties().value("held-yaw", 0.0);
  std::vector<PlacementCandidate> drawn;
  for (int i = 0; i < config_.placement_samples; ++i) {
    drawn.push_back({rng_->uniform(x_range.first, x_range.second),
                     rng_->uniform(y_range.first, y_range.second), yaw, kFromHeuristic});
  }
  std::vector<PlacementCandidate> ranked =
      experience_->rank_placements(object_type, drawn, situation);
  for (auto& r : ranked) r.source = kFromExperience;
  if (!ranked.empty()) drawn = std::move(ranked);
  // When none of the draws will do (a region mostly covered by clutter and what was placed
  // before), every point of a grid over the region, nearest its centre first: the room the
  // draws missed. Built only when asked for.
  const double step = config_.placement_grid_step;
  auto grid = std::make_shared<std::vector<PlacementCandidate>>();
  auto next = std::make_shared<std::size_t>(0);
  Lazy<PlacementCandidate> grid_points([=]() -> std::optional<PlacementCandidate> {
    if (*next == 0 && grid->empty()) *grid = grid_over(x_range, y_range, step);
    if (*next >= grid->size()) return std::nullopt;
    return (*grid)[(*next)++];
  });
  return Lazy<PlacementCandidate>::from(std::move(fixed))
      .then(Lazy<PlacementCandidate>::from(std::move(drawn)))
      .then(grid_points);
}

bool DecisionSources::leave_out_step(const std::string& task_type,
                                     const std::string& required) const {
  if (const nlohmann::json* c = context_constraint(required)) {
    if (c->is_boolean() && c->get<bool>()) return false;
  }
  std::vector<std::string> chain = PlanRuntime::current().task_stack();
  chain.push_back(task_type);
  return experience_->skip_optional_step(chain).value_or(false);
}

}  // namespace autoexp::scenario::plans
