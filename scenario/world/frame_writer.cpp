// FrameWriter: periodic camera PNGs of the simulation for watching an episode.
#include "scenario/world/frame_writer.h"

#include <fmt/format.h>

#include <iostream>

namespace autoexp::scenario {

FrameWriter::FrameWriter(std::filesystem::path dir, double period, std::string camera, int width,
                         int height)
    : dir_(std::move(dir)),
      period_(period),
      camera_(std::move(camera)),
      width_(width),
      height_(height) {}

FrameWriter::~FrameWriter() = default;

void FrameWriter::on_step(const World& world) {
  if (broken_ || (next_ >= 0 && world.time() < next_)) return;
  next_ = (next_ < 0 ? world.time() : next_) + period_;
  try {
    if (!renderer_) {
      std::filesystem::create_directories(dir_);
      renderer_ = std::make_unique<Renderer>(world.model(), width_, height_);
      renderer_->set_shadows(false);  // the software renderer is much faster without
    }
    const Image image = renderer_->render(world.data(), camera_);
    write_png(image, dir_ / fmt::format("frame-{:05d}.png", frames_ + 1));
    ++frames_;
  } catch (const std::exception& e) {
    std::cerr << "frames: " << e.what() << "; no more frames of this episode\n";
    broken_ = true;
  }
}

}  // namespace autoexp::scenario
