// The World: scene loading, initial state, stepping with gravity compensation and sleeping
// objects, grasp welds, containers and frames.
#include "scenario/world/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoexp::scenario {
namespace {

constexpr const char* kArmJoints[7] = {"shoulder_pan", "shoulder_lift", "upper_arm_roll",
                                       "elbow_flex",   "forearm_roll",  "wrist_flex",
                                       "wrist_roll"};
// Sleeping: an object at rest this long (steps) with nothing near falls asleep; anything of
// the robot, a moving object or a moving drawer/door within the margin wakes it.
constexpr int kStillStepsToSleep = 100;
constexpr double kSleepLinearSpeed = 0.005;  // m/s
constexpr double kSleepAngularSpeed = 0.05;  // rad/s
constexpr double kActiveSpeed = 0.01;        // m/s: an awake object this fast wakes others
constexpr double kWakeMargin = 0.08;         // m between bounding spheres
constexpr double kJointMovingSpeed = 1e-3;   // m/s or rad/s of a container joint

double dist3(const mjtNum* a, const mjtNum* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

const char* arm_name(Arm arm) { return arm == Arm::kLeft ? "left" : "right"; }
const char* arm_prefix(Arm arm) { return arm == Arm::kLeft ? "l" : "r"; }

ArmJoints park_pose(Arm arm) {
  const double s = arm == Arm::kLeft ? 1.0 : -1.0;
  return {0.0, 1.25, 0.0, -2.25, 0.0, -1.4, 0.0 * s};
}

World::World(const KnowledgeBase& kb, SceneSpec spec, Options options)
    : kb_(&kb), spec_(std::move(spec)), options_(std::move(options)) {
  const std::string xml = build_scene_xml(kb, spec_, options_.models_dir);
  model_ = internal::load_model_from_string(xml, "scene");
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw std::runtime_error("MuJoCo cannot allocate the scene's mjData");
  const mjModel* m = model_.get();

  // object registry
  for (const auto& o : spec_.objects) {
    ObjectState s;
    s.body = mj_name2id(m, mjOBJ_BODY, o.name.c_str());
    const int joint = mj_name2id(m, mjOBJ_JOINT, (o.name + "_joint").c_str());
    if (s.body < 0 || joint < 0) throw std::runtime_error("scene lacks object body " + o.name);
    s.qpos = m->jnt_qposadr[joint];
    s.dof = m->jnt_dofadr[joint];
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == s.body && m->geom_contype[g] != 0) {
        s.geoms.push_back(g);
        s.contype.push_back(m->geom_contype[g]);
        s.conaffinity.push_back(m->geom_conaffinity[g]);
      }
    }
    // bounding sphere of the collision geoms in the body frame
    Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    for (int g : s.geoms) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], m->geom_pos[3 * g + k]);
        hi[k] = std::max(hi[k], m->geom_pos[3 * g + k]);
      }
    }
    for (int k = 0; k < 3; ++k) s.centre[k] = 0.5 * (lo[k] + hi[k]);
    for (int g : s.geoms) {
      s.radius =
          std::max(s.radius, dist3(m->geom_pos + 3 * g, s.centre.data()) + m->geom_rbound[g]);
    }
    state_.push_back(s);
  }
  // robot: every joint below base_link except the base's own three
  const int base = mj_name2id(m, mjOBJ_BODY, "base_link");
  if (base < 0) throw std::runtime_error("scene lacks the robot (body base_link)");
  for (int j = 0; j < m->njnt; ++j) {
    int b = m->jnt_bodyid[j];
    bool in_robot = false;
    while (b > 0) {
      if (b == base) in_robot = true;
      b = m->body_parentid[b];
    }
    if (in_robot && m->jnt_bodyid[j] != base) robot_dofs_.push_back(m->jnt_dofadr[j]);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] == 1 && m->geom_contype[g] != 0) robot_geoms_.push_back(g);
  }
  for (const auto& name : kb.containers()) {
    const Container& c = kb.container(name);
    const int j = joint_id(c.joint);
    articulated_joints_.push_back(j);
    if (c.self_closing_degree > 0 && c.self_closing_torque > 0) {
      self_closing_.push_back({m->jnt_qposadr[j], m->jnt_dofadr[j],
                               c.joint_value(c.self_closing_degree), c.self_closing_torque});
    }
  }
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const std::string eq = std::string(arm_prefix(arm)) + "_grasp";
    grasp_eq_[static_cast<int>(arm)] = mj_name2id(m, mjOBJ_EQUALITY, eq.c_str());
    if (grasp_eq_[static_cast<int>(arm)] < 0) throw std::runtime_error("scene lacks " + eq);
  }

  set_initial_state();
  check_interpenetration();
  const double settle =
      options_.settle_time >= 0 ? options_.settle_time : kb.scene_config().settle_time;
  step(static_cast<int>(std::lround(settle / m->opt.timestep)));
}

