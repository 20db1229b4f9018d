// Tests of recorder/recorder.h: task tree semantics, failures with links, typed parameters,
// metadata, the complete flag and the background writer's ordering.
#include "recorder/recorder.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/internal/sqlite.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::ManualClock;
using autoexp::recorder::test::ScratchDir;

namespace {

EpisodeData read_back(const std::filesystem::path& file) {
  auto db = internal::open_database(file, internal::OpenMode::kReadOnly);
  const auto episodes = list_episodes(db.get());
  REQUIRE(episodes.size() >= 1);
  return load_episode(db.get(), episodes.back().id);
}

RecorderOptions options_for(const std::filesystem::path& file, ManualClock& clock) {
  RecorderOptions options;
  options.episode_db = file;
  options.clock = clock.function();
  return options;
}

struct PlanFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace

TEST_CASE("recorder: nested contexts form the task tree with times from the clock", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    clock.now = 1.0;
    auto fetch = rec.begin_context("FETCH");
    {
      clock.now = 1.5;
      auto search = fetch.child("SEARCH");
      search.rtp("location", "fridge");
      clock.now = 2.0;
    }
    {
      clock.now = 2.5;
      auto grasp = rec.begin_context("GRASP");
      grasp.rtp("arm", "left").rtp("distance", 0.42).rtp("retry", true).rtp("attempt", 3);
      grasp.rtp("pose", Pose{"map", 1, 2, 3, 0, 0, 0, 1});
      clock.now = 4.0;
      grasp.succeed();
    }
    clock.now = 5.0;
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.complete);
  REQUIRE(data.contexts.size() == 3);
  const auto& fetch = data.contexts[0];
  const auto& search = data.contexts[1];
  const auto& grasp = data.contexts[2];
  CHECK(fetch.task_type == "FETCH");
  CHECK(fetch.parent_id == 0);
  CHECK(search.parent_id == 1);
  CHECK(grasp.parent_id == 1);
  CHECK(search.sibling_index == 0);
  CHECK(grasp.sibling_index == 1);
  CHECK(search.start_sim == 1.5);
  CHECK(*search.end_sim == 2.0);
  CHECK(*grasp.end_sim == 4.0);
  CHECK(*fetch.end_sim == 5.0);  // ended by its scope
  CHECK(*grasp.success);
  CHECK(*search.success);
  CHECK(*fetch.success);

  REQUIRE(data.parameters.size() == 6);
  CHECK(data.parameters[0].name == "location");
  CHECK(std::get<std::string>(data.parameters[0].value) == "fridge");
  CHECK(data.parameters[0].kind == ParameterKind::kRtp);
  CHECK(std::get<std::string>(data.parameters[1].value) == "left");
  CHECK(std::get<double>(data.parameters[2].value) == 0.42);
  CHECK(std::get<bool>(data.parameters[3].value) == true);
  CHECK(std::get<double>(data.parameters[4].value) == 3.0);
  CHECK(std::get<Pose>(data.parameters[5].value) == Pose{"map", 1, 2, 3, 0, 0, 0, 1});
  CHECK(data.parameters[1].latest_context == 3);
}

TEST_CASE("recorder: ending a context ends its open children", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    auto parent = rec.begin_context("PURSUE");
    auto child = rec.begin_context("NAVIGATE");
    auto grandchild = rec.begin_context("MOVE-BASE");
    clock.now = 3;
    parent.succeed();
    CHECK_FALSE(child.is_open());
    CHECK_FALSE(grandchild.is_open());
    CHECK_THROWS_AS(child.succeed(), std::logic_error);
    CHECK_THROWS_AS(child.rtp("x", 1), std::logic_error);
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.contexts.size() == 3);
  CHECK(*data.contexts[0].success);
  for (int i : {1, 2}) {
    CHECK_FALSE(*data.contexts[i].success);
    CHECK(data.contexts[i].failure_class == kAbortedFailure);
    CHECK(*data.contexts[i].end_sim == 3);
  }
}

TEST_CASE("recorder: finish aborts contexts still open", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  Recorder rec(options_for(dir / "episode.db", clock));
  auto open = rec.begin_context("RUNNING");
  clock.now = 7;
  rec.finish();
  CHECK_FALSE(open.is_open());
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.complete);
  REQUIRE(data.contexts.size() == 1);
  CHECK_FALSE(*data.contexts[0].success);
  CHECK(data.contexts[0].failure_class == kAbortedFailure);
  CHECK(*data.end_sim == 7);
  // The file is a single self-contained database again.
  CHECK_FALSE(std::filesystem::exists(dir / "episode.db-wal"));
}

