// PNG frames of a running episode for people to watch (`autoexp replay --frames DIR` sets
// AUTOEXP_FRAMES_DIR for the worker): a camera image every `period` simulated seconds.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "scenario/world/render.h"
#include "scenario/world/world.h"

namespace autoexp::scenario {

/// Writes `dir`/frame-00001.png, frame-00002.png, ... from model camera `camera`, one frame
/// each `period` seconds of simulated time (the first at the first call). Rendering only
/// reads the simulation, so nothing recorded changes. A frame that cannot be rendered or
/// written is reported once on stderr and frames stop; the episode goes on.
class FrameWriter {
 public:
  FrameWriter(std::filesystem::path dir, double period = 1.0, std::string camera = "top",
              int width = 480, int height = 360);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Call after each simulation step; writes a frame when one is due.
  void on_step(const World& world);
  /// Frames written so far.
  int frames() const { return frames_; }

 private:
  std::filesystem::path dir_;
  double period_;
  std::string camera_;
  int width_, height_;
  double next_ = -1;  ///< simulated time of the next frame (< 0: at the first call)
  int frames_ = 0;
  bool broken_ = false;
  std::unique_ptr<Renderer> renderer_;  ///< made at the first frame (needs the model)
};

}  // namespace autoexp::scenario
