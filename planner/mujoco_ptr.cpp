// Loading, copying and name look-up of MuJoCo models.
#include "planner/mujoco_ptr.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

namespace autoexp::planner {

ModelPtr load_model(const std::string& path) {
  std::array<char, 1024> error{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (m == nullptr) throw std::runtime_error(fmt::format("{}: {}", path, error.data()));
  return ModelPtr(m);
}

ModelPtr copy_model(const mjModel* m) {
  mjModel* copy = mj_copyModel(nullptr, m);
  if (copy == nullptr) throw std::runtime_error("mj_copyModel failed");
  return ModelPtr(copy);
}

DataPtr make_data(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw std::runtime_error("mj_makeData failed");
  return DataPtr(d);
}

int require_id(const mjModel* m, mjtObj type, const std::string& name, const std::string& what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    const char* kind = type == mjOBJ_BODY       ? "body"
                       : type == mjOBJ_JOINT    ? "joint"
                       : type == mjOBJ_GEOM     ? "geom"
                       : type == mjOBJ_SITE     ? "site"
                       : type == mjOBJ_ACTUATOR ? "actuator"
                       : type == mjOBJ_CAMERA   ? "camera"
                       : type == mjOBJ_EQUALITY ? "equality"
                                                : "object";
    throw std::invalid_argument(
        fmt::format("{}: the model has no {} named '{}'", what, kind, name));
  }
  return id;
}

}  // namespace autoexp::planner
