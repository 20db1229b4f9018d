// MJCF generation for a scene: object bodies from the knowledge base's object types, inlined
// includes, moved chairs and constraint buffers sized for the number of objects.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

#include "autoexp/build_info.h"
#include "scenario/world/scene.h"

namespace autoexp::scenario {
namespace {

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;
  return fmt::format("{:.6g}", v);
}

std::string nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out.push_back(' ');
    out.append(num(v));
  }
  return out;
}

template <typename Container>
std::string nums_of(const Container& values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out.push_back(' ');
    out.append(num(v));
  }
  return out;
}

/// Bounding box (centre, full size) of an object type's collision boxes.
void collision_bounds(const ObjectType& t, Vec3& centre, Vec3& size) {
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const auto& b : t.collision) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.pos[k] - b.size[k]);
      hi[k] = std::max(hi[k], b.pos[k] + b.size[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    centre[k] = 0.5 * (lo[k] + hi[k]);
    size[k] = hi[k] - lo[k];
  }
}

/// Appends the <default> classes the generated objects use.
void append_object_defaults(pugi::xml_node mujoco) {
  pugi::xml_node def = mujoco.append_child("default");
  pugi::xml_node object = def.append_child("default");
  object.append_attribute("class") = "object";
  pugi::xml_node geom = object.append_child("geom");
  geom.append_attribute("group") = "3";
  geom.append_attribute("contype") = "4";
  geom.append_attribute("conaffinity") = "63";
  geom.append_attribute("friction") = "1 0.005 0.0001";
  geom.append_attribute("rgba") = "0.5 0.5 0.5 1";
  pugi::xml_node visual = def.append_child("default");
  visual.append_attribute("class") = "object_visual";
  pugi::xml_node vgeom = visual.append_child("geom");
  vgeom.append_attribute("group") = "2";
  vgeom.append_attribute("contype") = "0";
  vgeom.append_attribute("conaffinity") = "0";
  vgeom.append_attribute("mass") = "0";
}

/// Appends the body of one object instance to `worldbody`.
void append_object(pugi::xml_node worldbody, const KnowledgeBase& kb, const ObjectInstance& o) {
  const ObjectType& t = kb.object_type(o.type);
  pugi::xml_node body = worldbody.append_child("body");
  body.append_attribute("name") = o.name.c_str();
  body.append_attribute("pos") = nums_of(o.position).c_str();
  body.append_attribute("quat") =
      nums({std::cos(o.yaw / 2), 0.0, 0.0, std::sin(o.yaw / 2)}).c_str();
  body.append_child("freejoint").append_attribute("name") = (o.name + "_joint").c_str();
  Vec3 centre{}, size{};
  collision_bounds(t, centre, size);
  pugi::xml_node inertial = body.append_child("inertial");
  inertial.append_attribute("pos") = nums_of(centre).c_str();
  inertial.append_attribute("mass") = num(t.mass).c_str();
  inertial.append_attribute("diaginertia") =
      nums({t.mass * (size[1] * size[1] + size[2] * size[2]) / 12,
            t.mass * (size[0] * size[0] + size[2] * size[2]) / 12,
            t.mass * (size[0] * size[0] + size[1] * size[1]) / 12})
          .c_str();
  for (std::size_t i = 0; i < t.collision.size(); ++i) {
    pugi::xml_node geom = body.append_child("geom");
    geom.append_attribute("name") = fmt::format("{}_collision_{}", o.name, i).c_str();
    geom.append_attribute("class") = "object";
    geom.append_attribute("type") = "box";
    geom.append_attribute("pos") = nums_of(t.collision[i].pos).c_str();
    geom.append_attribute("size") = nums_of(t.collision[i].size).c_str();
    geom.append_attribute("rgba") =
        nums({t.color_rgb[0], t.color_rgb[1], t.color_rgb[2], 1.0}).c_str();
  }
  // visuals in a jointless child body whose geoms cannot collide: MuJoCo's broad phase skips
  // such bodies, so decoration costs nothing in collision detection
  pugi::xml_node visual = body.append_child("body");
  visual.append_attribute("name") = (o.name + "_visual").c_str();
  pugi::xml_node vinertial = visual.append_child("inertial");
  vinertial.append_attribute("pos") = "0 0 0";
  vinertial.append_attribute("mass") = "1e-05";
  vinertial.append_attribute("diaginertia") = "1e-09 1e-09 1e-09";
  for (const auto& g : t.visual) {
    pugi::xml_node geom = visual.append_child("geom");
    geom.append_attribute("class") = "object_visual";
    geom.append_attribute("type") = g.type.c_str();
    if (g.fromto) {
      geom.append_attribute("fromto") = nums_of(*g.fromto).c_str();
    } else {
      geom.append_attribute("pos") = nums_of(g.pos).c_str();
    }
    geom.append_attribute("size") = nums_of(g.size).c_str();
    geom.append_attribute("rgba") = nums_of(g.rgba).c_str();
  }
}

std::string to_string(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration);
  return out.str();
}

pugi::xml_document load_xml(const std::filesystem::path& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result result = doc.load_file(path.c_str());
  if (!result) {
    throw std::runtime_error(fmt::format("{}: cannot parse the MJCF file (offset {}): {}",
                                         path.string(), result.offset, result.description()));
  }
  return doc;
}

}  // namespace

