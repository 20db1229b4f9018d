// Loading MuJoCo models from files and from in-memory MJCF text.
#include "scenario/world/internal/mujoco_ptr.h"

#include <stdexcept>

namespace autoexp::scenario::internal {
namespace {

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

ModelPtr load_model_from_string(const std::string& xml, const std::string& what) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error(what + ": cannot create the in-memory MJCF file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1024] = "";
  ModelPtr model(mj_loadXML(name, vfs.get(), error, sizeof error));
  if (!model) throw std::runtime_error(what + ": MuJoCo cannot load the scene: " + error);
  return model;
}

ModelPtr load_model_from_file(const std::string& path) {
  char error[1024] = "";
  ModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  if (!model) throw std::runtime_error(path + ": MuJoCo cannot load the model: " + error);
  return model;
}

}  // namespace autoexp::scenario::internal
