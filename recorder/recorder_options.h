// Settings of a Recorder: where it writes, its clock, queue size, commit period and the
// tf throttling thresholds. Plain structs with defaults.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace autoexp::recorder {

/// Returns the current simulated time in seconds (e.g. mjData::time). Called on the plan
/// thread for every recorded event; must be cheap and must not call back into the recorder.
using Clock = std::function<double()>;

/// tf throttling (thesis 5.4): a transform sample is stored only when its frame moved more
/// than translation_m or turned more than rotation_rad since its last stored sample, or
/// when keepalive_s of simulated time passed since then.
struct TransformThrottle {
  double translation_m = 0.01;                   // metres (default 1 cm)
  double rotation_rad = 3.14159265358979 / 180;  // radians (default 1 degree)
  double keepalive_s = 2.0;                      // simulated seconds
};

/// Everything a Recorder needs.
struct RecorderOptions {
  /// The episode file; created with the EM schema if missing (usually
  /// $AUTOEXP_EPISODE_DIR/episode.db).
  std::filesystem::path episode_db;
  /// Identity of the first memory inside the file (start_new_episode names the next ones).
  std::string source_key = "episode";
  /// Simulated time source (required).
  Clock clock;
  /// Events queued at most; a plan thread that finds the queue full waits (never drops).
  std::size_t queue_capacity = 1 << 15;
  /// Longest time (wall clock) between the writer's commits while events keep coming: a
  /// killed process loses at most about this much of its record.
  std::chrono::milliseconds commit_period{50};
  /// tf throttling thresholds.
  TransformThrottle throttle;
  /// Metadata set at the start of the first memory (e.g. seed, variance, model version).
  std::vector<std::pair<std::string, std::string>> metadata;
};

}  // namespace autoexp::recorder
