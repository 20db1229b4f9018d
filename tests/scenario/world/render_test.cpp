// Tests of scenario/world/render.h: headless rendering of model cameras and PNG encoding.
#include "scenario/world/render.h"

#include <catch2/catch.hpp>

#include <cstring>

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