TEST_CASE("recorder: a failure thrown in a child and caught in the parent is linked",
          "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    auto handler = rec.begin_context("WITH-FAILURE-HANDLING", "WithFailureHandling");
    FailureId failure;
    try {
      auto perceive = rec.begin_context("PERCEIVE");
      clock.now = 1;
      failure = perceive.add_failure("ObjectNotFound", "CRAM-PLAN-FAILURES:OBJECT-NOT-FOUND");
      throw PlanFailure("not found");
    } catch (const PlanFailure&) {
      clock.now = 2;
      handler.catch_failure(failure);
    }
    handler.succeed();
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.contexts.size() == 2);
  // The child ended by unwinding: failed with the class of the failure in flight.
  CHECK_FALSE(*data.contexts[1].success);
  CHECK(data.contexts[1].failure_class == "ObjectNotFound");
  CHECK(*data.contexts[1].end_sim == 1);
  CHECK(*data.contexts[0].success);
  CHECK(data.contexts[0].owl_class == "WithFailureHandling");
  REQUIRE(data.failures.size() == 1);
  CHECK(data.failures[0].context_id == 2);
  CHECK(data.failures[0].failure_class == "ObjectNotFound");
  CHECK(data.failures[0].message == "CRAM-PLAN-FAILURES:OBJECT-NOT-FOUND");
  REQUIRE(data.failure_handling.size() == 1);
  CHECK(data.failure_handling[0].context_id == 1);
  CHECK(data.failure_handling[0].failure_id == 1);
  CHECK(data.failure_handling[0].action == FailureAction::kCaught);
  CHECK(*data.failure_handling[0].time_sim == 2);
}

TEST_CASE("recorder: rethrow chains record every catch and rethrow in order", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    auto top = rec.begin_context("TOP");
    FailureId failure;
    try {
      auto middle = rec.begin_context("MIDDLE");
      try {
        auto leaf = rec.begin_context("LEAF");
        failure = leaf.add_failure("LocationNotReached");
        throw PlanFailure("unreachable");
      } catch (const PlanFailure&) {
        middle.catch_failure(failure);
        middle.rethrow_failure(failure);
        throw;
      }
    } catch (const PlanFailure&) {
      top.catch_failure(failure);
    }
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.contexts.size() == 3);
  CHECK(data.contexts[2].failure_class == "LocationNotReached");
  // MIDDLE rethrew the failure, so unwinding it failed with the same class.
  CHECK(data.contexts[1].failure_class == "LocationNotReached");
  CHECK(*data.contexts[0].success);  // TOP caught it and ended normally
  REQUIRE(data.failure_handling.size() == 3);
  CHECK(data.failure_handling[0].context_id == 2);
  CHECK(data.failure_handling[0].action == FailureAction::kCaught);
  CHECK(data.failure_handling[1].context_id == 2);
  CHECK(data.failure_handling[1].action == FailureAction::kRethrown);
  CHECK(data.failure_handling[2].context_id == 1);
  CHECK(data.failure_handling[2].action == FailureAction::kCaught);
}

TEST_CASE("recorder: an exception without a recorded failure is UnhandledException", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    try {
      auto scope = rec.begin_context("PLAN");
      throw std::runtime_error("bug");
    } catch (const std::runtime_error&) {
    }
    auto explicit_failure = rec.begin_context("GRASP");
    explicit_failure.fail("ManipulationFailure", "gripper empty");
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.contexts.size() == 2);
  CHECK(data.contexts[0].failure_class == "UnhandledException");
  CHECK(data.contexts[1].failure_class == "ManipulationFailure");
  CHECK(data.failures.size() == 1);
}

TEST_CASE("recorder: designators, objects, images, metadata and outcome are stored", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    auto options = options_for(dir / "episode.db", clock);
    options.metadata = {{"seed", "42"}};
    Recorder rec(std::move(options));
    auto perceive = rec.begin_context("PERCEIVE");
    const auto request =
        perceive.add_designator({{"type", "cup"}, {"at", {{"on", "table"}}}}, "perceptionRequest");
    const auto answer = perceive.add_designator({{"type", "cup"}, {"pose", {1, 2, 3}}},
                                                "perceptionResult", "CRAMObjectDesignator");
    rec.equate_designators(request, answer);
    perceive.add_object("cup_1", "Cup", "objectActedOn", {{"colour", "red"}});
    perceive.add_image("images/0001.png", "head_camera");
    rec.set_metadata("experimentName", "unit");
    rec.set_outcome("success");
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.designators.size() == 2);
  CHECK(nlohmann::json::parse(data.designators[0].body)["at"]["on"] == "table");
  CHECK(data.designators[1].owl_class == "CRAMObjectDesignator");
  REQUIRE(data.designator_uses.size() == 2);
  CHECK(data.designator_uses[0].purpose == "perceptionRequest");
  CHECK(data.designator_uses[1].purpose == "perceptionResult");
  REQUIRE(data.designator_links.size() == 1);
  CHECK(data.designator_links[0].earlier_id == 1);
  CHECK(data.designator_links[0].later_id == 2);
  REQUIRE(data.objects.size() == 1);
  CHECK(data.objects[0].name == "cup_1");
  CHECK(nlohmann::json::parse(data.objects[0].properties)["colour"] == "red");
  REQUIRE(data.images.size() == 1);
  CHECK(data.images[0].camera == "head_camera");
  CHECK(data.outcome == "success");
  REQUIRE(data.metadata.size() == 3);
  CHECK(data.metadata[0].first == "experimentName");
  CHECK(data.metadata[2] == std::make_pair(std::string("seed"), std::string("42")));
}

