// Progress of a running campaign: a live line on a TTY, plain periodic lines otherwise.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>

#include "experimenter/archive.h"
#include "experimenter/episode_runner.h"

namespace autoexp::experimenter {

/// Counts episodes as they become final and formats "done/total, by status, episodes per
/// hour, ETA". Not thread-safe: the campaign calls it under its own lock.
class Progress {
 public:
  Progress(int total, const CampaignStatus& at_start, bool interactive);
  void attempt_finished(const EpisodeResult& result, bool final);
  /// A line when one is due (every second on a TTY, every 10 s otherwise).
  std::optional<std::string> line_due();
  std::string line() const;
  std::string final_line() const;

 private:
  using Clock = std::chrono::steady_clock;
  int total_;
  int done_before_;  // final episodes from earlier runs of the campaign
  int done_now_ = 0;
  std::map<std::string, int> by_status_;
  bool interactive_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_line_ = Clock::now();
};

/// Seconds as "1h02m", "3m10s" or "12s".
std::string format_duration(double seconds);

/// A count from a status map, 0 when absent.
int count_of(const std::map<std::string, int>& counts, const std::string& key);

}  // namespace autoexp::experimenter
