// Simulated perception: field of view, range, line of sight by mj_ray, closed containers,
// seeded noise and false negatives, RoboSherlock-like result designators.
#include "scenario/world/perception.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace autoexp::scenario {
namespace {

// rays may hit furniture (0), object visuals (2) and object collision shapes (3), not the robot
constexpr mjtByte kRayGroups[mjNGROUP] = {1, 0, 1, 1, 0, 0};

bool matches(const ObjectType& t, const PerceptionQuery& q) {
  if (!q.type.empty() && q.type != t.name && q.type != t.label) return false;
  if (!q.category.empty() && q.category != t.category) return false;
  if (!q.color.empty() && q.color != t.color_name) return false;
  if (!q.shape.empty() && q.shape != t.shape) return false;
  return true;
}

}  // namespace

Perception::Perception(const World& world, std::uint64_t seed)
    : world_(&world), rng_(stream_seed(seed, "perception")) {
  const std::string& camera = world.knowledge().perception_config().camera;
  camera_ = mj_name2id(world.model(), mjOBJ_CAMERA, camera.c_str());
  if (camera_ < 0) throw std::runtime_error("the scene has no camera named " + camera);
}

bool Perception::hidden_in_closed_container(const std::string& object) const {
  const KnowledgeBase& kb = world_->knowledge();
  const std::string location = world_->location_at(world_->object_pose(object).position);
  if (location.empty() || location == "floor") return false;
  const Container* c = kb.container_of(location);
  return c != nullptr && !world_->is_open(c->name);
}

double Perception::visible_fraction(const std::string& object) const {
  if (hidden_in_closed_container(object)) return 0.0;
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  const KnowledgeBase& kb = world_->knowledge();
  const PerceptionConfig& cfg = kb.perception_config();
  const int index = world_->object_index(object);
  if (index < 0) throw std::out_of_range("no object named '" + object + "' in the scene");
  const ObjectInstance& o = world_->objects()[static_cast<std::size_t>(index)];
  const ObjectType& t = kb.object_type(o.type);
  const int body = world_->object_body(object);
  const mjtNum* cam = d->cam_xpos + 3 * camera_;
  const mjtNum* cam_mat = d->cam_xmat + 9 * camera_;
  const double tan_v = std::tan(0.5 * m->cam_fovy[camera_] * M_PI / 180.0);
  const double tan_h = cfg.aspect * tan_v;
  // sample points: each collision box's centre and its corners pulled 20% inwards
  static const double kCorners[9][3] = {{0, 0, 0},   {1, 1, 1},   {1, 1, -1},
                                        {1, -1, 1},  {1, -1, -1}, {-1, 1, 1},
                                        {-1, 1, -1}, {-1, -1, 1}, {-1, -1, -1}};
  int total = 0, seen = 0;
  for (const Box& b : t.collision) {
    for (int k = 0; k < cfg.rays_per_box; ++k) {
      ++total;
      mjtNum local[3], world[3];
      for (int a = 0; a < 3; ++a) local[a] = b.pos[a] + 0.8 * kCorners[k][a] * b.size[a];
      mju_rotVecMat(world, local, d->xmat + 9 * body);
      mju_addTo3(world, d->xpos + 3 * body);
      mjtNum vec[3], in_camera[3];
      mju_sub3(vec, world, cam);
      const double distance = mju_norm3(vec);
      if (distance < cfg.range.first || distance > cfg.range.second) continue;
      // camera frame: x right, y up, looking along -z
      mju_rotVecMatT(in_camera, vec, cam_mat);
      if (in_camera[2] >= 0) continue;
      if (std::abs(in_camera[0] / -in_camera[2]) > tan_h ||
          std::abs(in_camera[1] / -in_camera[2]) > tan_v) {
        continue;
      }
      int geom = -1;
      const double hit = mj_ray(m, d, cam, vec, kRayGroups, 1, -1, &geom);
      if (hit < 0 || geom < 0) continue;
      const int hit_body = m->geom_bodyid[geom];
      if (hit_body == body || m->body_parentid[hit_body] == body) ++seen;
    }
  }
  return total ? static_cast<double>(seen) / total : 0.0;
}