void World::set_initial_state() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  set_base(spec_.robot_start);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) set_arm(arm, park_pose(arm));
  const int tilt = joint_id("head_tilt_joint");
  d->qpos[m->jnt_qposadr[tilt]] = 0.3;
  const int tilt_actuator = mj_name2id(m, mjOBJ_ACTUATOR, "head_tilt_joint");
  if (tilt_actuator >= 0) d->ctrl[tilt_actuator] = 0.3;
  mj_forward(m, d);
}

void World::check_interpenetration() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::string problems;
  std::vector<std::pair<int, int>> reported;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const std::pair<int, int> pair{c.geom1, c.geom2};
    if (c.dist < -0.001 && std::find(reported.begin(), reported.end(), pair) == reported.end()) {
      reported.push_back(pair);
      auto name = [&](int g) {
        const char* n = mj_id2name(m, mjOBJ_GEOM, g);
        return n ? std::string(n) : fmt::format("geom {}", g);
      };
      problems += fmt::format("\n  {} and {} overlap by {:.1f} mm", name(c.geom1), name(c.geom2),
                              -1000 * c.dist);
    }
  }
  if (!problems.empty()) throw std::runtime_error("the scene starts interpenetrating:" + problems);
}

void World::step(int steps) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // someone stepped (or reset) the simulation without us: frozen states are stale
  if (d->time != last_step_time_) wake_all();
  for (int s = 0; s < steps; ++s) {
    if (options_.gravity_compensation) {
      for (int dof : robot_dofs_) d->qfrc_applied[dof] = d->qfrc_bias[dof];
    }
    // Closed at the joint's lower limit: the cam pulls towards it over the last part of the
    // swing, and not at all beyond.
    for (const auto& h : self_closing_)
      d->qfrc_applied[h.dof] = d->qpos[h.qpos] < h.below ? -h.torque : 0.0;
    if (options_.sleep) {
      update_sleep();
      for (const auto& o : state_) {
        if (!o.asleep) continue;
        for (int g : o.geoms) {
          m->geom_contype[g] = 0;
          m->geom_conaffinity[g] = 0;
        }
      }
    }
    mj_step(m, d);
    if (options_.sleep) {
      for (auto& o : state_) {
        if (!o.asleep) continue;
        for (std::size_t k = 0; k < o.geoms.size(); ++k) {
          m->geom_contype[o.geoms[k]] = o.contype[k];
          m->geom_conaffinity[o.geoms[k]] = o.conaffinity[k];
        }
        std::copy(o.frozen_qpos.begin(), o.frozen_qpos.end(), d->qpos + o.qpos);
        std::fill(d->qvel + o.dof, d->qvel + o.dof + 6, 0.0);
      }
    }
  }
  last_step_time_ = d->time;
}

void World::update_robot_sphere() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  robot_centre_ = {0, 0, 0};
  for (int g : robot_geoms_) {
    for (int k = 0; k < 3; ++k) robot_centre_[k] += d->geom_xpos[3 * g + k] / robot_geoms_.size();
  }
  robot_radius_ = 0;
  for (int g : robot_geoms_) {
    robot_radius_ = std::max(robot_radius_,
                             dist3(d->geom_xpos + 3 * g, robot_centre_.data()) + m->geom_rbound[g]);
  }
}

