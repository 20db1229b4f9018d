// The campaign-wide questions of `autoexp ask`: where-to-stand, hardest, where-found.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "experimenter/ask.h"
#include "experimenter/ask_cluster.h"
#include "experimenter/internal/sqlite.h"
#include "recorder/episode_data.h"

namespace autoexp::experimenter {

namespace {

using recorder::ActiveParameter;
using recorder::TaskInstance;

constexpr double kPi = 3.14159265358979323846;
// Metres per radian of yaw when clustering poses (0.25 m ~ 1 rad).
constexpr double kYawScale = 0.25;

std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& i : items) join_to(out, ", ", i);
  return out.empty() ? "none" : out;
}

// The most frequent task type matching `where` over the campaign's parameters.
std::optional<std::string> task_with(const AskArchive& archive, std::int64_t campaign,
                                     const std::string& where) {
  if (!archive.has_memories()) return std::nullopt;
  internal::Statement s(archive.db(),
                        "SELECT c.task_type, count(*) FROM em_parameters p JOIN em_contexts c "
                        "ON c.episode_id = p.episode_id AND c.id = p.context_id "
                        "WHERE p.episode_id IN (SELECT em_episode_id FROM episodes WHERE "
                        "campaign_id = ?) AND (" +
                            where + ") GROUP BY c.task_type ORDER BY 2 DESC, 1 LIMIT 1");
  s.bind(1, campaign);
  if (s.step()) return s.column_text(0);
  return std::nullopt;
}

std::string grasp_task(const AskArchive& archive, std::int64_t campaign, const AskScope& scope) {
  if (!scope.task.empty()) return scope.task;
  const auto t = task_with(archive, campaign,
                           "p.kind = 'rtp' AND p.value_type = 'pose' AND "
                           "lower(p.name) LIKE '%relative%'");
  if (!t)
    throw AskError(archive.path().string() +
                   ": no task records a relative base pose RTP (base_pose_relative); name the "
                   "grasp task with --task");
  return *t;
}

std::vector<TaskInstance> instances_or_error(const AskArchive& archive, std::int64_t campaign,
                                             const std::string& task) {
  auto instances = archive.instances(campaign, task);
  if (instances.empty()) {
    std::set<std::string> known;
    for (const auto& t : recorder::list_task_types(archive.db())) known.insert(t.task_type);
    throw AskError("campaign " + std::to_string(campaign) + " has no finished '" + task +
                   "' tasks (task types: " + join(known) + ")");
  }
  return instances;
}

bool same_value(const std::string& a, const std::string& b) { return same_parameter_name(a, b); }

// Keeps the instances whose active `name` matches `value`; AskError lists the known values.
void filter_by(std::vector<TaskInstance>& instances, std::vector<std::vector<ActiveParameter>>& act,
               const char* name, const std::string& value, const char* what,
               const std::string& task) {
  std::set<std::string> known;
  std::vector<TaskInstance> kept_i;
  std::vector<std::vector<ActiveParameter>> kept_a;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const std::string v = parameter_text(find_parameter(act[i], name));
    if (!v.empty()) known.insert(v);
    if (same_value(v, value)) {
      kept_i.push_back(std::move(instances[i]));
      kept_a.push_back(std::move(act[i]));
    }
  }
  if (kept_i.empty())
    throw AskError(std::string("no ") + what + " '" + value + "' in the '" + task +
                   "' tasks of this campaign (known " + what + "s: " + join(known) + ")");
  instances = std::move(kept_i);
  act = std::move(kept_a);
}

nlohmann::json rate(std::int64_t successes, std::int64_t n) {
  const auto [lo, hi] = wilson_interval(successes, n);
  return {{"attempts", n},
          {"successes", successes},
          {"success_rate", n ? static_cast<double>(successes) / static_cast<double>(n) : 0.0},
          {"ci95", {lo, hi}}};
}

// The canonical RTP name of a --by dimension.
std::string dimension_rtp(const std::string& d) {
  if (same_parameter_name(d, "object") || same_parameter_name(d, "object_type") ||
      same_parameter_name(d, "type"))
    return kObjectTypeRtp;
  if (same_parameter_name(d, "location") || same_parameter_name(d, "loc")) return kLocationRtp;
  if (same_parameter_name(d, "arm")) return kArmRtp;
  return d;
}

}  // namespace

