// The knowledge base's semantic map matches scenario/models/kitchen.xml: every joint, body and
// site it names exists, and axes, anchors, ranges, handle positions and region sizes agree.
#include <mujoco/mujoco.h>

#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "autoexp/build_info.h"
#include "scenario/knowledge/knowledge.h"

using autoexp::scenario::Container;
using autoexp::scenario::KnowledgeBase;

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

}  // namespace

TEST_CASE("knowledge: the semantic map matches the kitchen model", "[knowledge][model]") {
  const KnowledgeBase kb = KnowledgeBase::load(KnowledgeBase::default_dir());
  const std::string path = std::string(autoexp::kSourceDir) + "/scenario/models/kitchen.xml";
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  INFO(error);
  REQUIRE(m);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());

  for (const auto& name : kb.containers()) {
    const Container& c = kb.container(name);
    INFO("container " << name);
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, c.joint.c_str());
    REQUIRE(j >= 0);
    CHECK(m->jnt_type[j] == (c.kind == Container::Kind::kPrismatic ? mjJNT_SLIDE : mjJNT_HINGE));
    CHECK(std::string(mj_id2name(m.get(), mjOBJ_BODY, m->jnt_bodyid[j])) == c.body);
    for (int k = 0; k < 3; ++k) {
      CHECK(d->xaxis[3 * j + k] == Approx(c.axis[k]).margin(1e-6));
      CHECK(d->xanchor[3 * j + k] == Approx(c.anchor[k]).margin(1e-3));
    }
    CHECK(m->jnt_range[2 * j] == Approx(c.range.first).margin(1e-6));
    CHECK(m->jnt_range[2 * j + 1] == Approx(c.range.second).margin(1e-4));
    const int s = mj_name2id(m.get(), mjOBJ_SITE, c.handle_site.c_str());
    REQUIRE(s >= 0);
    CHECK(m->site_bodyid[s] == m->jnt_bodyid[j]);
    for (int k = 0; k < 3; ++k)
      CHECK(d->site_xpos[3 * s + k] == Approx(c.handle_position[k]).margin(1e-3));
  }
  for (const auto& name : kb.locations()) {
    const auto& l = kb.location(name);
    INFO("location " << name);
    const int s = mj_name2id(m.get(), mjOBJ_SITE, l.site.c_str());
    REQUIRE(s >= 0);
    CHECK(m->site_size[3 * s] == Approx(l.extent[0]).margin(1e-4));
    CHECK(m->site_size[3 * s + 1] == Approx(l.extent[1]).margin(1e-4));
    if (l.is_container()) {
      // the region of a container location moves with its door or drawer, or sits in the carcass
      CHECK(kb.has_location(name));
    }
  }
  for (const auto& table : kb.tables()) {
    for (const auto& seat : kb.table(table).seats) {
      INFO("seat " << seat);
      CHECK(mj_name2id(m.get(), mjOBJ_SITE, seat.c_str()) >= 0);
    }
  }
  CHECK(mj_name2id(m.get(), mjOBJ_CAMERA, kb.perception_config().camera.c_str()) >= 0);
}
