// Tests of learners/failure_taxonomy_learning.h: the episodes' recorded failure taxonomies
// merged by node path, and strategies mapped where the evidence decides (the best of several,
// "escalate" where nothing recovers, nothing where too little was seen).
#include "learners/failure_taxonomy_learning.h"
#include "learners/proportion_interval.h"

#include <catch2/catch.hpp>

#include <string>

using namespace autoexp::learners;
using nlohmann::json;

namespace {

// One recorded taxonomy: root → InspectingLocation → PerceivingObjects → ObjectNotFound →
// {location, object-type}, the leaf with the given strategy counts (also on its ancestors,
// as the plans count them).
json recorded(const std::string& location, const json& strategies, long occurrences) {
  json nodes = json::array();
  const std::vector<std::pair<std::string, std::string>> path{
      {"root", "any failed task"},
      {"parent-task", "InspectingLocation"},
      {"failed-task", "PerceivingObjects"},
      {"failure", "ObjectNotFound"},
      {"details", json{{"location", location}, {"object-type", "cup"}}.dump()}};
  for (std::size_t i = 0; i < path.size(); ++i) {
    nodes.push_back({{"id", i},
                     {"parent", static_cast<int>(i) - 1},
                     {"level", path[i].first},
                     {"value", path[i].second},
                     {"strategy", nullptr},
                     {"occurrences", occurrences},
                     {"strategies", strategies}});
  }
  return {{"format", "autoexp-failure-taxonomy"}, {"version", 1}, {"nodes", nodes}};
}

void add_memory(ExperienceSet& set, const json& taxonomy) {
  SourceEpisode e;
  e.em_episode_id = static_cast<std::int64_t>(set.episodes.size()) + 1;
  set.episodes.push_back(e);
  autoexp::recorder::EpisodeData m;
  m.metadata.emplace_back("failure-taxonomy", taxonomy.dump());
  set.memories.push_back(std::move(m));
}

json node_at(const json& taxonomy, const std::string& level, const std::string& value) {
  for (const auto& n : taxonomy.at("nodes"))
    if (n.at("level") == level && n.at("value") == value) return n;
  FAIL("no node " << level << " " << value);
  return {};
}

std::string details(const std::string& location) {
  return json{{"location", location}, {"object-type", "cup"}}.dump();
}

// Strategy counts; `escalated` < 0: a memory recorded before "escalated" was.
json tried(long t, long r, long repeated = 0, long escalated = -1) {
  json c = {{"tried", t}, {"recovered", r}, {"repeated", repeated}};
  if (escalated >= 0) c["escalated"] = escalated;
  return c;
}

}  // namespace

TEST_CASE("learned failure handling: taxonomies merge by node path and counts add up") {
  ExperienceSet set;
  add_memory(set, recorded("sink_area", {{"look-again", tried(4, 0)}}, 4));
  add_memory(set, recorded("sink_area", {{"look-again", tried(3, 0)}}, 3));
  add_memory(set, recorded("island_left", {{"look-again", tried(2, 1)}}, 2));
  const json t = learn_failure_taxonomy(set);
  CHECK(t.at("format") == "autoexp-failure-taxonomy");
  // One root, one path down to ObjectNotFound, two details leaves.
  CHECK(t.at("nodes").size() == 6);
  CHECK(node_at(t, "failure", "ObjectNotFound").at("occurrences") == 9);
  const json sink = node_at(t, "details", details("sink_area"));
  CHECK(sink.at("strategies").at("look-again") == tried(7, 0, 0, 0));
  // Ids in order, parents earlier (the plans' loader insists).
  for (std::size_t i = 0; i < t.at("nodes").size(); ++i) {
    CHECK(t.at("nodes")[i].at("id") == i);
    if (i > 0) CHECK(t.at("nodes")[i].at("parent").get<long>() < static_cast<long>(i));
  }
  // Same input, same output.
  CHECK(learn_failure_taxonomy(set).dump() == t.dump());
}

TEST_CASE("learned failure handling: futile retries escalate, the better of two is chosen") {
  ExperienceSet set;
  // Looking again at the sink never found the cup in 7 tries, each failing the same way:
  // escalate there at once.
  add_memory(set, recorded("sink_area", {{"look-again", tried(7, 0, 7)}}, 7));
  // Moving on from the counter never ended in success either, but it moved on (the next
  // failure was elsewhere): escalating would end the search, so nothing is mapped.
  add_memory(set, recorded("sink_counter_left", {{"next-location", tried(9, 0, 0)}}, 9));
  // Too little evidence at the island: the plan's handlers keep deciding.
  add_memory(set, recorded("island_left", {{"look-again", tried(3, 0)}}, 3));
  // Two strategies tried often enough at the drawer: the one that recovered more.
  add_memory(set, recorded("drawer_sink_top",
                           {{"look-again", tried(8, 1)}, {"look-from-here", tried(8, 5)}}, 16));
  // Futile, but an alternative was hardly tried: explore it before giving up.
  add_memory(set, recorded("cupboard",
                           {{"look-again", tried(9, 0)}, {"look-from-here", tried(1, 0)}}, 10));
  // One strategy that works: nothing to choose, nothing mapped.
  add_memory(set, recorded("fridge", {{"look-again", tried(10, 6)}}, 10));
  const json t = learn_failure_taxonomy(set);
  CHECK(node_at(t, "details", details("sink_area")).at("strategy") == "escalate");
  CHECK(node_at(t, "details", details("island_left")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("sink_counter_left")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("drawer_sink_top")).at("strategy") == "look-from-here");
  CHECK(node_at(t, "details", details("cupboard")).at("strategy") == "look-from-here");
  CHECK(node_at(t, "details", details("fridge")).at("strategy").is_null());
  // Only the specific leaves are mapped; an unseen place falls back to the plan's handlers.
  CHECK(node_at(t, "failure", "ObjectNotFound").at("strategy").is_null());

  SECTION("a stricter threshold needs more evidence") {
    TaxonomyLearningOptions strict;
    strict.min_tries = 8;
    const json s = learn_failure_taxonomy(set, strict);
    CHECK(node_at(s, "details", details("sink_area")).at("strategy").is_null());
  }
}

