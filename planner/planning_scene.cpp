// Planning copy of the world model, collision-object registry and collision checks.
#include "planner/planning_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/internal/partial_kinematics.h"

namespace autoexp::planner {
namespace {

// Collision bits in the planning copy: bit 0 the environment, bit 1 the robot's body (base,
// torso, head), bits 2-3 the arms' links, bits 4-5 what each arm holds. The environment
// never meets itself, the body never itself, an arm never its own links (its joint limits
// keep them apart), so such pairs never reach MuJoCo's narrow phase; a held object does meet
// the arm holding it (a plate held at its rim can swing into the forearm).
constexpr int kEnvBit = 1;
constexpr int kBodyBit = 2;
constexpr int arm_bit(int arm) { return 4 << arm; }
constexpr int held_bit(int arm) { return 16 << arm; }

}  // namespace

PlanningScene::PlanningScene(const mjModel* world, const RobotConfig& robot,
                             PlanningSceneConfig config)
    : model_(copy_model(world)),
      data_(make_data(model_.get())),
      robot_(model_.get(), robot),
      config_(config) {
  mjModel* m = model_.get();
  original_contype_.assign(m->geom_contype, m->geom_contype + m->ngeom);
  original_conaffinity_.assign(m->geom_conaffinity, m->geom_conaffinity + m->ngeom);
  ignored_.assign(static_cast<std::size_t>(m->nbody), 0);
  attached_arm_.assign(static_cast<std::size_t>(m->nbody), -1);
  allowed_self_.assign(static_cast<std::size_t>(m->nbody * m->nbody), 0);
  floor_plane_.assign(static_cast<std::size_t>(m->ngeom), 0);
  excluded_.assign(static_cast<std::size_t>(m->nbody * m->nbody), 0);
  for (int e = 0; e < m->nexclude; ++e) {
    // MuJoCo stores ((body1 + 1) << 16) + body2 + 1.
    const int b1 = (m->exclude_signature[e] >> 16) - 1;
    const int b2 = (m->exclude_signature[e] & 0xFFFF) - 1;
    excluded_[static_cast<std::size_t>(b1 * m->nbody + b2)] = 1;
    excluded_[static_cast<std::size_t>(b2 * m->nbody + b1)] = 1;
  }
  mj_kinematics(m, data_.get());
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_PLANE && data_->geom_xmat[9 * g + 8] > 0.9) floor_plane_[g] = 1;
  apply_masks();

  // Robot link pairs that touch in the reference configuration are neighbours by design
  // (overlapping joint housings): allow them, as MoveIt's default collision matrix does.
  mju_copy(data_->qpos, m->qpos0, m->nq);
  forward();
  mj_collision(m, data_.get());
  for (int i = 0; i < data_->ncon; ++i) {
    const int b1 = m->geom_bodyid[data_->contact[i].geom1];
    const int b2 = m->geom_bodyid[data_->contact[i].geom2];
    if (robot_.is_robot_body(b1) && robot_.is_robot_body(b2)) {
      allowed_self_[static_cast<std::size_t>(b1 * m->nbody + b2)] = 1;
      allowed_self_[static_cast<std::size_t>(b2 * m->nbody + b1)] = 1;
    }
  }
}

int PlanningScene::body_id(const std::string& name) const {
  return require_id(model_.get(), mjOBJ_BODY, name, "planning scene");
}

void PlanningScene::apply_masks() {
  mjModel* m = model_.get();
  pairs_dirty_ = true;
  int all_robot = kBodyBit;
  for (int a = 0; a < robot_.arm_count(); ++a) all_robot |= arm_bit(a) | held_bit(a);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const bool collidable = original_contype_[g] != 0 || original_conaffinity_[g] != 0;
    bool robot_like = robot_.is_robot_body(body) || attached_arm_[body] >= 0;
    // The floor (a plane facing up) never counts; walls modelled as planes do.
    const bool floor = m->geom_type[g] == mjGEOM_PLANE && floor_plane_[static_cast<std::size_t>(g)];
    bool enabled = collidable && !floor;
    for (const auto& [name, object] : objects_)
      if (object.body == body && object.state == ObjectState::kAbsent) enabled = false;
    if (!enabled) {
      m->geom_contype[g] = 0;
      m->geom_conaffinity[g] = 0;
      m->geom_margin[g] = 0;
    } else if (robot_like) {
      const int held_by = attached_arm_[body];
      const int arm = robot_.arm_of_body(body);
      const int bit = held_by >= 0 ? held_bit(held_by) : arm >= 0 ? arm_bit(arm) : kBodyBit;
      m->geom_contype[g] = bit;
      m->geom_conaffinity[g] = kEnvBit | (all_robot & ~bit);
      m->geom_margin[g] = config_.padding;
    } else {
      m->geom_contype[g] = kEnvBit;
      m->geom_conaffinity[g] = all_robot;
      m->geom_margin[g] = 0;
    }
  }
}

