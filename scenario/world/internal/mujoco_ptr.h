// RAII owners for MuJoCo's C handles and loading a model from MJCF text.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace autoexp::scenario::internal {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF `xml` (all includes already inlined) through a MuJoCo virtual file system.
/// Throws std::runtime_error with MuJoCo's message, prefixed by `what`, on failure.
ModelPtr load_model_from_string(const std::string& xml, const std::string& what);

/// Compiles the MJCF file `path`. Throws std::runtime_error with MuJoCo's message.
ModelPtr load_model_from_file(const std::string& path);

}  // namespace autoexp::scenario::internal