std::vector<PerceivedObject> Perception::see(const PerceptionQuery& query,
                                             const PerceptionRegion& region) {
  const KnowledgeBase& kb = world_->knowledge();
  const PerceptionConfig& cfg = kb.perception_config();
  std::vector<PerceivedObject> out;
  const auto& objects = world_->objects();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectInstance& o = objects[i];
    const ObjectType& t = kb.object_type(o.type);
    if (!matches(t, query)) continue;
    const double fraction = visible_fraction(o.name);
    if (fraction < cfg.min_visible_fraction || fraction == 0.0) continue;
    if (rng_.bernoulli(cfg.false_negative_rate)) continue;
    // perturb what is reported
    const Pose truth = world_->object_pose(o.name);
    PerceivedObject p;
    p.pose = truth;
    for (int k = 0; k < 3; ++k) {
      p.pose.position[k] += rng_.normal(0.0, k < 2 ? cfg.position_noise : cfg.height_noise);
    }
    const double yaw = rng_.normal(0.0, cfg.yaw_noise);
    const mjtNum dq[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    mjtNum q[4];
    mju_mulQuat(q, dq, truth.quaternion.data());
    std::copy(q, q + 4, p.pose.quaternion.begin());
    for (int k = 0; k < 3; ++k) {
      p.dimensions[k] = t.dimensions[k] * (1.0 + rng_.normal(0.0, cfg.dimension_noise));
    }
    p.location = world_->location_at(p.pose.position);
    // where to look
    if (!region.location.empty() && p.location != region.location) continue;
    if (region.box) {
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        inside = inside && std::abs(p.pose.position[k] - region.box->pos[k]) <= region.box->size[k];
      }
      if (!inside) continue;
    }
    p.name = o.name;
    p.type = t.name;
    p.label = t.label;
    p.category = t.category;
    p.shape = t.shape;
    p.color_name = t.color_name;
    p.color_rgb = t.color_rgb;
    p.visible_fraction = fraction;
    p.cluster_id = static_cast<int>(out.size());
    p.object_id = static_cast<int>(i);
    p.timestamp = world_->time();
    out.push_back(p);
  }
  return out;
}

nlohmann::json to_json(const PerceivedObject& o) {
  return {{"name", o.name},
          {"type", o.type},
          {"label", o.label},
          {"category", o.category},
          {"shape", o.shape},
          {"color", {{"name", o.color_name}, {"rgb", o.color_rgb}}},
          {"pose", {{"position", o.pose.position}, {"quaternion", o.pose.quaternion}}},
          {"dimensions", o.dimensions},
          {"location", o.location},
          {"visible_fraction", o.visible_fraction},
          {"detection", {{"clusterid", o.cluster_id}, {"objectid", o.object_id}}},
          {"timestamp", o.timestamp}};
}

std::string to_designator(const PerceivedObject& o) {
  const auto& p = o.pose.position;
  const auto& q = o.pose.quaternion;
  return fmt::format(
      "(an object ((:type \"{}\") (:name \"{}\") (:pose ((:position {:.4f} {:.4f} {:.4f}) "
      "(:orientation {:.4f} {:.4f} {:.4f} {:.4f}))) (:colors ((:red {:.2f}) (:green {:.2f}) "
      "(:blue {:.2f}))) (:color \"{}\") (:shape :{}) (:dimensions ((:x {:.3f}) (:y {:.3f}) "
      "(:z {:.3f}))) (:at \"{}\") (:detection ((:clusterid {}) (:objectid {}))) "
      "(:timestamp {:.3f})))",
      o.label, o.name, p[0], p[1], p[2], q[0], q[1], q[2], q[3], o.color_rgb[0], o.color_rgb[1],
      o.color_rgb[2], o.color_name, o.shape, o.dimensions[0], o.dimensions[1], o.dimensions[2],
      o.location, o.cluster_id, o.object_id, o.timestamp);
}

}  // namespace autoexp::scenario