TEST_CASE("learned failure handling: a retry after which the failure always left anyway escalates",
          "[escalated]") {
  ExperienceSet set;
  // Another milk box was looked for in 16 episodes; the search failed elsewhere each time
  // (not a repeat) and the failure left the construct every time: escalate at once.
  add_memory(set, recorded("fridge", {{"other-instance", tried(16, 0, 2, 16)}}, 16));
  // The same in 10 episodes is too little evidence to close that way out (its one-sided 95 %
  // bound is 0.21), even though every retry repeated the failure.
  add_memory(set, recorded("fridge_top_shelf", {{"other-instance", tried(10, 0, 6, 10)}}, 10));
  // Another plate after the first one's carry failed: 2 rescues in 30 (bound 0.18) are kept.
  add_memory(set, recorded("counter_top", {{"other-instance", tried(30, 2, 2, 28)}}, 30));
  // Survived once in 40 (bound 0.10) without a rescue (the task was given up): escalate.
  add_memory(set, recorded("sink_area_left", {{"other-instance", tried(40, 0, 2, 39)}}, 40));
  // Looking again found the plate once in 80: rare, but a rescue the parent's search of the
  // rest of the kitchen would lose; kept although the construct survived 1 in 80 (bound 0.06).
  add_memory(set, recorded("drawer_sink_top", {{"look-again", tried(80, 1, 40, 79)}}, 80));
  // Moving on from the counter did not recover at once, but the search found the object
  // later in 7 of 9 cases: nothing mapped.
  add_memory(set, recorded("sink_counter_left", {{"next-location", tried(9, 0, 0, 2)}}, 9));
  // Once in ten the construct survived: too much to give up.
  add_memory(set, recorded("sink_area", {{"other-instance", tried(10, 0, 1, 9)}}, 10));
  // Memories that did not record escalations: only the repetition rule decides.
  add_memory(set, recorded("island_left", {{"other-instance", tried(10, 0, 2)}}, 10));
  // Half of the tries recorded: not enough evidence of escalation.
  add_memory(set, recorded("meal_table", {{"other-instance", tried(4, 0, 0, 4)}}, 4));
  add_memory(set, recorded("meal_table", {{"other-instance", tried(4, 0, 0)}}, 4));
  // Closing the containers and trying once more repeated the failure half of the time, but
  // the construct then gave the task up every time: escalating would end the whole table.
  add_memory(set, recorded("island_right", {{"close-containers", tried(8, 0, 4, 0)}}, 8));
  const json t = learn_failure_taxonomy(set);
  CHECK(node_at(t, "details", details("island_right")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("fridge")).at("strategy") == "escalate");
  CHECK(node_at(t, "details", details("fridge")).at("strategies").at("other-instance") ==
        tried(16, 0, 2, 16));
  CHECK(node_at(t, "details", details("fridge_top_shelf")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("counter_top")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("sink_area_left")).at("strategy") == "escalate");
  CHECK(node_at(t, "details", details("drawer_sink_top")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("sink_counter_left")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("sink_area")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("island_left")).at("strategy").is_null());
  CHECK(node_at(t, "details", details("meal_table")).at("strategy").is_null());
}

TEST_CASE("learned failure handling: a malformed recorded taxonomy names its episode") {
  ExperienceSet set;
  add_memory(set, recorded("sink_area", {{"look-again", tried(7, 0)}}, 7));
  json bad = recorded("sink_area", {{"look-again", tried(7, 0)}}, 7);
  bad["nodes"][2]["parent"] = 9;
  add_memory(set, bad);
  CHECK_THROWS_WITH(learn_failure_taxonomy(set), Catch::Contains("episode 2") &&
                                                     Catch::Contains("nodes[2]") &&
                                                     Catch::Contains("parent"));
  // Memories without a recorded taxonomy (imported from the thesis tools) are skipped.
  ExperienceSet plain;
  plain.episodes.push_back({});
  plain.memories.emplace_back();
  CHECK(learn_failure_taxonomy(plain).at("nodes").size() == 1);
}

TEST_CASE("learned failure handling: the Wilson interval of a proportion") {
  // Reference values (Wilson 1927; e.g. R's prop.test without continuity correction).
  const auto [lo, hi] = wilson_interval(2, 30);
  CHECK(lo == Approx(0.01847).margin(1e-4));
  CHECK(hi == Approx(0.21324).margin(1e-4));
  CHECK(wilson_interval(0, 16, kZ95OneSided).first == 0.0);
  CHECK(wilson_interval(0, 16, kZ95OneSided).second ==
        Approx(2.7055 / (16 + 2.7055)).epsilon(1e-3));
  CHECK(wilson_interval(5, 5).second == 1.0);
  CHECK(wilson_interval(0, 0) == std::pair<double, double>{0.0, 1.0});
}
