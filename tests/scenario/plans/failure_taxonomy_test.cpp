// The global failure taxonomy: matching, strategy lookup through parents, counting, merge and
// its JSON persistence with precise errors.
#include <catch2/catch.hpp>

#include <fstream>

#include "scenario/plans/failure_taxonomy.h"
#include "test_episode.h"

namespace autoexp::scenario::plans {
namespace {

TEST_CASE("taxonomy: failures add leaves once and count on their whole path", "[taxonomy]") {
  FailureTaxonomy t;
  const nlohmann::json details{{"arm", "left"}, {"object-type", "cup"}, {"message", "ignored"}};
  const int a = t.observe("FetchingAnObject", "FindingObjects", "ObjectNotFound", details);
  const int b = t.observe("FetchingAnObject", "FindingObjects", "ObjectNotFound", details);
  CHECK(a == b);
  CHECK(t.nodes().size() == 5);
  CHECK(t.node(a).level == "details");
  CHECK(t.node(a).value == R"({"arm":"left","object-type":"cup"})");
  CHECK(t.node(0).occurrences == 2);
  const int other = t.observe("FetchingAnObject", "PickingUpAnObject", "ManipulationFailed", {});
  CHECK(t.nodes().size() == 8);
  CHECK(t.node(t.find("FetchingAnObject")).occurrences == 3);
  CHECK(t.node(other).value == "{}");
  CHECK(t.find("FetchingAnObject", "FindingObjects", "ObjectNotFound", details) == a);
  CHECK(t.find("PlacingAnObject") == -1);
}

TEST_CASE("taxonomy: a strategy is looked up at the node, else at its parents", "[taxonomy]") {
  FailureTaxonomy t;
  const int leaf =
      t.observe("FetchingAnObject", "FindingObjects", "ObjectNotFound", {{"object-type", "cup"}});
  CHECK_FALSE(t.strategy_for(leaf));
  t.set_strategy(t.find("FetchingAnObject"), "reparametrize-object");
  CHECK(t.strategy_for(leaf) == "reparametrize-object");
  t.set_strategy(leaf, "next-location");
  CHECK(t.strategy_for(leaf) == "next-location");
  t.record_try(leaf, "next-location");
  t.record_recovery(leaf, "next-location");
  CHECK(t.node(0).strategies.at("next-location").recovered == 1);
}

TEST_CASE("taxonomy: cleared counts keep the nodes and their strategies", "[taxonomy]") {
  FailureTaxonomy t;
  const int leaf = t.observe("InspectingLocation", "PerceivingObjects", "ObjectNotFound",
                             {{"location", "sink_area"}, {"object-type", "cup"}});
  t.set_strategy(leaf, "escalate");
  t.record_try(leaf, "look-again");
  t.clear_counts();
  CHECK(t.nodes().size() == 5);
  CHECK(t.strategy_for(leaf) == "escalate");
  for (const auto& n : t.nodes()) {
    CHECK(n.occurrences == 0);
    CHECK(n.strategies.empty());
  }
}

TEST_CASE("taxonomy: JSON round trip, merge, and errors naming the field", "[taxonomy]") {
  FailureTaxonomy t;
  const int leaf = t.observe("PlacingAnObject", "PuttingDownAnObject", "NoPlacementPose",
                             {{"location", "meal_table"}});
  t.set_strategy(leaf, "next-placement");
  t.record_try(leaf, "next-placement");
  t.record_escalation(leaf, "next-placement");
  const FailureTaxonomy back = FailureTaxonomy::from_json(t.to_json());
  CHECK(back.to_json() == t.to_json());
  CHECK(back.node(leaf).strategies.at("next-placement").escalated == 1);
  FailureTaxonomy merged;
  merged.observe("SettingATable", "FetchAndPlace", "ObjectUnavailable", {});
  merged.merge(t);
  merged.merge(t);
  const int m = merged.find("PlacingAnObject", "PuttingDownAnObject", "NoPlacementPose",
                            {{"location", "meal_table"}});
  REQUIRE(m > 0);
  CHECK(merged.node(m).occurrences == 2);
  CHECK(merged.node(m).strategies.at("next-placement").tried == 2);
  CHECK(merged.node(m).strategies.at("next-placement").escalated == 2);
  CHECK(merged.strategy_for(m) == "next-placement");

  nlohmann::json bad = t.to_json();
  bad["nodes"][2]["parent"] = 7;
  CHECK_THROWS_WITH(FailureTaxonomy::from_json(bad), Catch::Contains("nodes[2].parent"));
  bad = t.to_json();
  bad["nodes"][1]["level"] = "failure";
  CHECK_THROWS_WITH(FailureTaxonomy::from_json(bad), Catch::Contains("nodes[1].level"));
  bad = t.to_json();
  bad["nodes"][4]["strategies"]["next-placement"]["escalated"] = "often";
  CHECK_THROWS_WITH(FailureTaxonomy::from_json(bad),
                    Catch::Contains("nodes[4].strategies.next-placement.escalated"));
  bad = t.to_json();
  bad["format"] = "other";
  CHECK_THROWS_WITH(FailureTaxonomy::from_json(bad), Catch::Contains("format"));

  test::TempDir dir("taxonomy");
  const auto file = dir.path() / "failure_taxonomy.json";
  t.save(file);
  CHECK(FailureTaxonomy::load(file).to_json() == t.to_json());
  std::ofstream(dir.path() / "broken.json") << "{ nope";
  CHECK_THROWS_WITH(FailureTaxonomy::load(dir.path() / "broken.json"),
                    Catch::Contains("broken.json"));
}

}  // namespace
}  // namespace autoexp::scenario::plans