TEST_CASE("recorder: bad use is reported on the plan thread", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  Recorder rec(options_for(dir / "episode.db", clock));
  CHECK_THROWS_AS(rec.rtp("x", 1), std::logic_error);  // no open context
  CHECK_THROWS_AS(rec.begin_context(""), std::invalid_argument);
  auto scope = rec.begin_context("A");
  CHECK_THROWS_AS(rec.equate_designators(DesignatorId{1}, DesignatorId{2}), std::logic_error);
  CHECK_THROWS_AS(scope.catch_failure(FailureId{7}), std::logic_error);
  auto inner = rec.begin_context("B");
  CHECK_THROWS_AS(scope.child("C"), std::logic_error);  // A is not innermost
  inner.succeed();
  scope.succeed();
  rec.finish();
  CHECK_THROWS_AS(rec.begin_context("late"), std::logic_error);
}

TEST_CASE("recorder: a second recorder on the same memory name is refused", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  { Recorder rec(options_for(dir / "episode.db", clock)); }
  CHECK_THROWS_AS(Recorder(options_for(dir / "episode.db", clock)), RecorderError);
  CHECK_THROWS_AS(Recorder(options_for(dir / "no-such-dir" / "episode.db", clock)), RecorderError);
}

TEST_CASE("recorder: start_new_episode closes one memory and opens the next", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    { auto a = rec.begin_context("A"); }
    auto open = rec.begin_context("B");
    rec.start_new_episode("second");
    CHECK_FALSE(open.is_open());
    { auto c = rec.begin_context("C"); }
  }
  auto db = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  const auto episodes = list_episodes(db.get());
  REQUIRE(episodes.size() == 2);
  CHECK(episodes[0].complete);
  CHECK(episodes[0].task_count == 2);
  CHECK(episodes[1].source_key == "second");
  const auto second = load_episode(db.get(), episodes[1].id);
  REQUIRE(second.contexts.size() == 1);
  CHECK(second.contexts[0].id == 1);  // ids restart per memory
  CHECK(second.contexts[0].task_type == "C");
}

TEST_CASE("recorder: a small queue blocks the plan thread but loses nothing", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  constexpr int kContexts = 5000;
  {
    auto options = options_for(dir / "episode.db", clock);
    options.queue_capacity = 4;
    Recorder rec(std::move(options));
    for (int i = 0; i < kContexts; ++i) {
      clock.now = i;
      auto scope = rec.begin_context("STEP");
      scope.rtp("i", i);
    }
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.contexts.size() == kContexts);
  REQUIRE(data.parameters.size() == kContexts);
  for (int i = 0; i < kContexts; ++i) {
    REQUIRE(std::get<double>(data.parameters[static_cast<std::size_t>(i)].value) == i);
  }
}

TEST_CASE("recorder: transforms are throttled by distance, angle and keep-alive", "[recorder]") {
  ScratchDir dir;
  ManualClock clock;
  {
    Recorder rec(options_for(dir / "episode.db", clock));
    Pose pose{"map", 0, 0, 0, 0, 0, 0, 1};
    rec.record_transform("base", pose);  // first: stored
    clock.now = 0.1;
    pose.x = 0.005;
    rec.record_transform("base", pose);  // 5 mm: dropped
    clock.now = 0.2;
    pose.x = 0.011;
    rec.record_transform("base", pose);  // 11 mm from the stored one: stored
    clock.now = 0.3;
    const double half = 0.4 * 3.14159265358979 / 180 / 2;  // 0.4 degree about z
    pose.qz = std::sin(half);
    pose.qw = std::cos(half);
    rec.record_transform("base", pose);  // dropped
    clock.now = 0.5;
    const double more = 1.5 * 3.14159265358979 / 180 / 2;  // 1.5 degree
    pose.qz = std::sin(more);
    pose.qw = std::cos(more);
    rec.record_transform("base", pose);  // stored
    clock.now = 2.25;
    rec.record_transform("base", pose);  // 1.75 s later, unmoved: dropped
    clock.now = 2.5;
    rec.record_transform("base", pose);     // 2.0 s after the last stored: keep-alive
    rec.record_transform("gripper", pose);  // another frame: stored
  }
  const EpisodeData data = read_back(dir / "episode.db");
  REQUIRE(data.transforms.size() == 5);
  CHECK(data.transforms[0].time_sim == 0);
  CHECK(data.transforms[1].time_sim == 0.2);
  CHECK(data.transforms[2].time_sim == 0.5);
  CHECK(data.transforms[3].time_sim == 2.5);
  CHECK(data.transforms[4].child_frame_id == "gripper");
  CHECK(data.transforms[1].pose.x == 0.011);
}
