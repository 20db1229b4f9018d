// The plan language on a real recorder: recorded plans, failures by class, retries,
// escalation, clean-up, contextual constraints, designators and lazy sequences.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scenario/plans/failure_handling.h"
#include "scenario/plans/lazy.h"
#include "scenario/plans/plan.h"
#include "test_episode.h"

namespace autoexp::scenario::plans {
namespace {

using recorder::ParameterKind;
using test::count_contexts;
using test::find_context;
using test::find_parameter;

// Plans of a small domain, declared like the table-setting ones.
const Plan<int(int, const std::string&)> grasp_plan{
    "Grasping", {"attempt", "arm"}, [](int attempt, const std::string& arm) {
      rtp("arm", arm);
      if (attempt < 2) {
        throw ManipulationFailed("fingers missed", {{"arm", arm}, {"object-type", "cup"}});
      }
      return attempt * 10;
    }};

const Plan<std::string()> valid_arm_reader{"ReadingContext", {}, [] {
                                             const nlohmann::json* arms =
                                                 context_constraint("valid-arms");
                                             return arms ? arms->dump() : std::string("none");
                                           }};

TEST_CASE("plans: a plan call is a recorded context with arguments, RTPs and result", "[plans]") {
  test::RecordedEpisode episode("record");
  PlanRuntime runtime(&episode.recorder());
  PlanRuntime::Activation active(runtime);
  const Plan<int(int)> outer{"Outer", {"n"}, [](int n) { return grasp_plan(n, "left") + 1; }};
  CHECK(outer(3) == 31);
  const auto data = episode.finish();
  REQUIRE(data.contexts.size() == 2);
  const auto* o = find_context(data, "Outer");
  const auto* g = find_context(data, "Grasping");
  REQUIRE(o);
  REQUIRE(g);
  CHECK(g->parent_id == o->id);
  CHECK(*o->success);
  CHECK(*g->success);
  const auto* n = find_parameter(data, o->id, "n");
  REQUIRE(n);
  CHECK(n->kind == ParameterKind::kArgument);
  CHECK(std::get<double>(n->value) == 3);
  CHECK(std::get<std::string>(find_parameter(data, g->id, "arm")->value) == "left");
  // the argument "arm" and then the RTP "arm" of the same context
  std::vector<ParameterKind> arm_kinds;
  for (const auto& p : data.parameters) {
    if (p.context_id == g->id && p.name == "arm") arm_kinds.push_back(p.kind);
  }
  CHECK(arm_kinds == std::vector<ParameterKind>{ParameterKind::kArgument, ParameterKind::kRtp});
  CHECK(std::get<double>(find_parameter(data, o->id, "result")->value) == 31);
}

TEST_CASE("plans: a failure is recorded where it was thrown and fails every plan it leaves",
          "[plans]") {
  test::RecordedEpisode episode("failure");
  PlanRuntime runtime(&episode.recorder());
  PlanRuntime::Activation active(runtime);
  const Plan<void()> outer{"Outer", {}, [] { grasp_plan(0, "right"); }};
  try {
    outer();
    FAIL("expected a failure");
  } catch (const ManipulationFailure& f) {
    CHECK(f.failure_class() == "ManipulationFailed");
    CHECK(f.keyword() == "manipulation-failed");
    CHECK(f.thrown_in() == "Grasping");
    CHECK(f.via() == "Outer");
    CHECK(f.category() == FailureCategory::kOutcomeDiffers);
  }
  const auto data = episode.finish();
  REQUIRE(data.failures.size() == 1);
  CHECK(data.failures[0].failure_class == "ManipulationFailed");
  CHECK(data.failures[0].context_id == find_context(data, "Grasping")->id);
  CHECK_FALSE(*find_context(data, "Grasping")->success);
  CHECK_FALSE(*find_context(data, "Outer")->success);
  CHECK(find_context(data, "Outer")->failure_class == "ManipulationFailed");
}

TEST_CASE("plans: retry counters retry a failing body, then escalate to the parent", "[plans]") {
  test::RecordedEpisode episode("retry");
  PlanRuntime runtime(&episode.recorder());
  PlanRuntime::Activation active(runtime);
  SECTION("recovers within the retries") {
    int attempt = 0;
    const Plan<int()> fetch{"Fetching", {}, [&] {
                              RetryCounter retries(2);
                              return with_failure_handling(
                                  [&] { return grasp_plan(attempt, "left"); },
                                  on<ManipulationFailure>("retry", [&](const auto&) {
                                    ++attempt;
                                    return retries.do_retry();
                                  }));
                            }};
    CHECK(fetch() == 20);
    const auto data = episode.finish();
    CHECK(count_contexts(data, "Grasping") == 3);
    CHECK(count_contexts(data, "WithFailureHandling") == 1);
    const auto* wfh = find_context(data, "WithFailureHandling");
    CHECK(*wfh->success);
    CHECK(*find_context(data, "Fetching")->success);
    CHECK(data.failures.size() == 2);
    int caught = 0;
    for (const auto& h : data.failure_handling) {
      CHECK(h.context_id == wfh->id);
      caught += h.action == recorder::FailureAction::kCaught;
    }
    CHECK(caught == 2);
    CHECK(std::get<double>(find_parameter(data, wfh->id, "attempts")->value) == 3);
    // taxonomy: Fetching / Grasping / ManipulationFailed / {arm, object-type}
    const int node = runtime.taxonomy().find("Fetching", "Grasping", "ManipulationFailed",
                                             {{"arm", "left"}, {"object-type", "cup"}});
    REQUIRE(node > 0);
    CHECK(runtime.taxonomy().node(node).occurrences == 2);
    CHECK(runtime.taxonomy().node(node).strategies.at("retry").tried == 2);
    CHECK(runtime.taxonomy().node(node).strategies.at("retry").recovered == 1);
  }
  SECTION("escalates when the counter is used up") {
    const Plan<int()> fetch{
        "Fetching", {}, [&] {
          RetryCounter retries(1);
          return with_failure_handling(
              [&] { return grasp_plan(0, "left"); },
              on<ManipulationFailure>("retry", [&](const auto&) { return retries.do_retry(); }));
        }};
    CHECK_THROWS_AS(fetch(), ManipulationFailed);
    const auto data = episode.finish();
    CHECK(count_contexts(data, "Grasping") == 2);
    const auto* wfh = find_context(data, "WithFailureHandling");
    CHECK_FALSE(*wfh->success);
    CHECK(wfh->failure_class == "ManipulationFailed");
    CHECK(find_context(data, "Fetching")->failure_class == "ManipulationFailed");
    REQUIRE(data.failure_handling.size() == 3);  // caught, caught, rethrown
    CHECK(data.failure_handling.back().action == recorder::FailureAction::kRethrown);
  }
}

TEST_CASE("plans: handlers catch by class and let other classes pass", "[plans]") {
  PlanRuntime runtime;
  PlanRuntime::Activation active(runtime);
  int navigation_handled = 0;
  const auto lose = [] { throw ObjectLost("slipped", {{"arm", "left"}}); };
  CHECK_THROWS_AS(with_failure_handling(lose, on<NavigationFailure>("n",
                                                                    [&](const auto&) {
                                                                      ++navigation_handled;
                                                                      return Recovery::kRetry;
                                                                    })),
                  ObjectLost);
  CHECK(navigation_handled == 0);
  int manipulation_handled = 0;
  CHECK_THROWS_AS(with_failure_handling(lose, on<ManipulationFailure>("m",
                                                                      [&](const auto& f) {
                                                                        ++manipulation_handled;
                                                                        CHECK(f.failure_class() ==
                                                                              "ObjectLost");
                                                                        return Recovery::kEscalate;
                                                                      })),
                  ObjectLost);
  CHECK(manipulation_handled == 1);
}

TEST_CASE("plans: a strategy mapped in the taxonomy picks the handler, or escalates", "[plans]") {
  PlanRuntime runtime;
  PlanRuntime::Activation active(runtime);
  std::vector<std::string> used;
  const Plan<void()> parent{"Parent", {}, [&] {
                              int attempt = 0;
                              with_failure_handling(
                                  [&] { grasp_plan(attempt, "left"); },
                                  on<ManipulationFailure>("first",
                                                          [&](const auto&) {
                                                            used.push_back("first");
                                                            ++attempt;
                                                            return Recovery::kRetry;
                                                          }),
                                  on<ManipulationFailed>("second", [&](const auto&) {
                                    used.push_back("second");
                                    attempt += 2;
                                    return Recovery::kRetry;
                                  }));
                            }};
  parent();
  CHECK(used == std::vector<std::string>{"first", "first"});
  // Two tries; after the first the retry failed the same way again, after the second it
  // succeeded.
  const auto& stats = runtime.taxonomy()
                          .node(runtime.taxonomy().find("Parent", "Grasping", "ManipulationFailed"))
                          .strategies.at("first");
  CHECK(stats.tried == 2);
  CHECK(stats.repeated == 1);
  CHECK(stats.recovered == 1);
  CHECK(stats.escalated == 0);  // the construct ended in success
  // Map "second" onto the failure-class node: its details node inherits it.
  used.clear();
  runtime.taxonomy().set_strategy(
      runtime.taxonomy().find("Parent", "Grasping", "ManipulationFailed"), "second");
  parent();
  CHECK(used == std::vector<std::string>{"second"});
  // "escalate" at the parent-task node gives up at once.
  runtime.taxonomy().set_strategy(runtime.taxonomy().find("Parent"), "escalate");
  runtime.taxonomy().set_strategy(
      runtime.taxonomy().find("Parent", "Grasping", "ManipulationFailed"), "escalate");
  used.clear();
  CHECK_THROWS_AS(parent(), ManipulationFailed);
  CHECK(used.empty());
}

TEST_CASE("plans: the tries of a construct left by a failure count as escalated",
          "[plans][escalated]") {
  PlanRuntime runtime;
  PlanRuntime::Activation active(runtime);
  const Plan<void()> parent{"Parent", {}, [&] {
                              int attempt = 0;
                              RetryCounter once(1);
                              with_failure_handling(
                                  [&] { grasp_plan(attempt, "left"); },
                                  on<ManipulationFailed>("again", [&](const auto&) {
                                    return once.do_retry();  // one retry, then it escalates
                                  }));
                            }};
  CHECK_THROWS_AS(parent(), ManipulationFailed);
  const auto& stats = runtime.taxonomy()
                          .node(runtime.taxonomy().find("Parent", "Grasping", "ManipulationFailed"))
                          .strategies.at("again");
  // The retry is a try; the handler declining the second failure (its retry used up) is not.
  CHECK(stats.tried == 1);
  CHECK(stats.recovered == 0);
  CHECK(stats.escalated == 1);
  CHECK(stats.repeated == 1);
  // A failure no handler takes leaves the construct too.
  const Plan<void()> unhandled{
      "Unhandled", {}, [&] {
        int attempt = 0;
        with_failure_handling(
            [&] {
              if (attempt++ == 0) grasp_plan(0, "left");
              throw ObjectLost("slipped");
            },
            on<ManipulationFailed>("again", [&](const auto&) { return Recovery::kRetry; }));
      }};
  CHECK_THROWS_AS(unhandled(), ObjectLost);
  const auto& left =
      runtime.taxonomy()
          .node(runtime.taxonomy().find("Unhandled", "Grasping", "ManipulationFailed"))
          .strategies.at("again");
  CHECK(left.tried == 1);
  CHECK(left.escalated == 1);
}

TEST_CASE("plans: with_context constrains lower plans that never received the constraint",
          "[plans]") {
  PlanRuntime runtime;
  PlanRuntime::Activation active(runtime);
  CHECK(valid_arm_reader() == "none");
  with_context({{"valid-arms", {"left"}}, {"max-tilt", 0.3}}, [&] {
    CHECK(valid_arm_reader() == R"(["left"])");
    with_context({{"valid-arms", {"right"}}}, [&] {
      CHECK(valid_arm_reader() == R"(["right"])");
      REQUIRE(context_constraint("max-tilt"));
      CHECK(context_constraint("max-tilt")->get<double>() == 0.3);
    });
    CHECK(valid_arm_reader() == R"(["left"])");
    CHECK_THROWS(with_context({{"valid-arms", {"none"}}}, [] { throw ObjectLost("x"); }));
    CHECK(valid_arm_reader() == R"(["left"])");
  });
  CHECK(valid_arm_reader() == "none");
}

TEST_CASE("plans: an abandoned plan runs its clean-up routines, a finished one does not",
          "[plans]") {
  test::RecordedEpisode episode("cleanup");
  PlanRuntime runtime(&episode.recorder());
  PlanRuntime::Activation active(runtime);
  std::vector<std::string> reverted;
  const Plan<void(bool)> open_and_work{
      "OpeningAndWorking", {"fail"}, [&](bool fail) {
        on_abandon("close-drawer", [&reverted] { reverted.push_back("drawer"); });
        CleanupHandle held = on_abandon("put-down", [&reverted] { reverted.push_back("cup"); });
        held.dismiss();  // put down by the plan itself
        on_abandon("failing", [] { throw ObjectLost("gone"); });
        if (fail) throw LocationNotReached("blocked");
      }};
  open_and_work(false);
  CHECK(reverted.empty());
  CHECK_THROWS_AS(open_and_work(true), LocationNotReached);
  CHECK(reverted == std::vector<std::string>{"drawer"});
  const auto data = episode.finish();
  CHECK(count_contexts(data, "CleaningUp") == 2);
  const auto* second = find_context(data, "OpeningAndWorking", 1);
  REQUIRE(second);
  CHECK(second->failure_class == "LocationNotReached");
  for (const auto& c : data.contexts) {
    if (c.task_type == "CleaningUp") CHECK(c.parent_id == second->id);
  }
}

TEST_CASE("plans: designators are key/value trees; equate links refinements", "[plans]") {
  test::RecordedEpisode episode("designators");
  PlanRuntime runtime(&episode.recorder());
  PlanRuntime::Activation active(runtime);
  const Designator cup = Designator::object({{"type", "cup"}});
  const Designator where = Designator::location({{"on", "counter"}});
  const Designator at = cup.with("at", where.to_json());
  CHECK(at.to_string() == R"((an object (at (a location (on "counter"))) (type "cup")))");
  CHECK(cup.summary() == "cup");
  CHECK_THROWS_AS(Designator::object(nlohmann::json::array()), std::invalid_argument);
  CHECK_THROWS_AS(cup.at("color"), std::out_of_range);
  const Plan<Designator(const Designator&)> perceive{
      "PerceivingObjects", {"object"}, [](const Designator& object) {
        Designator seen = object.with_all({{"pose", {1.0, 2.0, 0.9}}, {"name", "cup_0"}});
        object.equate(seen);
        return seen;
      }};
  const Designator seen = perceive(cup);
  CHECK(cup.current().same_as(seen));
  CHECK(seen.previous()->same_as(cup));
  CHECK(seen.get<std::string>("name") == "cup_0");
  CHECK_FALSE(seen.get<int>("name"));
  const auto data = episode.finish();
  REQUIRE(data.designators.size() == 2);
  REQUIRE(data.designator_links.size() == 1);
  CHECK(data.designator_links[0].earlier_id == data.designators[0].id);
  CHECK(data.designator_links[0].later_id == data.designators[1].id);
  CHECK(nlohmann::json::parse(data.designators[1].body)["properties"]["name"] == "cup_0");
}

TEST_CASE("plans: lazy sequences compute solutions only when asked", "[plans]") {
  int computed = 0;
  Lazy<int> numbers([&, i = 0]() mutable -> std::optional<int> {
    ++computed;
    if (i >= 5) return std::nullopt;
    return i++;
  });
  CHECK(computed == 0);
  Lazy<int> even = numbers.filter([](int v) { return v % 2 == 0; });
  CHECK(even.has_solutions());
  CHECK(computed == 1);
  CHECK(even.next_solution() == 0);
  CHECK(even.next_solution() == 2);
  CHECK(computed == 3);
  Lazy<int> all = even.then(Lazy<int>::from({7, 8})).take(3);
  CHECK(all.next_solution() == 4);
  CHECK(all.next_solution() == 7);
  CHECK(all.next_solution() == 8);
  CHECK_FALSE(all.has_solutions());
  CHECK_THROWS_AS(all.next_solution(), std::out_of_range);
  CHECK(all.produced() == 3);
}

}  // namespace
}  // namespace autoexp::scenario::plans