double PlanningScene::set_padding(double padding) {
  const double previous = config_.padding;
  config_.padding = padding;
  apply_masks();
  return previous;
}

PlanningScene::Managed& PlanningScene::managed(const std::string& name) {
  auto it = objects_.find(name);
  if (it == objects_.end())
    throw std::invalid_argument(fmt::format("planning scene: '{}' is not registered", name));
  return it->second;
}

const PlanningScene::Managed& PlanningScene::managed(const std::string& name) const {
  auto it = objects_.find(name);
  if (it == objects_.end())
    throw std::invalid_argument(fmt::format("planning scene: '{}' is not registered", name));
  return it->second;
}

void PlanningScene::sync(const mjData* world) {
  const mjModel* m = model_.get();
  mju_copy(data_->qpos, world->qpos, m->nq);
  for (const auto& [name, object] : objects_) {
    if (object.state == ObjectState::kPresent && object.pose_set && object.free_qpos >= 0)
      pose_to_mj(object.pose, data_->qpos + object.free_qpos, data_->qpos + object.free_qpos + 3);
  }
  forward();
}

void PlanningScene::register_object(const std::string& name) {
  const mjModel* m = model_.get();
  const int body = body_id(name);
  if (body == 0 || robot_.is_robot_body(body))
    throw std::invalid_argument(
        fmt::format("planning scene: '{}' is the world or part of the robot", name));
  Managed object;
  object.body = body;
  for (int j = m->body_jntadr[body]; j >= 0 && j < m->body_jntadr[body] + m->body_jntnum[body]; ++j)
    if (m->jnt_type[j] == mjJNT_FREE) object.free_qpos = m->jnt_qposadr[j];
  objects_[name] = object;
  apply_masks();
}

void PlanningScene::add_object(const std::string& name, const Pose& pose) {
  Managed& object = managed(name);
  if (object.free_qpos < 0)
    throw std::invalid_argument(
        fmt::format("planning scene: '{}' has no free joint and cannot be placed", name));
  if (object.state == ObjectState::kAttached) attached_arm_[object.body] = -1;
  object.state = ObjectState::kPresent;
  object.pose_set = true;
  object.pose = pose;
  pose_to_mj(pose, data_->qpos + object.free_qpos, data_->qpos + object.free_qpos + 3);
  apply_masks();
  forward();
}

void PlanningScene::add_object(const std::string& name) {
  Managed& object = managed(name);
  if (object.state == ObjectState::kAttached) attached_arm_[object.body] = -1;
  object.state = ObjectState::kPresent;
  if (object.free_qpos >= 0) {
    object.pose_set = true;
    object.pose = body_pose(data_.get(), object.body);
  }
  apply_masks();
}

void PlanningScene::remove_object(const std::string& name) {
  Managed& object = managed(name);
  if (object.state == ObjectState::kAttached) attached_arm_[object.body] = -1;
  object.state = ObjectState::kAbsent;
  apply_masks();
}

void PlanningScene::clear_objects() {
  for (auto& [name, object] : objects_) {
    if (object.state == ObjectState::kAttached) attached_arm_[object.body] = -1;
    object.state = ObjectState::kAbsent;
  }
  apply_masks();
}

void PlanningScene::attach_object(const std::string& name, int arm) {
  Managed& object = managed(name);
  forward();
  const Pose hand = body_pose(data_.get(), robot_.arm(arm).hand_body);
  const Pose world_object = body_pose(data_.get(), object.body);
  object.offset = hand.inverse() * world_object;
  object.state = ObjectState::kAttached;
  object.arm = arm;
  attached_arm_[object.body] = arm;
  apply_masks();
}

void PlanningScene::detach_object(const std::string& name) {
  Managed& object = managed(name);
  if (object.state != ObjectState::kAttached)
    throw std::invalid_argument(fmt::format("planning scene: '{}' is not attached", name));
  forward();
  object.pose = body_pose(data_.get(), object.body);
  object.pose_set = object.free_qpos >= 0;
  object.state = ObjectState::kPresent;
  attached_arm_[object.body] = -1;
  object.arm = -1;
  if (object.free_qpos >= 0)
    pose_to_mj(object.pose, data_->qpos + object.free_qpos, data_->qpos + object.free_qpos + 3);
  apply_masks();
}

