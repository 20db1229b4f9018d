// Progress lines of a running campaign.
#include "experimenter/progress.h"

#include <cstdio>

namespace autoexp::experimenter {

namespace {
const char* const kFinal[] = {"completed", "timeout", "quithook", "crashed", "setup-failed"};
}

int count_of(const std::map<std::string, int>& counts, const std::string& key) {
  const auto it = counts.find(key);
  return it == counts.end() ? 0 : it->second;
}

std::string format_duration(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

Progress::Progress(int total, const CampaignStatus& at_start, bool interactive)
    : total_(total), done_before_(0), interactive_(interactive) {
  for (const char* s : kFinal) {
    const int n = count_of(at_start.by_status, s);
    done_before_ += n;
    if (n) by_status_[s] = n;
  }
}

void Progress::attempt_finished(const EpisodeResult& result, bool final) {
  if (!final) return;
  ++done_now_;
  ++by_status_[to_string(result.status)];
}

std::string Progress::line() const {
  const int done = done_before_ + done_now_;
  std::string text = std::to_string(done) + "/" + std::to_string(total_) + " episodes";
  std::string parts;
  for (const char* s : kFinal)
    if (const int n = count_of(by_status_, s))
      parts += (parts.empty() ? "" : ", ") + std::string(s) + " " + std::to_string(n);
  if (!parts.empty()) text += " (" + parts + ")";
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (done_now_ > 0 && elapsed > 0) {
    const double per_hour = done_now_ / elapsed * 3600.0;
    char rate[48];
    std::snprintf(rate, sizeof rate, " | %.0f episodes/h", per_hour);
    text += rate;
    if (done < total_) text += " | ETA " + format_duration((total_ - done) / per_hour * 3600.0);
  }
  return text;
}

std::optional<std::string> Progress::line_due() {
  const auto now = Clock::now();
  const auto period = interactive_ ? std::chrono::seconds(1) : std::chrono::seconds(10);
  if (now - last_line_ < period) return std::nullopt;
  last_line_ = now;
  return line();
}

std::string Progress::final_line() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  return line() + " | this run: " + std::to_string(done_now_) + " in " + format_duration(elapsed);
}

}  // namespace autoexp::experimenter
