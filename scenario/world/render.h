// Headless camera images of the simulation (thesis A.2 camera images): MuJoCo's renderer in a
// surfaceless EGL context (Mesa llvmpipe, no display or GPU needed) and PNG encoding with
// libpng, for the recorder's add-image and for people looking at a scene.
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace autoexp::scenario {

/// An RGB image, 8 bits per channel, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  ///< width * height * 3 bytes
};

/// A free camera: look-at point (m), distance (m), azimuth and elevation (degrees).
struct FreeCamera {
  double lookat[3] = {0.0, 0.0, 0.8};
  double distance = 4.0;
  double azimuth = 135.0;
  double elevation = -35.0;
};

/// An offscreen renderer bound to one model (which must outlive it). Owns its EGL context and
/// MuJoCo rendering context; not copyable. Throws std::runtime_error when no context can be
/// made or the size exceeds the model's <visual><global offwidth/offheight>.
class Renderer {
 public:
  Renderer(const mjModel* m, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the model camera `camera` (e.g. "head_camera", "overview", "top").
  /// Throws std::out_of_range for unknown cameras.
  Image render(const mjData* d, const std::string& camera);
  /// Renders from a free camera.
  Image render(const mjData* d, const FreeCamera& camera);
  /// Shadows (on by default; slower with the software renderer).
  void set_shadows(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// PNG bytes of an image (for the recorder's add-image).
std::vector<unsigned char> encode_png(const Image& image);
/// Writes the image as a PNG file; throws std::runtime_error on I/O errors.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace autoexp::scenario
