// Tests of scenario/knowledge/knowledge.h: Tables 1.1, 1.2 and 7.1, residence, containers,
// grasps, and precise errors for bad knowledge files.
#include "scenario/knowledge/knowledge.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using autoexp::scenario::KnowledgeBase;
using autoexp::scenario::KnowledgeError;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

/// A copy of the knowledge directory in a fresh temporary directory.
fs::path copy_knowledge(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("autoexp_knowledge_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(KnowledgeBase::default_dir())) {
    if (entry.path().extension() == ".yaml") fs::copy(entry.path(), dir / entry.path().filename());
  }
  return dir;
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto pos = s.find(from);
  REQUIRE(pos != std::string::npos);
  s.replace(pos, from.size(), to);
  std::ofstream(file) << s;
}

std::string load_error(const fs::path& dir) {
  try {
    KnowledgeBase::load(dir);
  } catch (const KnowledgeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("knowledge: meal preferences are those of thesis Table 1.1a", "[knowledge]") {
  CHECK(kb().day_type("wednesday") == "workday");
  CHECK(kb().day_type("sunday") == "weekend");
  CHECK(kb().preference("mary", "wednesday", "breakfast").dishes ==
        std::vector<std::string>{"bread", "coffee"});
  CHECK(kb().preference("tim", "tuesday", "lunch").eats_out);
  CHECK(kb().preference("tim", "saturday", "lunch").dishes == std::vector<std::string>{"fish"});
  CHECK(kb().preference("mary", "sunday", "breakfast").dishes ==
        std::vector<std::string>{"muesli", "tea"});
  CHECK(kb().preference("mary", "monday", "lunch").dishes == std::vector<std::string>{"soup"});
  CHECK_THROWS_AS(kb().preference("bob", "monday", "lunch"), std::out_of_range);
  CHECK_THROWS_AS(kb().day_type("someday"), std::out_of_range);
}

TEST_CASE("knowledge: tableware per dish is thesis Table 1.1b", "[knowledge]") {
  CHECK(kb().tableware("muesli") ==
        std::vector<std::string>{"bowl", "spoon", "muesli_box", "milk_box"});
  CHECK(kb().tableware("bread") == std::vector<std::string>{"plate", "butter_knife"});
  CHECK(kb().tableware("fish") == std::vector<std::string>{"plate", "fish_knife"});
  CHECK(kb().tableware("coffee") == std::vector<std::string>{"cup"});
  CHECK(kb().tableware("soup") == std::vector<std::string>{"bowl", "spoon"});
  CHECK(kb().objects_for("tim", "monday", "lunch").empty());  // eats out
  CHECK(kb().objects_for("tim", "monday", "breakfast") ==
        std::vector<std::string>{"bowl", "spoon", "muesli_box", "milk_box", "cup"});
}

TEST_CASE("knowledge: Mary's Wednesday breakfast gives the places of thesis Table 7.1",
          "[knowledge]") {
  const auto objects = kb().objects_for("mary", "wednesday", "breakfast");
  REQUIRE(objects == std::vector<std::string>{"plate", "butter_knife", "cup"});
  CHECK(kb().seat_places("plate") == std::vector<std::string>{"center"});
  CHECK(kb().seat_places("butter_knife") == std::vector<std::string>{"left"});
  CHECK(kb().seat_places("cup") == std::vector<std::string>{"right", "behind"});
  // the cup's centre goes right of (negative y) and behind (positive x) the seat centre
  const auto [x, y] = kb().seat_region_box(kb().seat_places("cup"));
  CHECK(x.first > 0.05);
  CHECK(y.second < -0.1);
  const auto [kx, ky] = kb().seat_region_box({"left"});
  CHECK(ky.first > 0.1);
  CHECK(kx.first < 0.0);
  CHECK(kx.second > 0.0);
  CHECK(kb().goes_anywhere("milk_box"));
  CHECK_FALSE(kb().goes_anywhere("cup"));
  CHECK_THROWS_AS(kb().seat_region_box({"left", "right"}), std::invalid_argument);
  CHECK_THROWS_AS(kb().seat_region_box({"upstairs"}), std::out_of_range);
}

TEST_CASE("knowledge: possible residence locations come in priority order", "[knowledge]") {
  // perishable items reside in the fridge (category rule)
  const auto milk = kb().possible_residence_locations("milk_box");
  REQUIRE(milk.size() >= 3);
  CHECK(milk[0].location == "fridge_middle_shelf");
  CHECK(milk[0].prior == Approx(0.6));
  CHECK(kb().location(milk[1].location).container == "fridge");
  // the type's own entry wins over its category
  const auto cup = kb().usual_locations("cup");
  REQUIRE(cup.size() == 3);
  CHECK(cup[1].location == "sink_area");
  // cutlery from its category, then unusual places the spoon fits in
  const auto spoon = kb().possible_residence_locations("spoon");
  CHECK(spoon[0].location == "drawer_sink_top");
  CHECK(spoon.size() > kb().usual_locations("spoon").size());
  CHECK(spoon.back().prior == Approx(kb().unusual_prior()));
  // a 28 cm muesli box never goes into the shallow drawer
  CHECK_FALSE(kb().fits("muesli_box", "drawer_sink_top"));
  CHECK(kb().fits("muesli_box", "cupboard_bottom_shelf"));
  for (const auto& e : kb().possible_residence_locations("muesli_box")) {
    CHECK(e.location != "drawer_sink_top");
  }
  CHECK(kb().is_usual_location("plate", "cupboard_top_shelf"));
  CHECK_FALSE(kb().is_usual_location("plate", "fridge_top_shelf"));
}

TEST_CASE("knowledge: containers say how they open", "[knowledge]") {
  const auto& drawer = kb().container("drawer_sink_top");
  CHECK(drawer.kind == autoexp::scenario::Container::Kind::kPrismatic);
  CHECK(drawer.joint == "drawer_sink_top_joint");
  CHECK(drawer.degree(0.17) == Approx(0.5));
  CHECK(drawer.joint_value(1.0) == Approx(0.34));
  const auto& fridge = kb().container("fridge");
  CHECK(fridge.kind == autoexp::scenario::Container::Kind::kRevolute);
  CHECK(kb().container_of("fridge_middle_shelf") == &fridge);
  CHECK(kb().container_of("sink_area") == nullptr);
  CHECK(kb().container("dishwasher").axis[0] == Approx(1.0));
  // Cam hinges: the fridge and cupboard doors pull themselves shut; drawers do not.
  CHECK(fridge.self_closing_degree == Approx(0.15));
  CHECK(fridge.self_closing_torque > 0);
  CHECK(kb().container("cupboard").self_closing_degree > 0);
  CHECK(drawer.self_closing_degree == 0);
  CHECK(kb().table("meal_table").seats.size() == 2);
  CHECK(kb().seat_number("mary") == 1);
}

TEST_CASE("knowledge: object types carry properties and grasps", "[knowledge]") {
  const auto& cup = kb().object_type("cup");
  CHECK(cup.label == "Cup");
  CHECK(cup.category == "tableware");
  CHECK(cup.color_name == "blue");
  CHECK(cup.mass == Approx(0.25));
  CHECK(kb().grasps("cup").size() >= 3);
  CHECK(&kb().object_type_by_label("ButterKnife") == &kb().object_type("butter_knife"));
  CHECK(kb().object_type("milk_box").shared);
  for (const auto& name : kb().object_types()) {
    for (const auto& g : kb().grasps(name)) CHECK(g.width <= 0.08);
  }
}

TEST_CASE("knowledge: the sampler states the thesis's rules", "[knowledge]") {
  const auto& s = kb().sampler_rules();
  CHECK(s.meet_probability_workday == Approx(0.2));
  CHECK(s.meet_probability_weekend == Approx(0.5));
  REQUIRE(s.never_together.size() == 1);
  CHECK(s.never_together[0] == std::make_pair(std::string("workday"), std::string("lunch")));
}

TEST_CASE("knowledge: bad knowledge files are reported with file, line and column", "[knowledge]") {
  SECTION("unknown field") {
    const auto dir = copy_knowledge("unknown_field");
    replace_in(dir / "objects.yaml", "    shape: cylinder\n", "    shape: cylinder\n    shap: x\n");
    const std::string error = load_error(dir);
    CHECK(error.find("objects.yaml:") != std::string::npos);
    CHECK(error.find("unknown field 'shap'") != std::string::npos);
  }
  SECTION("wrong type with line and column") {
    const auto dir = copy_knowledge("wrong_type");
    replace_in(dir / "perception.yaml", "false-negative-rate: 0.05", "false-negative-rate: often");
    const std::string error = load_error(dir);
    CHECK(error.find("perception.yaml:") != std::string::npos);
    CHECK(error.find("'often' is not a number") != std::string::npos);
  }
  SECTION("unknown name across files") {
    const auto dir = copy_knowledge("cross");
    replace_in(dir / "meals.yaml", "coffee: [cup]", "coffee: [mug]");
    const std::string error = load_error(dir);
    CHECK(error.find("meals.yaml:") != std::string::npos);
    CHECK(error.find("unknown object type 'mug'") != std::string::npos);
  }
  SECTION("priors that do not sum to one") {
    const auto dir = copy_knowledge("priors");
    replace_in(dir / "residence.yaml", "{location: cupboard_top_shelf, prior: 0.3}",
               "{location: cupboard_top_shelf, prior: 0.4}");
    CHECK(load_error(dir).find("sum to") != std::string::npos);
  }
  SECTION("a drawer that closes itself") {
    const auto dir = copy_knowledge("self_closing_drawer");
    replace_in(dir / "furniture.yaml", "    joint: drawer_sink_top_joint\n",
               "    joint: drawer_sink_top_joint\n    self-closing: {below: 0.1, torque: 2}\n");
    const std::string error = load_error(dir);
    CHECK(error.find("furniture.yaml:") != std::string::npos);
    CHECK(error.find("self-closing applies to revolute doors") != std::string::npos);
  }
  SECTION("YAML syntax error") {
    const auto dir = copy_knowledge("syntax");
    replace_in(dir / "persons.yaml", "persons:", "persons: [");
    CHECK(load_error(dir).find("persons.yaml:") != std::string::npos);
  }
  SECTION("missing file") {
    const auto dir = copy_knowledge("missing");
    fs::remove(dir / "scene.yaml");
    CHECK(load_error(dir).find("scene.yaml") != std::string::npos);
  }
}