bool World::near_active_geometry(const ObjectState& o, double margin) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  auto near = [&](int g, int h) {
    return dist3(d->geom_xpos + 3 * g, d->geom_xpos + 3 * h) <
           m->geom_rbound[g] + m->geom_rbound[h] + margin;
  };
  // the object's bounding sphere in the world
  mjtNum centre[3];
  mju_rotVecMat(centre, o.centre.data(), d->xmat + 9 * o.body);
  mju_addTo3(centre, d->xpos + 3 * o.body);
  if (dist3(centre, robot_centre_.data()) < robot_radius_ + o.radius + margin) {
    for (int h : o.geoms) {
      for (int g : robot_geoms_) {
        if (near(g, h)) return true;
      }
    }
  }
  // awake objects that move (falling, pushed, carried)
  for (const auto& other : state_) {
    if (&other == &o || other.asleep) continue;
    const mjtNum* v = d->qvel + other.dof;
    if (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < kActiveSpeed) continue;
    for (int g : other.geoms) {
      for (int h : o.geoms) {
        if (near(g, h)) return true;
      }
    }
  }
  // drawers and doors in motion
  for (int j : articulated_joints_) {
    if (std::abs(d->qvel[m->jnt_dofadr[j]]) < kJointMovingSpeed) continue;
    const int body = m->jnt_bodyid[j];
    for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
      for (int h : o.geoms) {
        if (near(g, h)) return true;
      }
    }
  }
  return false;
}

void World::update_sleep() {
  mjData* d = data_.get();
  update_robot_sphere();
  for (std::size_t i = 0; i < state_.size(); ++i) {
    ObjectState& o = state_[i];
    const bool held = attached_[0] == static_cast<int>(i) || attached_[1] == static_cast<int>(i);
    if (held) {
      o.asleep = false;
      o.still_steps = 0;
      continue;
    }
    if (o.asleep) {
      if (near_active_geometry(o, kWakeMargin)) {
        o.asleep = false;
        o.still_steps = 0;
      }
      continue;
    }
    const mjtNum* v = d->qvel + o.dof;
    const double linear = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double angular = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    if (linear < kSleepLinearSpeed && angular < kSleepAngularSpeed) {
      ++o.still_steps;
    } else {
      o.still_steps = 0;
    }
    if (o.still_steps >= kStillStepsToSleep && !near_active_geometry(o, kWakeMargin)) {
      o.asleep = true;
      std::copy(d->qpos + o.qpos, d->qpos + o.qpos + 7, o.frozen_qpos.begin());
      std::fill(d->qvel + o.dof, d->qvel + o.dof + 6, 0.0);
    }
  }
}

int World::object_index(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
    if (spec_.objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int World::object_body(const std::string& name) const {
  const int i = object_index(name);
  if (i < 0) throw std::out_of_range("no object named '" + name + "' in the scene");
  return state_[i].body;
}

Pose World::object_pose(const std::string& name) const {
  const int b = object_body(name);
  Pose p;
  std::copy(data_->xpos + 3 * b, data_->xpos + 3 * b + 3, p.position.begin());
  std::copy(data_->xquat + 4 * b, data_->xquat + 4 * b + 4, p.quaternion.begin());
  return p;
}

bool World::asleep(const std::string& name) const {
  const int i = object_index(name);
  if (i < 0) throw std::out_of_range("no object named '" + name + "' in the scene");
  return state_[i].asleep;
}

void World::wake_all() {
  for (auto& o : state_) {
    o.asleep = false;
    o.still_steps = 0;
  }
}

int World::sleeping_count() const {
  return static_cast<int>(
      std::count_if(state_.begin(), state_.end(), [](const ObjectState& o) { return o.asleep; }));
}

bool World::fingers_touch(Arm arm, const std::string& object) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const int b = object_body(object);
  const std::string p = arm_prefix(arm);
  const int left = mj_name2id(m, mjOBJ_BODY, (p + "_gripper_l_finger_link").c_str());
  const int right = mj_name2id(m, mjOBJ_BODY, (p + "_gripper_r_finger_link").c_str());
  bool touch_left = false, touch_right = false;
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if (b1 != b && b2 != b) continue;
    const int other = b1 == b ? b2 : b1;
    if (other == left) touch_left = true;
    if (other == right) touch_right = true;
  }
  return touch_left && touch_right;
}

