// The read-only archive view of the morning commands: campaigns, episodes joined with
// their memories, model versions and task instances.
#include "experimenter/ask_archive.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "experimenter/internal/sqlite.h"
#include "learners/proportion_interval.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

using internal::Statement;

namespace {

bool table_exists(sqlite3* db, const char* name) {
  Statement s(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.bind(1, name);
  return s.step() && s.column_int(0) > 0;
}

std::optional<std::string> optional_text(const Statement& s, int i) {
  if (s.column_is_null(i)) return std::nullopt;
  return s.column_text(i);
}
std::optional<double> optional_double(const Statement& s, int i) {
  if (s.column_is_null(i)) return std::nullopt;
  return s.column_double(i);
}
std::optional<std::int64_t> optional_int(const Statement& s, int i) {
  if (s.column_is_null(i)) return std::nullopt;
  return s.column_int(i);
}

constexpr const char* kEpisodeColumns =
    "id, campaign_id, episode_index, seed, variance_json, model_version, status, attempts, "
    "is_control, control_of, started_at, ended_at, coalesce(task_outcome, ''), "
    "coalesce(failure_detail, ''), em_episode_id FROM episodes";

EpisodeInfo read_episode(const Statement& s) {
  EpisodeInfo e;
  e.id = s.column_int(0);
  e.campaign_id = s.column_int(1);
  e.index = s.column_int(2);
  e.seed = static_cast<std::uint64_t>(s.column_int(3));
  e.variance = nlohmann::json::parse(s.column_text(4), nullptr, false);
  if (e.variance.is_discarded()) e.variance = nlohmann::json::object();
  e.model_version = s.column_text(5);
  e.status = s.column_text(6);
  e.attempts = static_cast<int>(s.column_int(7));
  e.is_control = s.column_int(8) != 0;
  e.control_of = optional_int(s, 9);
  e.started_at = optional_double(s, 10);
  e.ended_at = optional_double(s, 11);
  e.task_outcome = s.column_text(12);
  e.failure_detail = s.column_text(13);
  e.em_episode_id = optional_int(s, 14);
  return e;
}

char fold(char c) {
  return c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

}  // namespace

bool same_parameter_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (fold(a[i]) != fold(b[i])) return false;
  return true;
}

const recorder::ActiveParameter* find_parameter(
    const std::vector<recorder::ActiveParameter>& active, std::string_view name) {
  for (const auto& p : active)
    if (same_parameter_name(p.name, name)) return &p;
  return nullptr;
}

const recorder::ActiveParameter* find_relative_pose(
    const std::vector<recorder::ActiveParameter>& active) {
  if (const auto* p = find_parameter(active, kRelativeBasePoseRtp);
      p && std::holds_alternative<recorder::Pose>(p->value))
    return p;
  for (const auto& p : active) {
    std::string lower = p.name;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::holds_alternative<recorder::Pose>(p.value) &&
        lower.find("relative") != std::string::npos)
      return &p;
  }
  return nullptr;
}

double yaw_of(const recorder::Pose& p) {
  return std::atan2(2 * (p.qw * p.qz + p.qx * p.qy), 1 - 2 * (p.qy * p.qy + p.qz * p.qz));
}

std::string parameter_text(const recorder::ActiveParameter* parameter) {
  return parameter ? recorder::value_to_text(parameter->value) : std::string();
}

AskArchive::AskArchive(const std::filesystem::path& path)
    : path_(path), db_(nullptr, &sqlite3_close_v2) {
  if (!std::filesystem::exists(path)) throw AskError(path.string() + ": no such archive");
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  db_.reset(raw);
  if (rc != SQLITE_OK)
    throw AskError(path.string() +
                   ": cannot open: " + (raw ? sqlite3_errmsg(raw) : sqlite3_errstr(rc)));
  sqlite3_busy_timeout(raw, 10000);
  try {
    if (!table_exists(raw, "campaigns") || !table_exists(raw, "episodes"))
      throw AskError(path.string() + ": not a campaign archive (no campaigns/episodes tables)");
    has_memories_ = table_exists(raw, "em_contexts");
  } catch (const internal::SqliteError& e) {
    throw AskError(path.string() + ": not a campaign archive (" + e.what() + ")");
  }
}

AskArchive::~AskArchive() = default;

std::vector<CampaignInfo> AskArchive::campaigns() const {
  Statement s(db(),
              "SELECT id, name, experiment_file, experiment_text, experiment_sha256, "
              "settings_json, seed, episodes_planned, git_commit, git_dirty, autoexp_version, "
              "mujoco_version, ompl_version, host, created_at, finished_at, state "
              "FROM campaigns ORDER BY id");
  std::vector<CampaignInfo> out;
  while (s.step()) {
    CampaignInfo c;
    c.id = s.column_int(0);
    c.name = s.column_text(1);
    c.experiment_file = s.column_text(2);
    c.experiment_text = s.column_text(3);
    c.experiment_sha256 = s.column_text(4);
    c.settings = nlohmann::json::parse(s.column_text(5), nullptr, false);
    c.seed = static_cast<std::uint64_t>(s.column_int(6));
    c.episodes_planned = static_cast<int>(s.column_int(7));
    c.git_commit = optional_text(s, 8);
    if (!s.column_is_null(9)) c.git_dirty = s.column_int(9) != 0;
    c.autoexp_version = s.column_text(10);
    c.mujoco_version = s.column_text(11);
    c.ompl_version = s.column_text(12);
    c.host = s.column_text(13);
    c.created_at = s.column_double(14);
    c.finished_at = optional_double(s, 15);
    c.state = s.column_text(16);
    out.push_back(std::move(c));
  }
  return out;
}