ObjectState PlanningScene::object_state(const std::string& name) const {
  return managed(name).state;
}

std::optional<int> PlanningScene::attached_arm(const std::string& name) const {
  auto it = objects_.find(name);
  if (it == objects_.end() || it->second.state != ObjectState::kAttached) return std::nullopt;
  return it->second.arm;
}

Pose PlanningScene::attached_offset(const std::string& name) const {
  const Managed& object = managed(name);
  if (object.state != ObjectState::kAttached)
    throw std::invalid_argument(fmt::format("planning scene: '{}' is not attached", name));
  return object.offset;
}

PlanningScene::IgnoreScope::IgnoreScope(PlanningScene& scene, std::vector<int> bodies)
    : scene_(&scene), bodies_(std::move(bodies)) {
  for (int b : bodies_) ++scene_->ignored_[static_cast<std::size_t>(b)];
}

PlanningScene::IgnoreScope::~IgnoreScope() {
  if (scene_ == nullptr) return;
  for (int b : bodies_) --scene_->ignored_[static_cast<std::size_t>(b)];
}

PlanningScene::IgnoreScope::IgnoreScope(IgnoreScope&& other) noexcept
    : scene_(other.scene_), bodies_(std::move(other.bodies_)) {
  other.scene_ = nullptr;
}

PlanningScene::StateScope::StateScope(PlanningScene& scene)
    : scene_(scene), qpos_(scene.data()->qpos, scene.data()->qpos + scene.model()->nq) {}

PlanningScene::StateScope::~StateScope() {
  mju_copy(scene_.data()->qpos, qpos_.data(), scene_.model()->nq);
  scene_.forward();
}

PlanningScene::IgnoreScope PlanningScene::without_objects(const std::vector<std::string>& names) {
  std::vector<int> bodies;
  for (const auto& name : names) {
    const int body = body_id(name);
    if (robot_.is_robot_body(body))
      throw std::invalid_argument(
          fmt::format("planning scene: cannot ignore robot body '{}'", name));
    bodies.push_back(body);
  }
  return IgnoreScope(*this, std::move(bodies));
}

void PlanningScene::place_attached() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (const auto& [name, object] : objects_) {
    if (object.state != ObjectState::kAttached) continue;
    const Pose world_object = body_pose(d, robot_.arm(object.arm).hand_body) * object.offset;
    const int b = object.body;
    pose_to_mj(world_object, d->xpos + 3 * b, d->xquat + 4 * b);
    mju_quat2Mat(d->xmat + 9 * b, d->xquat + 4 * b);
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      const Pose world_geom =
          world_object * pose_from_mj(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
      mjtNum quat[4];
      pose_to_mj(world_geom, d->geom_xpos + 3 * g, quat);
      mju_quat2Mat(d->geom_xmat + 9 * g, quat);
    }
  }
}

void PlanningScene::forward() {
  mj_kinematics(model_.get(), data_.get());
  place_attached();
}

bool PlanningScene::counts(const mjContact& contact) const {
  const mjModel* m = model_.get();
  const int b1 = m->geom_bodyid[contact.geom1];
  const int b2 = m->geom_bodyid[contact.geom2];
  if (ignored_[b1] > 0 || ignored_[b2] > 0) return false;
  const bool robot1 = robot_.is_robot_body(b1);
  const bool robot2 = robot_.is_robot_body(b2);
  const int arm1 = attached_arm_[b1];
  const int arm2 = attached_arm_[b2];
  if (robot1 && robot2) {
    // Self-collision: links of one arm are kept apart by its joint limits; other robot
    // pairs count when they really penetrate (no padding) and do not touch by design.
    const int arm_a = robot_.arm_of_body(b1);
    if (arm_a >= 0 && arm_a == robot_.arm_of_body(b2)) return false;
    if (contact.dist >= -config_.self_tolerance) return false;
    return allowed_self_[static_cast<std::size_t>(b1 * m->nbody + b2)] == 0;
  }
  // An attached object may touch the hand holding it (and another object in that hand).
  auto in_hand = [&](int arm, int body) {
    if (attached_arm_[body] == arm) return true;
    for (int h : robot_.arm(arm).hand_bodies)
      if (h == body) return true;
    return false;
  };
  if (arm1 >= 0 && in_hand(arm1, b2)) return false;
  if (arm2 >= 0 && in_hand(arm2, b1)) return false;
  // Against the rest of the arm holding it, only real penetration counts: right after a grasp
  // the object may lie closer to the wrist than the padding.
  if ((arm1 >= 0 && robot_.arm_of_body(b2) == arm1) ||
      (arm2 >= 0 && robot_.arm_of_body(b1) == arm2))
    return contact.dist < 0.0;
  return robot1 || robot2 || arm1 >= 0 || arm2 >= 0;
}