nlohmann::json ask_where_to_stand(const AskArchive& archive, const AskScope& scope,
                                  const std::string& object_type,
                                  const std::optional<std::string>& location) {
  const CampaignInfo campaign = archive.campaign(scope.campaign);
  const std::string task = grasp_task(archive, campaign.id, scope);
  auto instances = instances_or_error(archive, campaign.id, task);
  std::vector<std::vector<ActiveParameter>> active;
  for (const auto& i : instances) active.push_back(recorder::active_parameters(i));
  filter_by(instances, active, kObjectTypeRtp, object_type, "object type", task);
  if (location) filter_by(instances, active, kLocationRtp, *location, "location", task);

  // Relative poses and outcomes.
  std::vector<std::array<double, 3>> points;
  std::vector<bool> success;
  std::vector<recorder::Pose> poses;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const auto* p = find_relative_pose(active[i]);
    if (!p) continue;
    const auto& pose = std::get<recorder::Pose>(p->value);
    points.push_back({pose.x, pose.y, yaw_of(pose) * kYawScale});
    poses.push_back(pose);
    success.push_back(instances[i].outcome == recorder::kSuccessOutcome);
  }
  nlohmann::json answer = {{"question", "where-to-stand"},
                           {"campaign", campaign.id},
                           {"task", task},
                           {"object_type", object_type},
                           {"location", location ? nlohmann::json(*location) : nullptr},
                           {"frame", poses.empty() ? "" : poses.front().frame}};
  const auto total = std::count(success.begin(), success.end(), true);
  answer["overall"] = rate(total, static_cast<std::int64_t>(success.size()));
  const Clustering c = cluster_points(points, 6);
  nlohmann::json spots = nlohmann::json::array();
  for (int k = 0; k < c.k; ++k) {
    std::int64_t n = 0, ok = 0;
    double spread = 0, sx = 0, sy = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (c.labels[i] != k) continue;
      ++n;
      ok += success[i] ? 1 : 0;
      spread += std::hypot(points[i][0] - c.centres[k][0], points[i][1] - c.centres[k][1]);
      sx += std::cos(points[i][2] / kYawScale);
      sy += std::sin(points[i][2] / kYawScale);
    }
    if (n == 0) continue;
    nlohmann::json spot = rate(ok, n);
    spot["x"] = c.centres[k][0];
    spot["y"] = c.centres[k][1];
    spot["distance"] = std::hypot(c.centres[k][0], c.centres[k][1]);
    spot["yaw_deg"] = std::atan2(sy, sx) * 180 / kPi;
    spot["spread_m"] = spread / static_cast<double>(n);
    spots.push_back(std::move(spot));
  }
  std::stable_sort(spots.begin(), spots.end(), [](const auto& a, const auto& b) {
    if (a["ci95"][0] != b["ci95"][0]) return a["ci95"][0] > b["ci95"][0];
    return a["attempts"] > b["attempts"];
  });
  answer["clusters"] = spots;
  answer["silhouette"] = c.silhouette;
  return answer;
}