CampaignInfo AskArchive::campaign(std::optional<std::int64_t> id) const {
  auto all = campaigns();
  if (all.empty()) throw AskError(path_.string() + ": no campaigns in this archive");
  if (!id) return all.back();
  for (auto& c : all)
    if (c.id == *id) return c;
  std::string known;
  for (const auto& c : all) join_to(known, ", ", std::to_string(c.id));
  throw AskError(path_.string() + ": no campaign " + std::to_string(*id) + " (campaigns: " + known +
                 ")");
}

void AskArchive::load_memory_facts(std::vector<EpisodeInfo>& episodes) const {
  if (!has_memories_) return;
  Statement m(db(), "SELECT task_count, start_sim, end_sim FROM em_episodes WHERE id = ?");
  Statement top(db(),
                "SELECT count(*), sum(coalesce(success, 0) = 1) FROM em_contexts "
                "WHERE episode_id = ? AND parent_id = 0");
  Statement failures(db(),
                     "SELECT failure_class, count(*) FROM em_failures WHERE episode_id = ? "
                     "GROUP BY failure_class ORDER BY failure_class");
  Statement placed(db(),
                   "SELECT value FROM em_metadata WHERE episode_id = ? AND key = 'tasks-placed'");
  for (auto& e : episodes) {
    if (!e.em_episode_id) continue;
    placed.reset();
    placed.bind(1, *e.em_episode_id);
    if (placed.step()) {
      long long k = 0, n = 0;
      if (std::sscanf(placed.column_text(0).c_str(), "%lld/%lld", &k, &n) == 2 && k >= 0 &&
          k <= n) {
        e.tasks_placed = k;
        e.tasks_total = n;
      }
    }
    m.reset();
    m.bind(1, *e.em_episode_id);
    if (m.step()) {
      e.task_count = m.column_int(0);
      if (!m.column_is_null(1) && !m.column_is_null(2))
        e.duration_sim = m.column_double(2) - m.column_double(1);
    }
    top.reset();
    top.bind(1, *e.em_episode_id);
    if (top.step()) {
      const auto n = top.column_int(0);
      // The worker's own verdict wins when it gave one (the tablesetter's set-table ends
      // normally even when tasks were given up; its outcome is the ground-truth check).
      const bool tasks_ok =
          e.task_outcome.empty() ? top.column_int(1) == n : e.task_outcome == "success";
      e.success = e.status == "completed" && n > 0 && tasks_ok;
    }
    failures.reset();
    failures.bind(1, *e.em_episode_id);
    while (failures.step()) e.failures[failures.column_text(0)] = failures.column_int(1);
  }
}

std::vector<EpisodeInfo> AskArchive::episodes(std::int64_t campaign_id) const {
  Statement s(db(), std::string("SELECT ") + kEpisodeColumns +
                        " WHERE campaign_id = ? ORDER BY episode_index");
  s.bind(1, campaign_id);
  std::vector<EpisodeInfo> out;
  while (s.step()) out.push_back(read_episode(s));
  load_memory_facts(out);
  return out;
}

EpisodeInfo AskArchive::episode(std::int64_t id) const {
  Statement s(db(), std::string("SELECT ") + kEpisodeColumns + " WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) {
    Statement range(db(), "SELECT min(id), max(id) FROM episodes");
    std::string known = "the archive has no episodes";
    if (range.step() && !range.column_is_null(0))
      known = "episode ids are " + std::to_string(range.column_int(0)) + ".." +
              std::to_string(range.column_int(1));
    throw AskError(path_.string() + ": no episode " + std::to_string(id) + " (" + known + ")");
  }
  std::vector<EpisodeInfo> one{read_episode(s)};
  load_memory_facts(one);
  return one.front();
}

std::vector<ModelVersionInfo> AskArchive::model_versions(
    std::optional<std::int64_t> campaign_id) const {
  std::vector<ModelVersionInfo> out;
  if (!table_exists(db(), "model_versions")) return out;
  Statement s(db(),
              "SELECT id, version, directory, status, coalesce(detail, ''), built_at, "
              "source_episodes FROM model_versions "
              "WHERE ?1 IS NULL OR campaign_id IS NULL OR campaign_id = ?1 ORDER BY id");
  s.bind(1, campaign_id);
  while (s.step()) {
    ModelVersionInfo v;
    v.id = s.column_int(0);
    v.version = s.column_text(1);
    v.directory = s.column_text(2);
    v.status = s.column_text(3);
    v.detail = s.column_text(4);
    v.built_at = s.column_double(5);
    v.source_episodes = s.column_int(6);
    out.push_back(std::move(v));
  }
  return out;
}

std::map<std::int64_t, EpisodeInfo> AskArchive::episodes_by_memory(std::int64_t campaign_id) const {
  std::map<std::int64_t, EpisodeInfo> out;
  for (auto& e : episodes(campaign_id))
    if (e.em_episode_id) out.emplace(*e.em_episode_id, std::move(e));
  return out;
}

std::vector<recorder::TaskInstance> AskArchive::instances(std::int64_t campaign_id,
                                                          const std::string& task_type) const {
  if (!has_memories_) return {};
  recorder::TaskQuery query;
  query.task_type = task_type;
  for (const auto& [memory, episode] : episodes_by_memory(campaign_id))
    query.episodes.push_back(memory);
  if (query.episodes.empty()) return {};
  try {
    return recorder::query_task_instances(db(), query);
  } catch (const recorder::RecorderError& e) {
    throw AskError(path_.string() + ": " + e.what());
  }
}

void join_to(std::string& out, std::string_view separator, std::string_view item) {
  if (!out.empty()) out.append(separator);
  out.append(item);
}

std::pair<double, double> wilson_interval(std::int64_t successes, std::int64_t n) {
  return learners::wilson_interval(successes, n);
}

}  // namespace autoexp::experimenter
