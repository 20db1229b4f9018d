// Rendering of campaign status.
#include "experimenter/status_report.h"

#include "experimenter/progress.h"

namespace autoexp::experimenter {

namespace {
const char* const kOrder[] = {"completed",    "timeout", "quithook", "crashed",
                              "setup-failed", "planned", "running",  "interrupted"};
}

void print_status(std::FILE* out, const CampaignStatus& s) {
  const auto& c = s.campaign;
  std::fprintf(out, "campaign %lld '%s' (%s): %d/%d episodes, seed %llu\n",
               static_cast<long long>(c.id), c.name.c_str(), c.state.c_str(), s.episodes,
               c.episodes_planned, static_cast<unsigned long long>(c.seed));
  std::fprintf(out, "  by status:");
  for (const char* key : kOrder)
    if (const int n = count_of(s.by_status, key)) std::fprintf(out, " %s %d", key, n);
  std::fprintf(out, "\n  attempts %d, retried episodes %d, duplicates %d, memories ingested %d\n",
               s.attempts, s.retried_episodes, s.duplicates, s.ingested);
  if (s.last_end > s.first_start && s.first_start > 0) {
    const double hours = (s.last_end - s.first_start) / 3600.0;
    const int final = s.episodes - count_of(s.by_status, "planned") -
                      count_of(s.by_status, "running") - count_of(s.by_status, "interrupted");
    std::fprintf(out, "  wall time %s, %.0f episodes/h\n",
                 format_duration(s.last_end - s.first_start).c_str(), final / hours);
  }
}

nlohmann::json status_json(const std::vector<CampaignStatus>& statuses) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& s : statuses) {
    all.push_back({{"campaign", s.campaign.id},
                   {"name", s.campaign.name},
                   {"state", s.campaign.state},
                   {"seed", std::to_string(s.campaign.seed)},
                   {"episodes_planned", s.campaign.episodes_planned},
                   {"episodes", s.episodes},
                   {"by_status", s.by_status},
                   {"attempts", s.attempts},
                   {"retried_episodes", s.retried_episodes},
                   {"duplicates", s.duplicates},
                   {"ingested", s.ingested},
                   {"experiment_sha256", s.campaign.experiment_sha256}});
  }
  return all;
}

}  // namespace autoexp::experimenter
