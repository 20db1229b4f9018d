// The learning curve's numbers: batches in order of their first episode, control episodes
// apart, and each control episode paired with the batch-0 episode it re-runs.
#include "experimenter/learning_curve.h"

#include <catch2/catch.hpp>

namespace autoexp::experimenter {
namespace {

EpisodeInfo episode(std::int64_t id, const std::string& version, int failures, double duration,
                    int placed, int tasks) {
  EpisodeInfo e;
  e.id = id;
  e.model_version = version;
  e.status = "completed";
  e.failures["ObjectNotFound"] = failures;
  e.duration_sim = duration;
  e.tasks_placed = placed;
  e.tasks_total = tasks;
  e.success = placed == tasks;
  return e;
}

}  // namespace

TEST_CASE("learning curve: per batch figures and matched control pairs", "[learning-curve]") {
  std::vector<EpisodeInfo> episodes{episode(1, "", 10, 500, 0, 2), episode(2, "", 20, 700, 1, 2),
                                    episode(3, "", 30, 600, 2, 2)};
  episodes.push_back(episode(4, "v1", 5, 400, 1, 2));
  EpisodeInfo control = episode(5, "v1", 12, 450, 2, 2);
  control.is_control = true;
  control.control_of = 2;  // re-runs episode 2: 20 failures, 700 s before
  episodes.push_back(control);
  EpisodeInfo running = episode(6, "v1", 99, 9999, 0, 2);
  running.status = "running";  // not finished: counts nowhere
  episodes.push_back(running);

  const LearningCurve curve = learning_curve(episodes);
  REQUIRE(curve.batches.size() == 3);
  CHECK(curve.batches[0].batch == "batch 0");
  CHECK(curve.batches[0].episodes == 3);
  CHECK(curve.batches[0].failures.value == Approx(20.0));
  CHECK(curve.batches[0].failures.low < 20.0);  // a real interval from 3 episodes
  CHECK(curve.batches[0].duration.value == Approx(600.0));
  CHECK(curve.batches[0].tasks_placed.value == Approx(0.5));  // 3 of 6 tasks
  CHECK(curve.batches[0].success.value == Approx(1.0 / 3.0));
  CHECK(curve.batches[1].batch == "v1");
  CHECK_FALSE(curve.batches[1].control);
  CHECK(curve.batches[1].episodes == 1);
  CHECK(curve.batches[2].control);
  CHECK(curve.batches[2].failures.value == Approx(12.0));

  REQUIRE(curve.matched.size() == 1);
  const MatchedFigures& m = curve.matched.front();
  CHECK(m.batch == "v1");
  CHECK(m.pairs == 1);
  CHECK(m.failures_before.value == Approx(20.0));
  CHECK(m.failures_after.value == Approx(12.0));
  CHECK(m.failures_change.value == Approx(-8.0));
  CHECK(m.duration_change.value == Approx(-250.0));
  CHECK(m.placed_before.value == Approx(0.5));
  CHECK(m.placed_after.value == Approx(1.0));
  CHECK(m.placed_change.value == Approx(0.5));

  const std::string text = format_learning_curve(curve);
  CHECK(text.find("batch 0") != std::string::npos);
  CHECK(text.find("v1 (control)") != std::string::npos);
  CHECK(text.find("matched") != std::string::npos);
  // One pair: x0.60 failures is above the bar's x0.50.
  CHECK(text.find("the bar (issue 8), v1 vs batch 0 on 1 matched tasks") != std::string::npos);
  CHECK(text.find("failures/episode: 20.0 -> 12.0, x0.60 (at most x0.50)") != std::string::npos);
}

TEST_CASE("learning curve: the bar is met only with intervals that say so", "[learning-curve]") {
  std::vector<EpisodeInfo> episodes;
  for (int i = 0; i < 8; ++i) {
    episodes.push_back(episode(i + 1, "", 40 + i, 1000 + 10 * i, i % 2, 4));
    EpisodeInfo control = episode(i + 11, "v5", 10 + i % 3, 600 + 10 * i, 3 + i % 2, 4);
    control.is_control = true;
    control.control_of = i + 1;
    episodes.push_back(control);
  }
  const LearningCurve curve = learning_curve(episodes);
  REQUIRE(curve.matched.size() == 1);
  std::vector<std::string> lines = bar_verdict(curve.matched.front());
  REQUIRE(lines.size() == 3);
  for (const auto& line : lines) {
    INFO(line);
    CHECK(line.size() > 4);
    CHECK(line.substr(line.size() - 5) == ": met");
  }
  // Placed no more often than before: not met, whatever the intervals.
  for (auto& e : episodes) {
    if (e.is_control) e.tasks_placed = e.id % 2;
  }
  lines = bar_verdict(learning_curve(episodes).matched.front());
  CHECK(lines[2].find("not higher") != std::string::npos);
  CHECK(lines[2].find("not met") != std::string::npos);
  CHECK(lines[0].substr(lines[0].size() - 5) == ": met");
}

TEST_CASE("learning curve: without control episodes it says there is nothing to match",
          "[learning-curve]") {
  const LearningCurve curve = learning_curve({episode(1, "", 3, 100, 1, 1)});
  CHECK(curve.matched.empty());
  CHECK(format_learning_curve(curve).find("no control episodes yet") != std::string::npos);
}

}  // namespace autoexp::experimenter