std::filesystem::path default_models_dir() {
  return std::filesystem::path(autoexp::kSourceDir) / "scenario" / "models";
}

SceneSpec default_scene_spec() {
  SceneSpec spec;
  auto add = [&](const char* name, const char* type, const char* location, Vec3 pos, double yaw) {
    spec.objects.push_back({name, type, location, pos, yaw, true, "needed"});
  };
  add("cup_0", "cup", "cupboard_top_shelf", {-2.2, 2.2, 0.47}, 0.3);
  add("plate_0", "plate", "cupboard_bottom_shelf", {-2.1, 2.18, 0.12}, 0.0);
  add("bowl_0", "bowl", "island_right", {-0.3, -0.6, 0.92}, 0.2);
  add("spoon_0", "spoon", "drawer_sink_top", {-1.62, 2.08, 0.697}, 1.5708);
  add("butter_knife_0", "butter_knife", "drawer_sink_top", {-1.52, 2.1, 0.697}, 1.5708);
  add("fish_knife_0", "fish_knife", "drawer_sink_top", {-1.4, 2.1, 0.697}, 1.6);
  add("muesli_box_0", "muesli_box", "island_left", {-1.0, -0.6, 0.92}, 0.1);
  add("milk_box_0", "milk_box", "fridge_middle_shelf", {-2.7, 0.75, 0.78}, 0.0);
  return spec;
}

std::string objects_xml(const KnowledgeBase& kb, const SceneSpec& spec) {
  pugi::xml_document doc;
  doc.append_child(pugi::node_comment)
      .set_value(
          " Objects of the default kitchen scene: one instance of each Table 1.1b type at a "
          "usual place.\n     Generated from scenario/knowledge/objects.yaml by the scene builder "
          "(tablesetter objects-xml);\n     do not edit by hand. Object frame: bottom centre; "
          "collision boxes in geom group 3,\n     visuals (in a child body <name>_visual) in "
          "group 2. ");
  pugi::xml_node mujoco = doc.append_child("mujoco");
  append_object_defaults(mujoco);
  pugi::xml_node worldbody = mujoco.append_child("worldbody");
  for (const auto& o : spec.objects) append_object(worldbody, kb, o);
  pugi::xml_node contact = mujoco.append_child("contact");
  for (const auto& o : spec.objects) {
    // the world's planes would otherwise be paired with every visual body
    pugi::xml_node ex = contact.append_child("exclude");
    ex.append_attribute("body1") = "world";
    ex.append_attribute("body2") = (o.name + "_visual").c_str();
  }
  return to_string(doc);
}

std::string build_scene_xml(const KnowledgeBase& kb, const SceneSpec& spec,
                            const std::filesystem::path& models_dir) {
  pugi::xml_document kitchen = load_xml(models_dir / "kitchen.xml");
  pugi::xml_node mujoco = kitchen.child("mujoco");
  if (!mujoco) {
    throw std::runtime_error((models_dir / "kitchen.xml").string() + ": no <mujoco> element");
  }
  // inline includes: robot.xml as it is, objects_default.xml replaced by the scene's objects
  std::vector<pugi::xml_node> includes;
  for (pugi::xml_node n = mujoco.first_child(); n; n = n.next_sibling()) {
    if (std::string(n.name()) == "include") includes.push_back(n);
  }
  for (pugi::xml_node include : includes) {
    const std::string file = include.attribute("file").value();
    pugi::xml_document included;
    if (file == "objects_default.xml") {
      const std::string text = objects_xml(kb, spec);
      included.load_string(text.c_str());
    } else {
      included = load_xml(models_dir / file);
    }
    pugi::xml_node root = included.child("mujoco");
    if (!root) throw std::runtime_error((models_dir / file).string() + ": no <mujoco> element");
    for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_element) mujoco.insert_copy_before(child, include);
    }
    mujoco.remove_child(include);
  }
  // chairs
  for (std::size_t i = 0; i < spec.chairs.size(); ++i) {
    const std::string name = fmt::format("chair_{}", i);
    pugi::xml_node chair = mujoco.find_node([&](pugi::xml_node n) {
      return std::string(n.name()) == "body" && name == n.attribute("name").value();
    });
    if (!chair) throw std::runtime_error("kitchen.xml has no body " + name);
    const ChairPose& p = spec.chairs[i];
    chair.attribute("pos").set_value(nums({p.x, p.y, 0.0}).c_str());
    if (!chair.attribute("quat")) chair.append_attribute("quat");
    chair.attribute("quat").set_value(
        nums({std::cos(p.yaw / 2), 0.0, 0.0, std::sin(p.yaw / 2)}).c_str());
  }
  // constraint buffers: the fixed scene needs ~150 rows; each object up to ~6 contacts of 4
  // pyramidal rows when it touches things, and the robot more while it manipulates
  pugi::xml_node size = mujoco.child("size");
  if (!size) size = mujoco.prepend_child("size");
  const int n = static_cast<int>(spec.objects.size());
  size.remove_attribute("njmax");
  size.remove_attribute("nconmax");
  size.append_attribute("njmax") = 400 + 40 * n;
  size.append_attribute("nconmax") = 100 + 10 * n;
  return to_string(kitchen);
}

}  // namespace autoexp::scenario