nlohmann::json ask_hardest(const AskArchive& archive, const AskScope& scope,
                           const std::vector<std::string>& dimensions, int min_attempts) {
  if (dimensions.empty()) throw AskError("--by: give at least one dimension (object,location,arm)");
  const CampaignInfo campaign = archive.campaign(scope.campaign);
  const std::string task = grasp_task(archive, campaign.id, scope);
  const auto instances = instances_or_error(archive, campaign.id, task);
  std::vector<std::string> rtps;
  for (const auto& d : dimensions) rtps.push_back(dimension_rtp(d));

  // Check each dimension exists somewhere.
  for (std::size_t d = 0; d < rtps.size(); ++d) {
    bool seen = false;
    std::set<std::string> names;
    for (const auto& i : instances) {
      for (const auto& p : recorder::active_parameters(i)) {
        names.insert(p.name);
        if (same_parameter_name(p.name, rtps[d])) seen = true;
      }
      if (seen) break;
    }
    if (!seen)
      throw AskError("--by " + dimensions[d] + ": the '" + task + "' tasks have no RTP '" +
                     rtps[d] + "' (their RTPs: " + join(names) + ")");
  }
  struct Group {
    std::int64_t n = 0, failures = 0;
    std::map<std::string, std::int64_t> classes;
  };
  std::map<std::vector<std::string>, Group> groups;
  for (const auto& i : instances) {
    const auto active = recorder::active_parameters(i);
    std::vector<std::string> key;
    for (const auto& r : rtps) {
      const std::string v = parameter_text(find_parameter(active, r));
      key.push_back(v.empty() ? "?" : v);
    }
    auto& g = groups[key];
    ++g.n;
    if (i.outcome != recorder::kSuccessOutcome) {
      ++g.failures;
      ++g.classes[i.outcome];
    }
  }
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [key, g] : groups) {
    if (g.n < min_attempts) continue;
    nlohmann::json row;
    for (std::size_t d = 0; d < key.size(); ++d) row["group"][dimensions[d]] = key[d];
    const auto [lo, hi] = wilson_interval(g.failures, g.n);
    row["attempts"] = g.n;
    row["failures"] = g.failures;
    row["failure_rate"] = static_cast<double>(g.failures) / static_cast<double>(g.n);
    row["ci95"] = {lo, hi};
    row["by_class"] = g.classes;
    rows.push_back(std::move(row));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (a["failure_rate"] != b["failure_rate"]) return a["failure_rate"] > b["failure_rate"];
    return a["attempts"] > b["attempts"];
  });
  return {{"question", "hardest"}, {"campaign", campaign.id},      {"task", task},
          {"by", dimensions},      {"attempts", instances.size()}, {"groups", rows}};
}

nlohmann::json ask_where_found(const AskArchive& archive, const AskScope& scope,
                               const std::string& object_type) {
  const CampaignInfo campaign = archive.campaign(scope.campaign);
  std::string task = scope.task;
  if (task.empty()) {
    const auto t = task_with(archive, campaign.id,
                             "p.kind = 'rtp' AND lower(p.name) = 'location' AND "
                             "(lower(c.task_type) LIKE '%search%' OR lower(c.task_type) LIKE "
                             "'%find%' OR lower(c.task_type) LIKE '%perceiv%')");
    if (!t)
      throw AskError("no search task with a location RTP in campaign " +
                     std::to_string(campaign.id) + "; name it with --task");
    task = *t;
  }
  auto instances = instances_or_error(archive, campaign.id, task);
  std::vector<std::vector<ActiveParameter>> active;
  for (const auto& i : instances) active.push_back(recorder::active_parameters(i));
  filter_by(instances, active, kObjectTypeRtp, object_type, "object type", task);
  const auto episodes = archive.episodes_by_memory(campaign.id);

  std::map<std::string, std::int64_t> overall;
  std::map<std::string, std::map<std::string, std::map<std::string, std::int64_t>>> by_context;
  std::int64_t searches = 0, found = 0;
  std::set<std::int64_t> memories;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    ++searches;
    memories.insert(instances[i].episode_id);
    if (instances[i].outcome != recorder::kSuccessOutcome) continue;
    ++found;
    const std::string where = parameter_text(find_parameter(active[i], kLocationRtp));
    ++overall[where];
    const auto e = episodes.find(instances[i].episode_id);
    if (e == episodes.end()) continue;
    for (const auto& [dimension, value] : e->second.variance.items()) {
      std::string text;
      if (value.is_array()) {
        for (const auto& v : value)
          join_to(text, "+", (v.is_string() ? v.get<std::string>() : v.dump()));
      } else {
        text = value.is_string() ? value.get<std::string>() : value.dump();
      }
      ++by_context[dimension][text][where];
    }
  }
  nlohmann::json locations = nlohmann::json::array();
  for (const auto& [where, n] : overall)
    locations.push_back({{"location", where}, {"count", n}, {"share", double(n) / double(found)}});
  std::stable_sort(locations.begin(), locations.end(),
                   [](const auto& a, const auto& b) { return a["count"] > b["count"]; });
  return {{"question", "where-found"},
          {"campaign", campaign.id},
          {"task", task},
          {"object_type", object_type},
          {"episodes", memories.size()},
          {"searches", searches},
          {"found", found},
          {"locations", locations},
          {"by_context", by_context}};
}

}  // namespace autoexp::experimenter
