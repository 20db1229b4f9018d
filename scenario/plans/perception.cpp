// Perception: field of view, range, line of sight by mj_ray, false negatives and pose noise.
#include "scenario/plans/perception.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>

namespace autoexp::scenario::plans {

Perception::Perception(const World& world, std::uint64_t seed) : world_(&world), rng_(seed) {
  const std::string& camera = world.knowledge().perception_config().camera;
  camera_ = mj_name2id(world.model(), mjOBJ_CAMERA, camera.c_str());
  if (camera_ < 0) throw std::runtime_error("perception: the model has no camera '" + camera + "'");
}

std::vector<PerceivedObject> Perception::perceive() {
  ++queries_;
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  const PerceptionConfig& config = world_->knowledge().perception_config();
  const mjtNum* eye = d->cam_xpos + 3 * camera_;
  const mjtNum* frame = d->cam_xmat + 9 * camera_;  // columns: x right, y up, -z forward
  const double half_v = 0.5 * m->cam_fovy[camera_] * M_PI / 180.0;
  const double half_h = std::atan(std::tan(half_v) * config.aspect);
  // Rays see furniture (group 0) and objects (2, 3), never the robot itself (group 1).
  const mjtByte groups[6] = {1, 0, 1, 1, 0, 0};

  std::vector<PerceivedObject> seen;
  for (const auto& object : world_->objects()) {
    const int body = world_->object_body(object.name);
    int rays = 0, hits = 0;
    double nearest = 1e9;
    for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
      if (m->geom_type[g] != mjGEOM_BOX || m->geom_contype[g] == 0) continue;
      const mjtNum* c = d->geom_xpos + 3 * g;
      const mjtNum* r = d->geom_xmat + 9 * g;
      const mjtNum* s = m->geom_size + 3 * g;
      for (int k = 0; k < config.rays_per_box; ++k) {
        // centre, then the corners at 80% of the half extents
        double local[3] = {0, 0, 0};
        if (k > 0) {
          const int corner = (k - 1) % 8;
          for (int a = 0; a < 3; ++a) local[a] = ((corner >> a) & 1 ? 0.8 : -0.8) * s[a];
        }
        mjtNum point[3];
        mju_rotVecMat(point, local, r);
        mju_addTo3(point, c);
        mjtNum vec[3];
        mju_sub3(vec, point, eye);
        const double dist = mju_norm3(vec);
        // camera coordinates: right, up, forward
        const double right = vec[0] * frame[0] + vec[1] * frame[3] + vec[2] * frame[6];
        const double up = vec[0] * frame[1] + vec[1] * frame[4] + vec[2] * frame[7];
        const double forward = -(vec[0] * frame[2] + vec[1] * frame[5] + vec[2] * frame[8]);
        if (forward <= 0 || dist < config.range.first || dist > config.range.second) continue;
        if (std::abs(std::atan2(right, forward)) > half_h ||
            std::abs(std::atan2(up, forward)) > half_v) {
          continue;
        }
        ++rays;
        int geom = -1;
        const mjtNum x = mj_ray(m, d, eye, vec, groups, 1, -1, &geom);
        if (geom >= 0 && x >= 0 && m->geom_bodyid[geom] == body) {
          ++hits;
          nearest = std::min(nearest, dist);
        }
      }
    }
    if (rays == 0) continue;
    const int total = config.rays_per_box;
    const double fraction = static_cast<double>(hits) / std::max(total, rays);
    // Every visible candidate draws from the stream, so misses never shift later noise.
    const double miss = rng_.uniform01();
    const double nx = rng_.normal(0.0, config.position_noise);
    const double ny = rng_.normal(0.0, config.position_noise);
    const double nz = rng_.normal(0.0, config.position_noise);
    const double nyaw = rng_.normal(0.0, config.yaw_noise);
    if (fraction < config.min_visible_fraction || miss < config.false_negative_rate) continue;
    const Pose truth = world_->object_pose(object.name);
    PerceivedObject p;
    p.name = object.name;
    p.type = object.type;
    p.position = {truth.position[0] + nx, truth.position[1] + ny, truth.position[2] + nz};
    const auto& q = truth.quaternion;
    p.yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3])) + nyaw;
    p.visible_fraction = fraction;
    p.distance = nearest;
    seen.push_back(p);
  }
  return seen;
}

}  // namespace autoexp::scenario::plans
