// Planning copy of the world model, collision-object registry and collision checks.
#include "planner/planning_scene.h"

#include <fmt/format.h>

#include <stdexcept>

namespace autoexp::planner {
namespace {

// Collision bits in the planning copy: robot (and attached) geoms collide with the
// environment and with each other, the environment never with itself.
constexpr int kRobotContype = 1 | 4;
constexpr int kRobotConaffinity = 2 | 4;
constexpr int kEnvContype = 2;
constexpr int kEnvConaffinity = 1;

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
      m->geom_contype[g] = kRobotContype;
      m->geom_conaffinity[g] = kRobotConaffinity;
      m->geom_margin[g] = config_.padding;
    } else {
      m->geom_contype[g] = kEnvContype;
      m->geom_conaffinity[g] = kEnvConaffinity;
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
    if (contact.dist >= 0.0) return false;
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
  return robot1 || robot2 || arm1 >= 0 || arm2 >= 0;
}

bool PlanningScene::in_collision() {
  ++checks_;
  forward();
  mj_collision(model_.get(), data_.get());
  for (int i = 0; i < data_->ncon; ++i)
    if (counts(data_->contact[i])) return true;
  return false;
}

std::vector<Collision> PlanningScene::collisions() {
  forward();
  mj_collision(model_.get(), data_.get());
  std::vector<Collision> out;
  const mjModel* m = model_.get();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (!counts(c)) continue;
    int b1 = m->geom_bodyid[c.geom1];
    int b2 = m->geom_bodyid[c.geom2];
    if (!robot_.is_robot_body(b1) && attached_arm_[b1] < 0) std::swap(b1, b2);
    const char* n1 = mj_id2name(m, mjOBJ_BODY, b1);
    const char* n2 = mj_id2name(m, mjOBJ_BODY, b2);
    out.push_back(Collision{n1 ? n1 : fmt::format("body{}", b1),
                            n2 ? n2 : fmt::format("body{}", b2), c.dist});
  }
  return out;
}

}  // namespace autoexp::planner
