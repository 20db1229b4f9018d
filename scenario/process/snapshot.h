// Headless pictures of the simulation (EGL surfaceless + MuJoCo's renderer, libpng), for
// the before/after images of demos and for looking at failures.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace autoexp::scenario {

/// Where to look from: a named model camera, or a free camera (lookat point, distance m,
/// azimuth and elevation in degrees).
struct SnapshotView {
  std::string camera;  ///< model camera name; empty = free camera below
  double lookat[3] = {0.0, 0.0, 0.5};
  double distance = 4.0;
  double azimuth = 90.0;
  double elevation = -45.0;
  int width = 800;   ///< pixels (at most the model's visual.global.offwidth)
  int height = 600;  ///< pixels (at most offheight)
};

/// An offscreen renderer bound to one model. Creating it needs no display (Mesa's
/// surfaceless EGL); throws std::runtime_error when no EGL/OpenGL context can be made.
class Snapshotter {
 public:
  explicit Snapshotter(const mjModel* m);
  ~Snapshotter();
  Snapshotter(const Snapshotter&) = delete;
  Snapshotter& operator=(const Snapshotter&) = delete;

  /// Renders `d` from `view` into an RGB PNG at `path`; throws std::runtime_error on I/O errors.
  void write_png(const mjData* d, const SnapshotView& view, const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoexp::scenario
