// Tests of scenario/world/render.h: headless rendering of model cameras and PNG encoding.
#include "scenario/world/render.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>

#include <unistd.h>

#include <filesystem>

#include "scenario/world/frame_writer.h"
#include "scenario/world/scene_sampler.h"
#include "scenario/world/world.h"

using namespace autoexp::scenario;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

/// Mean colour of a rectangle of the image.
std::array<double, 3> mean(const Image& im, int x0, int y0, int x1, int y1) {
  std::array<double, 3> m{};
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int c = 0; c < 3; ++c) m[c] += im.rgb[3 * (y * im.width + x) + c];
    }
  }
  for (double& v : m) v /= (x1 - x0) * (y1 - y0);
  return m;
}

/// Standard deviation of the brightness (mean of the channels) over the whole image: about 0
/// for a blank picture, tens for a scene.
double brightness_spread(const Image& im) {
  double sum = 0, sum2 = 0;
  const std::size_t n = static_cast<std::size_t>(im.width) * im.height;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = (im.rgb[3 * i] + im.rgb[3 * i + 1] + im.rgb[3 * i + 2]) / 3.0;
    sum += v;
    sum2 += v * v;
  }
  const double m = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - m * m));
}

/// Number of distinct colours in the image.
std::size_t colour_count(const Image& im) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < im.rgb.size(); i += 3) {
    colours.insert(im.rgb[i] << 16 | im.rgb[i + 1] << 8 | im.rgb[i + 2]);
  }
  return colours.size();
}

}  // namespace

TEST_CASE("world: the head camera renders what it looks at", "[world][render]") {
  const KitchenLayout layout(kb());
  const Problem p{{"mary"}, "wednesday", "breakfast", "meal_table"};
  World w(kb(), goal_scene(kb(), layout, tasks_for(kb(), p)));
  w.set_base({2.35, -0.55, -M_PI / 2});  // behind Mary's chair, facing the table
  Vec3 cup = w.object_pose("cup_0").position;
  cup[2] += 0.045;
  w.point_head(cup);
  Renderer r(w.model(), 160, 120);
  r.set_shadows(false);
  const Image im = r.render(w.data(), "head_camera");
  REQUIRE(im.width == 160);
  REQUIRE(im.rgb.size() == 160u * 120u * 3u);
  // the blue cup is in the middle of the picture
  const auto centre = mean(im, 78, 58, 82, 62);
  CHECK(centre[2] > centre[0] + 40);
  // rendering is repeatable
  CHECK(r.render(w.data(), "head_camera").rgb == im.rgb);
  // a PNG with the right header
  const auto png = encode_png(im);
  REQUIRE(png.size() > 100);
  CHECK(std::memcmp(png.data(), "\x89PNG\r\n\x1a\n", 8) == 0);
  CHECK(png[16] == 0);  // width 160 as big-endian 32 bit at offset 16
  CHECK(png[19] == 160);
  CHECK_THROWS_AS(r.render(w.data(), "no_such_camera"), std::out_of_range);
  CHECK_THROWS_AS(Renderer(w.model(), 5000, 100), std::runtime_error);
}

TEST_CASE("world: free and fixed cameras give non-blank pictures of the scene", "[world][render]") {
  const KitchenLayout layout(kb());
  const Problem p{{"mary"}, "wednesday", "breakfast", "meal_table"};
  World w(kb(), goal_scene(kb(), layout, tasks_for(kb(), p)));
  Renderer r(w.model(), 160, 120);
  r.set_shadows(false);
  // a free camera aimed at the set cup from 0.5 m sees the blue cup in the middle
  FreeCamera close;
  const Vec3 cup = w.object_pose("cup_0").position;
  for (int k = 0; k < 3; ++k) close.lookat[k] = cup[k];
  close.lookat[2] += 0.045;
  close.distance = 0.5;
  close.azimuth = 200.0;
  close.elevation = -30.0;
  const Image near = r.render(w.data(), close);
  const auto centre = mean(near, 76, 56, 84, 64);
  CHECK(centre[2] > centre[0] + 40);
  // the same free camera aimed at empty floor sees no blue there
  FreeCamera floor = close;
  floor.lookat[0] = 0.5;
  floor.lookat[1] = 1.0;
  floor.lookat[2] = 0.0;
  const auto floor_centre = mean(r.render(w.data(), floor), 76, 56, 84, 64);
  CHECK(floor_centre[2] < floor_centre[0] + 20);
  // whole-kitchen views are pictures, not a flat colour
  for (const char* camera : {"overview", "top", "meal_table_view"}) {
    INFO(camera);
    const Image im = r.render(w.data(), camera);
    CHECK(brightness_spread(im) > 15);
    CHECK(colour_count(im) > 200);
  }
  FreeCamera wide;
  const Image far = r.render(w.data(), wide);
  CHECK(brightness_spread(far) > 15);
  CHECK(colour_count(far) > 200);
  CHECK(far.rgb != near.rgb);
}

TEST_CASE("world: frames of a running simulation every period of simulated time",
          "[world][render]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("autoexp-frames-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  World watched(kb(), default_scene_spec());
  World unwatched(kb(), default_scene_spec());
  {
    FrameWriter frames(dir, 0.1, "top", 160, 120);
    const int steps = static_cast<int>(std::lround(0.5 / watched.model()->opt.timestep));
    for (int i = 0; i < steps; ++i) {  // 0.5 s of simulated time
      watched.step();
      frames.on_step(watched);
      unwatched.step();
    }
    CHECK(frames.frames() == 5);
  }
  CHECK(std::filesystem::exists(dir / "frame-00001.png"));
  CHECK(std::filesystem::exists(dir / "frame-00005.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "frame-00006.png"));
  // watching changes nothing in the simulation
  const auto* a = watched.data();
  const auto* b = unwatched.data();
  CHECK(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * watched.model()->nq) == 0);
  // an unknown camera is reported and the episode goes on without frames
  FrameWriter bad(dir / "bad", 0.1, "no_such_camera", 160, 120);
  bad.on_step(watched);
  bad.on_step(watched);
  CHECK(bad.frames() == 0);
  std::filesystem::remove_all(dir);
}