PlanningScene::FocusScope::FocusScope(PlanningScene& scene, Focus focus, int arm)
    : scene_(scene), focus_(scene.focus_), arm_(scene.focus_arm_) {
  scene_.set_focus(focus, arm);
}

PlanningScene::FocusScope::~FocusScope() { scene_.set_focus(focus_, arm_); }

void PlanningScene::set_focus(Focus focus, int arm) {
  if (focus == focus_ && arm == focus_arm_) return;
  focus_ = focus;
  focus_arm_ = arm;
  pairs_dirty_ = true;
  focus_bodies_.clear();
  if (focus == Focus::kArm)
    focus_bodies_ = internal::subtree_bodies(
        model_.get(), model_->jnt_bodyid[robot_.arm(arm).joints.front().joint]);
}

// Candidate geom pairs for the focus: every pair that can change and that MuJoCo's own
// filters (masks, same body/weld, parent-child, <exclude>) would test; in arm focus the
// environment beyond the arm's reach is left out.
void PlanningScene::build_pairs() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  pairs_.clear();
  pairs_dirty_ = false;
  auto enabled = [&](int g) { return m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0; };
  auto moving = [&](int g) {
    const int b = m->geom_bodyid[g];
    if (focus_ == Focus::kRobot) return robot_.is_robot_body(b) || attached_arm_[b] >= 0;
    return attached_arm_[b] == focus_arm_ || robot_.arm_of_body(b) == focus_arm_;
  };
  // Reach of the focused arm: a sphere round its first joint that holds every link.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double reach = 1e9;
  if (focus_ == Focus::kArm) {
    const int j = robot_.arm(focus_arm_).joints.front().joint;
    centre = Eigen::Vector3d(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
    focus_centre_ = centre;
    reach = 0.3;                 // what a hand may hold
    for (int b : focus_bodies_)  // every link lies within the chain of body offsets
      reach += Eigen::Vector3d(m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2])
                   .norm();
    double largest = 0.0;
    for (int b : focus_bodies_)
      for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g)
        largest = std::max(largest, m->geom_rbound[g]);
    reach += largest + config_.padding;
  }
  // In arm focus the held object moves against the links of the arm holding it, too.
  auto holds = [&](int g1, int g2) {
    if (focus_ != Focus::kArm || attached_arm_[m->geom_bodyid[g1]] != focus_arm_) return false;
    const int b2 = m->geom_bodyid[g2];
    const auto& hand = robot_.arm(focus_arm_).hand_bodies;
    return robot_.arm_of_body(b2) == focus_arm_ &&
           std::find(hand.begin(), hand.end(), b2) == hand.end();
  };
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    if (!enabled(g1) || !moving(g1)) continue;
    for (int g2 = 0; g2 < m->ngeom; ++g2) {
      if (g1 == g2 || !enabled(g2) || (moving(g2) && !holds(g1, g2))) continue;
      const bool robot2 =
          robot_.is_robot_body(m->geom_bodyid[g2]) || attached_arm_[m->geom_bodyid[g2]] >= 0;
      if (focus_ == Focus::kRobot && robot2) continue;  // rigid robot: self pairs never change
      if (!((m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
            (m->geom_contype[g2] & m->geom_conaffinity[g1])))
        continue;
      const int b1 = m->geom_bodyid[g1];
      const int b2 = m->geom_bodyid[g2];
      const int w1 = m->body_weldid[b1];
      const int w2 = m->body_weldid[b2];
      if (w1 == w2) continue;
      const int wp1 = m->body_weldid[m->body_parentid[w1]];
      const int wp2 = m->body_weldid[m->body_parentid[w2]];
      if (!mjDISABLED(mjDSBL_FILTERPARENT) && w1 != 0 && w2 != 0 && (w1 == wp2 || w2 == wp1))
        continue;
      if (excluded_[static_cast<std::size_t>(b1 * m->nbody + b2)]) continue;
      if (focus_ == Focus::kArm && m->geom_type[g2] != mjGEOM_PLANE) {
        const Eigen::Vector3d p(d->geom_xpos[3 * g2], d->geom_xpos[3 * g2 + 1],
                                d->geom_xpos[3 * g2 + 2]);
        if ((p - centre).norm() - m->geom_rbound[g2] > reach) continue;
      }
      if (!mjCOLLISIONFUNC[std::min(m->geom_type[g1], m->geom_type[g2])]
                          [std::max(m->geom_type[g1], m->geom_type[g2])])
        continue;
      pairs_.emplace_back(g1, g2);
    }
  }
}

