// Tests of PDDL action learning (learners/pddl_domain.h, thesis 5.7): the fetch example's
// primitives composed into a constructed fetch action, and the built-in primitive library.
#include <catch2/catch.hpp>

#include "learners/experience_source.h"
#include "learners/generalized_task_tree.h"
#include "learners/pddl_domain.h"
#include "tests/learners/experience/experience_archives.h"

using namespace autoexp::learners;

TEST_CASE("fetch is constructed from find, approach and grasp") {
  test::ScratchDir dir;
  test::write_fetch_archive(dir / "fetch.db", 40, 3);
  const auto tree = GeneralizedTaskTree::build(load_experience((dir / "fetch.db").string(), {}));
  const auto primitives = PddlPrimitives::from_json(nlohmann::json::parse(R"json({
    "format": "autoexp-pddl-primitives", "version": 1,
    "types": {"?obj": "object", "?loc": "location"},
    "primitives": [
      {"task": "Search", "parameters": ["?obj", "?loc"], "precondition": [],
       "effect": ["(object-at ?obj ?loc)"]},
      {"task": "Approach", "parameters": ["?loc"], "precondition": ["(reachable ?loc)"],
       "effect": ["(robot-at ?loc)"]},
      {"task": "Grasp", "parameters": ["?obj", "?loc"],
       "precondition": ["(robot-at ?loc)", "(object-at ?obj ?loc)", "(hand-free)"],
       "effect": ["(in-hand ?obj)", "(not (hand-free))"]}]})json"));
  const PddlDomain d = learn_pddl_domain(tree, primitives, "fetching");
  REQUIRE(d.actions.size() == 4);
  const PddlAction& fetch = d.actions.back();
  CHECK(fetch.name == "fetch");
  CHECK_FALSE(fetch.primitive);
  CHECK(fetch.steps == std::vector<std::string>{"search", "approach", "grasp"});
  CHECK(fetch.parameters == std::vector<std::string>{"?loc", "?obj"});
  // Only what no earlier step establishes is required.
  CHECK(fetch.precondition == std::vector<std::string>{"(reachable ?loc)", "(hand-free)"});
  CHECK(fetch.effect == std::vector<std::string>{"(not (hand-free))", "(in-hand ?obj)",
                                                 "(object-at ?obj ?loc)", "(robot-at ?loc)"});
  const std::string text = d.to_pddl();
  CHECK_THAT(text, Catch::Contains("(define (domain fetching)"));
  CHECK_THAT(text,
             Catch::Contains("(:action fetch\n    :parameters (?loc - location ?obj - object)"));
  CHECK_THAT(text, Catch::Contains("(robot-at ?loc - location)"));
  CHECK_THAT(text,
             Catch::Contains("; constructed from Fetch (40 contexts): search approach grasp"));
}

TEST_CASE("the built-in primitives load; bad libraries are named") {
  const PddlPrimitives p = PddlPrimitives::builtin();
  CHECK(p.actions.count("Navigate") == 1);
  CHECK(p.actions.count("PuttingDownAnObject") == 1);
  CHECK(p.actions.at("ClosingAContainer").name == "closing-a-container");
  CHECK(p.actions.at("PuttingDownAnObject").name == "putting-down-an-object");
  CHECK_THROWS_WITH(PddlPrimitives::from_json({{"format", "x"}}), Catch::Contains("format"));
  const auto bad = nlohmann::json::parse(R"json({
    "format": "autoexp-pddl-primitives", "types": {},
    "primitives": [{"task": "A", "parameters": ["?x"]}]})json");
  CHECK_THROWS_WITH(PddlPrimitives::from_json(bad),
                    Catch::Contains("primitives[0]: untyped parameter ?x"));
}
