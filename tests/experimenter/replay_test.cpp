// `autoexp replay` re-runs archived episodes of a real campaign: identical when nothing
// changed, the first divergence when the worker behaves differently.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "autoexp/build_info.h"
#include "experimenter/replay.h"
#include "morning_support.h"
#include "recorder/episode_data.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::autoexp_binary;
using autoexp::experimenter::testing::morning_archive;
using autoexp::experimenter::testing::run_program;
using autoexp::experimenter::testing::scratch_dir;

namespace {

ReplayOptions options(const std::string& name) {
  ReplayOptions o;
  o.out = scratch_dir(name) / "replay";
  o.extra_path = {(std::filesystem::path(autoexp::kBuildDir) / "bin").string()};
  return o;
}

}  // namespace

TEST_CASE("a replayed episode is identical to the archived one", "[replay]") {
  const AskArchive a(morning_archive());
  const auto ids = sample_episodes(a, std::nullopt, 1, 7);
  REQUIRE(ids.size() == 1);
  const ReplayResult r = replay_episode(a, ids[0], options("replay-same"));
  INFO(format_replay(r));
  CHECK(r.identical);
  CHECK(r.run_status == "completed");
  CHECK(r.contexts > 10);
  CHECK(format_replay(r).find("identical") != std::string::npos);
}

TEST_CASE("a changed worker gives the first divergence with its task path", "[replay]") {
  const AskArchive a(morning_archive());
  const auto id = sample_episodes(a, std::nullopt, 1, 7).at(0);
  ::setenv("AUTOEXP_TEST_PERTURB", "1", 1);
  const ReplayResult r = replay_episode(a, id, options("replay-perturbed"));
  ::unsetenv("AUTOEXP_TEST_PERTURB");
  REQUIRE_FALSE(r.identical);
  REQUIRE(r.divergence);
  CHECK(r.divergence->path == "set-table[0]/fetch-and-place[0]");
  CHECK(r.divergence->field == "parameter count");
  CHECK(r.divergence->old_value == "2");
  CHECK(r.divergence->new_value == "3");
}

TEST_CASE("compare_memories names the field that differs", "[replay]") {
  const AskArchive a(morning_archive());
  const auto e = a.episode(sample_episodes(a, std::nullopt, 1, 3).at(0));
  const auto memory = autoexp::recorder::load_episode(a.db(), *e.em_episode_id);
  CHECK_FALSE(compare_memories(memory, memory));
  auto changed = memory;
  changed.contexts[1].end_sim = *changed.contexts[1].end_sim + 1e-9;
  const auto d = compare_memories(memory, changed);
  REQUIRE(d);
  CHECK(d->field == "end_sim");
  CHECK(d->path.rfind("set-table[0]/", 0) == 0);
  auto moved = memory;
  moved.transforms.back().pose.x += 0.5;
  REQUIRE(compare_memories(memory, moved));
  CHECK(compare_memories(memory, moved)->path == "transforms");
}

TEST_CASE("replay --sample 10 is the determinism audit", "[replay]") {
  const auto r = run_program({autoexp_binary().string(), "replay", "--archive",
                              morning_archive().string(), "--sample", "10", "--jobs", "2"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("10/10 identical") != std::string::npos);
  const AskArchive a(morning_archive());
  CHECK(sample_episodes(a, std::nullopt, 10, 1) == sample_episodes(a, std::nullopt, 10, 1));
  CHECK(sample_episodes(a, std::nullopt, 100, 1).size() == 24);
  const auto missing = run_program({autoexp_binary().string(), "replay", "--archive",
                                    morning_archive().string(), "--episode", "4242"});
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no episode 4242") != std::string::npos);
}

TEST_CASE("replay --frames gives the workers AUTOEXP_FRAMES_DIR and counts their PNGs",
          "[replay]") {
  const AskArchive a(morning_archive());
  const auto id = sample_episodes(a, std::nullopt, 1, 5).at(0);
  const auto memory = autoexp::recorder::load_episode(a.db(), *a.episode(id).em_episode_id);
  const auto moves = std::count_if(memory.contexts.begin(), memory.contexts.end(),
                                   [](const auto& c) { return c.task_type == "navigate"; });
  REQUIRE(moves > 0);
  ReplayOptions o = options("replay-frames");
  o.frames = scratch_dir("replay-frames") / "frames";
  const ReplayResult r = replay_episode(a, id, o);
  INFO(format_replay(r));
  CHECK(r.identical);  // rendering changes nothing recorded
  CHECK(r.frames_dir == std::filesystem::absolute(o.frames));
  CHECK(r.frame_count == moves);  // the test worker renders one frame per base movement
  std::ifstream first(o.frames / "frame-00001.png", std::ios::binary);
  char signature[8] = {};
  first.read(signature, 8);
  CHECK(std::string(signature + 1, 3) == "PNG");
  CHECK(std::getenv("AUTOEXP_FRAMES_DIR") == nullptr);  // restored after the replay
  CHECK(replay_to_json(r).at("frames") == moves);

  // A frames directory that holds something is refused before anything runs.
  ReplayOptions again = options("replay-frames-again");
  again.frames = o.frames;
  CHECK_THROWS_WITH(replay_episode(a, id, again), Catch::Contains("frames directory is not empty"));

  const auto cli = run_program({autoexp_binary().string(), "replay", "--archive",
                                morning_archive().string(), "--episode", std::to_string(id),
                                "--frames", (scratch_dir("replay-frames-cli") / "f").string()});
  INFO(cli.out << cli.err);
  CHECK(cli.exit_code == 0);
  CHECK(cli.out.find("frames: " + std::to_string(moves) + " PNG files in ") != std::string::npos);
}