bool World::attach(Arm arm, const std::string& object, bool force) {
  const int a = static_cast<int>(arm);
  const int index = object_index(object);
  if (index < 0) throw std::out_of_range("no object named '" + object + "' in the scene");
  if (attached_[a] >= 0 || attached_[1 - a] == index) return false;
  if (!force && !fingers_touch(arm, object)) return false;
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_kinematics(m, d);  // frames of the current qpos
  const int e = grasp_eq_[a];
  const int palm = m->eq_obj1id[e];
  const int body = state_[index].body;
  mjtNum* data = m->eq_data + e * mjNEQDATA;
  // relative pose of the object in the palm frame
  mjtNum diff[3], relpos[3], inv[4], relquat[4];
  mju_sub3(diff, d->xpos + 3 * body, d->xpos + 3 * palm);
  mju_rotVecMatT(relpos, diff, d->xmat + 9 * palm);
  mju_negQuat(inv, d->xquat + 4 * palm);
  mju_mulQuat(relquat, inv, d->xquat + 4 * body);
  mju_zero3(data);
  mju_copy3(data + 3, relpos);
  mju_copy4(data + 6, relquat);
  data[10] = 1.0;  // torquescale
  m->eq_obj2id[e] = body;
  m->eq_active[e] = 1;
  attached_[a] = index;
  state_[index].asleep = false;
  state_[index].still_steps = 0;
  return true;
}

void World::detach(Arm arm) {
  const int a = static_cast<int>(arm);
  if (attached_[a] < 0) return;
  mjModel* m = model_.get();
  m->eq_active[grasp_eq_[a]] = 0;
  m->eq_obj2id[grasp_eq_[a]] = 0;
  state_[attached_[a]].still_steps = 0;
  attached_[a] = -1;
}

std::optional<std::string> World::attached(Arm arm) const {
  const int index = attached_[static_cast<int>(arm)];
  if (index < 0) return std::nullopt;
  return spec_.objects[index].name;
}

int World::joint_id(const std::string& joint) const {
  const int j = mj_name2id(model_.get(), mjOBJ_JOINT, joint.c_str());
  if (j < 0) throw std::out_of_range("no joint named '" + joint + "' in the scene");
  return j;
}

int World::site_id(const std::string& site) const {
  const int s = mj_name2id(model_.get(), mjOBJ_SITE, site.c_str());
  if (s < 0) throw std::out_of_range("no site named '" + site + "' in the scene");
  return s;
}

double World::joint_position(const std::string& joint) const {
  return data_->qpos[model_->jnt_qposadr[joint_id(joint)]];
}

double World::opening_degree(const std::string& container) const {
  const Container& c = kb_->container(container);
  return c.degree(joint_position(c.joint));
}

bool World::is_open(const std::string& container) const {
  return opening_degree(container) >= kb_->container(container).open_degree;
}

void World::set_opening_degree(const std::string& container, double degree) {
  const Container& c = kb_->container(container);
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int j = joint_id(c.joint);
  const double before = d->qpos[m->jnt_qposadr[j]];
  const double after = c.joint_value(degree);
  // a drawer carries what lies in it: move those objects along with it
  if (c.kind == Container::Kind::kPrismatic) {
    const int drawer = m->jnt_bodyid[j];
    for (std::size_t i = 0; i < state_.size(); ++i) {
      const std::string where = location_at(object_pose(spec_.objects[i].name).position);
      if (where.empty() || where == "floor") continue;
      const Location& l = kb_->location(where);
      if (l.container != container || m->site_bodyid[site_id(l.site)] != drawer) continue;
      for (int k = 0; k < 3; ++k) {
        d->qpos[state_[i].qpos + k] += (after - before) * d->xaxis[3 * j + k];
      }
    }
  }
  d->qpos[m->jnt_qposadr[j]] = after;
  d->qvel[m->jnt_dofadr[j]] = 0.0;
  wake_all();
  mj_forward(m, d);
}

Pose World::site_pose(const std::string& site) const {
  const int s = site_id(site);
  Pose p;
  std::copy(data_->site_xpos + 3 * s, data_->site_xpos + 3 * s + 3, p.position.begin());
  mjtNum q[4];
  mju_mat2Quat(q, data_->site_xmat + 9 * s);
  std::copy(q, q + 4, p.quaternion.begin());
  return p;
}