Collision PlanningScene::describe(const mjContact& c) const {
  const mjModel* m = model_.get();
  int b1 = m->geom_bodyid[c.geom1];
  int b2 = m->geom_bodyid[c.geom2];
  // The robot's side first (a robot link before the object it touched, held or not).
  if (!robot_.is_robot_body(b1) && attached_arm_[b1] < 0) std::swap(b1, b2);
  if (robot_.is_robot_body(b2) && !robot_.is_robot_body(b1)) std::swap(b1, b2);
  const char* n1 = mj_id2name(m, mjOBJ_BODY, b1);
  const char* n2 = mj_id2name(m, mjOBJ_BODY, b2);
  return Collision{n1 ? n1 : fmt::format("body{}", b1), n2 ? n2 : fmt::format("body{}", b2),
                   c.dist};
}

// The focused narrow phase: bounding-sphere (or plane-distance) test, then MuJoCo's own
// collision function for the pair.
bool PlanningScene::scan(std::vector<Collision>* out) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // Arm focus prunes by distance from the shoulder: rebuild if the shoulder moved (base or
  // torso changed between queries).
  bool rebuild = pairs_dirty_;
  if (focus_ == Focus::kArm && !rebuild) {
    const int j = robot_.arm(focus_arm_).joints.front().joint;
    rebuild = (Eigen::Vector3d(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]) -
               focus_centre_)
                  .norm() > 0.01;
  }
  if (rebuild) build_pairs();
  mjContact buffer[mjMAXCONPAIR];
  bool hit = false;
  for (const auto& [g1, g2] : pairs_) {
    const mjtNum margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
    const mjtNum* p1 = d->geom_xpos + 3 * g1;
    const mjtNum* p2 = d->geom_xpos + 3 * g2;
    if (m->geom_type[g2] == mjGEOM_PLANE) {
      const mjtNum* r = d->geom_xmat + 9 * g2;  // normal = third column
      const mjtNum distance =
          (p1[0] - p2[0]) * r[2] + (p1[1] - p2[1]) * r[5] + (p1[2] - p2[2]) * r[8];
      if (distance - m->geom_rbound[g1] > margin) continue;
    } else {
      const mjtNum dx = p1[0] - p2[0];
      const mjtNum dy = p1[1] - p2[1];
      const mjtNum dz = p1[2] - p2[2];
      const mjtNum limit = m->geom_rbound[g1] + m->geom_rbound[g2] + margin;
      if (dx * dx + dy * dy + dz * dz > limit * limit) continue;
    }
    int a = g1;
    int b = g2;
    if (m->geom_type[a] > m->geom_type[b]) std::swap(a, b);
    const int n = mjCOLLISIONFUNC[m->geom_type[a]][m->geom_type[b]](m, d, buffer, a, b, margin);
    for (int k = 0; k < n; ++k) {
      buffer[k].geom1 = a;
      buffer[k].geom2 = b;
      if (buffer[k].dist >= margin || !counts(buffer[k])) continue;
      if (out == nullptr) return true;
      out->push_back(describe(buffer[k]));
      hit = true;
    }
  }
  return hit;
}

bool PlanningScene::in_collision() {
  ++checks_;
  if (focus_ == Focus::kArm) {
    internal::subtree_kinematics(model_.get(), data_.get(), focus_bodies_);
    place_attached();
    return scan(nullptr);
  }
  forward();
  if (focus_ == Focus::kRobot) return scan(nullptr);
  mj_collision(model_.get(), data_.get());
  for (int i = 0; i < data_->ncon; ++i)
    if (counts(data_->contact[i])) return true;
  return false;
}

std::vector<Collision> PlanningScene::collisions() {
  std::vector<Collision> out;
  if (focus_ != Focus::kAll) {
    if (focus_ == Focus::kArm) {
      internal::subtree_kinematics(model_.get(), data_.get(), focus_bodies_);
      place_attached();
    } else {
      forward();
    }
    scan(&out);
    return out;
  }
  forward();
  mj_collision(model_.get(), data_.get());
  for (int i = 0; i < data_->ncon; ++i)
    if (counts(data_->contact[i])) out.push_back(describe(data_->contact[i]));
  return out;
}

}  // namespace autoexp::planner
