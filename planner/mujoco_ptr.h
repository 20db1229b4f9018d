// RAII owners for MuJoCo's C handles (mjModel, mjData) and the loading of MJCF files with
// MuJoCo's error message turned into an exception that names the file.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace autoexp::planner {

/// Deleter for mjModel (mj_deleteModel).
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
/// Deleter for mjData (mj_deleteData).
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// Owning pointer to an mjModel.
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
/// Owning pointer to an mjData.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Loads and compiles an MJCF file. Throws std::runtime_error("<path>: <MuJoCo's message>")
/// when the file is missing or invalid.
ModelPtr load_model(const std::string& path);

/// Copies a model (mj_copyModel into a fresh allocation); the copy is independent, so run-time
/// edits (eq_active, contype, geom sizes) on one do not affect the other.
ModelPtr copy_model(const mjModel* m);

/// Allocates an mjData for `m` (mj_makeData); allocate once, then copy into it.
DataPtr make_data(const mjModel* m);

/// Id of a named MuJoCo object, or throws std::invalid_argument naming the kind, the name and
/// `what` (e.g. "robot.yaml: arms[0].tcp_site") when the model has no such object.
int require_id(const mjModel* m, mjtObj type, const std::string& name, const std::string& what);

}  // namespace autoexp::planner