Vec3 World::site_size(const std::string& site) const {
  const int s = site_id(site);
  return {model_->site_size[3 * s], model_->site_size[3 * s + 1], model_->site_size[3 * s + 2]};
}

std::string World::location_at(const Vec3& point) const {
  for (const auto& name : kb_->locations()) {
    const Location& l = kb_->location(name);
    const int s = site_id(l.site);
    mjtNum diff[3], local[3];
    mju_sub3(diff, point.data(), data_->site_xpos + 3 * s);
    mju_rotVecMatT(local, diff, data_->site_xmat + 9 * s);
    constexpr double kTolerance = 0.03;
    if (std::abs(local[0]) <= l.extent[0] + kTolerance &&
        std::abs(local[1]) <= l.extent[1] + kTolerance && local[2] > -0.03 && local[2] < 0.06) {
      return name;
    }
  }
  if (point[2] < 0.05) return "floor";
  return "";
}

Vec3 World::base_pose() const {
  return {joint_position("base_x_joint"), joint_position("base_y_joint"),
          joint_position("base_yaw_joint")};
}

void World::set_arm(Arm arm, const ArmJoints& q) {
  mjModel* m = model_.get();
  for (int k = 0; k < 7; ++k) {
    const std::string name = fmt::format("{}_{}_joint", arm_prefix(arm), kArmJoints[k]);
    data_->qpos[m->jnt_qposadr[joint_id(name)]] = q[k];
    data_->qvel[m->jnt_dofadr[joint_id(name)]] = 0.0;
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (actuator >= 0) data_->ctrl[actuator] = q[k];
  }
  wake_all();
}

void World::set_base(const Vec3& pose) {
  const char* joints[3] = {"base_x_joint", "base_y_joint", "base_yaw_joint"};
  for (int k = 0; k < 3; ++k) {
    const int j = joint_id(joints[k]);
    data_->qpos[model_->jnt_qposadr[j]] = pose[k];
    data_->qvel[model_->jnt_dofadr[j]] = 0.0;
    const int actuator = mj_name2id(model_.get(), mjOBJ_ACTUATOR, joints[k]);
    if (actuator >= 0) data_->ctrl[actuator] = 0.0;
  }
  wake_all();
}

bool World::point_head(const Vec3& target) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int pan = joint_id("head_pan_joint"), tilt = joint_id("head_tilt_joint");
  const int camera = mj_name2id(m, mjOBJ_CAMERA, "head_camera");
  if (camera < 0) throw std::runtime_error("the scene has no head_camera");
  bool clipped = false;
  for (int it = 0; it < 6; ++it) {
    mj_kinematics(m, d);
    mj_camlight(m, d);
    const mjtNum* c = d->cam_xpos + 3 * camera;
    const mjtNum* R = d->cam_xmat + 9 * camera;
    const double fwd[3] = {-R[2], -R[5], -R[8]};  // the camera looks along its -z
    const double dir[3] = {target[0] - c[0], target[1] - c[1], target[2] - c[2]};
    double yaw_error = std::atan2(dir[1], dir[0]) - std::atan2(fwd[1], fwd[0]);
    yaw_error = std::atan2(std::sin(yaw_error), std::cos(yaw_error));
    const double pitch_error = std::atan2(-dir[2], std::hypot(dir[0], dir[1])) -
                               std::atan2(-fwd[2], std::hypot(fwd[0], fwd[1]));
    clipped = false;
    for (const auto& [j, delta] : {std::pair{pan, yaw_error}, std::pair{tilt, pitch_error}}) {
      const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
      const double wanted = d->qpos[m->jnt_qposadr[j]] + delta;
      d->qpos[m->jnt_qposadr[j]] = std::clamp(wanted, lo, hi);
      clipped = clipped || wanted < lo - 1e-6 || wanted > hi + 1e-6;
    }
  }
  for (const char* name : {"head_pan_joint", "head_tilt_joint"}) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name);
    const int j = joint_id(name);
    d->qvel[m->jnt_dofadr[j]] = 0.0;
    if (a >= 0) d->ctrl[a] = d->qpos[m->jnt_qposadr[j]];
  }
  mj_forward(m, d);
  return !clipped;
}

}  // namespace autoexp::scenario
