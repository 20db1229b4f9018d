// Tests of scenario/world/perception.h: occluded objects are not seen, partly occluded ones
// are, closed containers hide their contents until opened, the field of view limits what is
// seen, queries and regions filter, noise and false negatives are seeded and reproducible.
#include "scenario/world/perception.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace autoexp::scenario;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

/// A robot in front of the sink area looking at a cup, with a muesli box `occluder_dx` to
/// the side of the line of sight (none when NaN).
SceneSpec counter_scene(double occluder_dx) {
  SceneSpec spec;
  spec.robot_start = {0.6, 1.15, M_PI / 2};
  spec.objects.push_back({"cup_0", "cup", "sink_area", {0.6, 2.2, 0.8605}, 0.0, true, "needed"});
  if (!std::isnan(occluder_dx)) {
    spec.objects.push_back({"muesli_box_0",
                            "muesli_box",
                            "sink_area",
                            {0.6 + occluder_dx, 1.99, 0.8605},
                            0.0,
                            false,
                            "needed"});
  }
  return spec;
}

}  // namespace

TEST_CASE("world: an object behind another is not seen, a partly hidden one is",
          "[world][perception]") {
  {
    World w(kb(), counter_scene(NAN));
    w.point_head({0.6, 2.2, 0.9});
    Perception p(w, 1);
    CHECK(p.visible_fraction("cup_0") > 0.9);
    const auto seen = p.see(PerceptionQuery::of_type("cup"));
    REQUIRE(seen.size() == 1);
    CHECK(seen[0].location == "sink_area");
  }
  {
    World w(kb(), counter_scene(0.0));
    w.point_head({0.6, 2.2, 0.9});
    Perception p(w, 1);
    CHECK(p.visible_fraction("cup_0") == 0.0);
    CHECK(p.see(PerceptionQuery::of_type("Cup")).empty());
    CHECK(p.see(PerceptionQuery::of_type("MuesliBox")).size() == 1);
  }
  {
    World w(kb(), counter_scene(0.11));  // the box covers part of the cup
    w.point_head({0.6, 2.2, 0.9});
    Perception p(w, 1);
    const double f = p.visible_fraction("cup_0");
    CHECK(f > 0.0);
    CHECK(f < 0.9);
  }
}

TEST_CASE("world: objects in a closed drawer are not seen until it is opened",
          "[world][perception]") {
  SceneSpec spec = default_scene_spec();
  spec.robot_start = {-1.5, 0.95, M_PI / 2};  // in front of the drawer column
  World w(kb(), spec);
  const Vec3 inside = w.site_pose("drawer_sink_top_interior").position;
  w.point_head(inside);
  Perception p(w, 3);
  CHECK(p.hidden_in_closed_container("spoon_0"));
  CHECK(p.see(PerceptionQuery::of_type("spoon")).empty());
  CHECK(p.see(PerceptionQuery::of_category("cutlery")).empty());
  w.set_opening_degree("drawer_sink_top", 1.0);
  w.step(50);
  REQUIRE(w.location_at(w.object_pose("spoon_0").position) == "drawer_sink_top");
  w.point_head(w.site_pose("drawer_sink_top_interior").position);
  CHECK_FALSE(p.hidden_in_closed_container("spoon_0"));
  const auto cutlery =
      p.see(PerceptionQuery::of_category("cutlery"), {"drawer_sink_top", std::nullopt});
  CHECK(cutlery.size() >= 2);
  for (const auto& c : cutlery) CHECK(c.location == "drawer_sink_top");
  // the fridge stays closed: the milk is not seen even when the camera faces it
  w.point_head({-2.7, 0.75, 0.9});
  CHECK(p.see(PerceptionQuery::of_type("milk_box")).empty());
}

TEST_CASE("world: what is outside the field of view is not seen", "[world][perception]") {
  World w(kb(), counter_scene(NAN));
  w.point_head({0.6, 2.2, 0.9});
  Perception p(w, 1);
  REQUIRE(p.visible_fraction("cup_0") > 0.5);
  w.point_head({0.6, -1.0, 0.9});  // look behind
  CHECK(p.visible_fraction("cup_0") == 0.0);
}

TEST_CASE("world: perception noise and false negatives are seeded", "[world][perception]") {
  World w(kb(), counter_scene(NAN));
  w.point_head({0.6, 2.2, 0.9});
  const Vec3 truth = w.object_pose("cup_0").position;
  Perception a(w, 42), b(w, 42), c(w, 43);
  nlohmann::json ja = nlohmann::json::array(), jb = ja, jc = ja;
  for (int i = 0; i < 20; ++i) {
    for (const auto& o : a.see(PerceptionQuery::of_type("cup"))) ja.push_back(to_json(o));
    for (const auto& o : b.see(PerceptionQuery::of_type("cup"))) jb.push_back(to_json(o));
    for (const auto& o : c.see(PerceptionQuery::of_type("cup"))) jc.push_back(to_json(o));
  }
  CHECK(ja.size() >= 15);
  CHECK(ja == jb);
  CHECK(ja != jc);
  // statistics over many looks
  const auto& cfg = kb().perception_config();
  Perception many(w, 7);
  int misses = 0, n = 0;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto r = many.see(PerceptionQuery::of_type("cup"));
    if (r.empty()) {
      ++misses;
      continue;
    }
    const double e = r[0].pose.position[0] - truth[0];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  CHECK(static_cast<double>(misses) / 3000 == Approx(cfg.false_negative_rate).margin(0.015));
  CHECK(std::sqrt(sum2 / n - (sum / n) * (sum / n)) == Approx(cfg.position_noise).epsilon(0.15));
  CHECK(std::abs(sum / n) < 0.001);
}

TEST_CASE("world: queries filter by type, colour, category and region", "[world][perception]") {
  World w(kb(), counter_scene(0.2));
  w.point_head({0.7, 2.2, 0.9});
  Perception p(w, 5);
  p.see(PerceptionQuery::any());  // warm-up draws are part of the stream; only the filters matter
                                  // here
  const auto blue = p.see(PerceptionQuery::of_color("blue"));
  for (const auto& o : blue) CHECK(o.color_name == "blue");
  CHECK(p.see(PerceptionQuery::of_category("food")).size() <= 1);
  for (const auto& o : p.see(PerceptionQuery::any(), {"sink_area", std::nullopt}))
    CHECK(o.location == "sink_area");
  CHECK(p.see(PerceptionQuery::any(), {"fridge_middle_shelf", std::nullopt}).empty());
  const auto all = p.see(PerceptionQuery::any());
  for (const auto& o : all) {
    const std::string d = to_designator(o);
    CHECK(d.find("(:type \"" + o.label + "\")") != std::string::npos);
    CHECK(d.find(":detection") != std::string::npos);
  }
}
