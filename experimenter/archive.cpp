// Supervisor tables of the campaign archive: every change is one transaction.
#include "experimenter/archive.h"

#include <sqlite3.h>

#include <deque>

#include "experimenter/internal/sqlite.h"

namespace autoexp::experimenter {

extern const char* const kSupervisorSchemaSql;  // experimenter/schema.sql, embedded

using internal::Connection;
using internal::Statement;
using internal::Transaction;

namespace {

constexpr int kSchemaVersion = 1;

// SQLite integers are signed 64-bit; seeds are unsigned: store the same bits.
std::int64_t to_db(std::uint64_t v) { return static_cast<std::int64_t>(v); }
std::uint64_t from_db(std::int64_t v) { return static_cast<std::uint64_t>(v); }

CampaignRecord read_campaign(const Statement& s) {
  CampaignRecord c;
  c.id = s.column_int(0);
  c.name = s.column_text(1);
  c.experiment_file = s.column_text(2);
  c.experiment_text = s.column_text(3);
  c.experiment_sha256 = s.column_text(4);
  c.settings = nlohmann::json::parse(s.column_text(5));
  c.seed = from_db(s.column_int(6));
  c.episodes_planned = static_cast<int>(s.column_int(7));
  c.state = s.column_text(8);
  c.created_at = s.column_double(9);
  return c;
}

constexpr const char* kCampaignColumns =
    "id, name, experiment_file, experiment_text, experiment_sha256, settings_json, seed, "
    "episodes_planned, state, created_at";

std::string json_text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::string sanitize_tail(const std::deque<std::string>& lines) {
  std::string joined;
  for (const auto& line : lines) {
    joined += line;
    joined += '\n';
  }
  // Replace invalid UTF-8 (binary garbage from a worker) so that every reader copes.
  std::string out;
  out.reserve(joined.size());
  const auto* p = reinterpret_cast<const unsigned char*>(joined.data());
  const std::size_t n = joined.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    std::size_t len = c < 0x80         ? 1
                      : (c >> 5) == 6  ? 2
                      : (c >> 4) == 14 ? 3
                      : (c >> 3) == 30 ? 4
                                       : 0;
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) ok = (p[i + k] & 0xC0) == 0x80;
    if (ok && len == 2 && c < 0xC2) ok = false;  // overlong
    if (ok && c == 0) ok = false;                // NUL would cut C strings
    if (ok) {
      out.append(joined, i, len);
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

Archive::Archive(const std::filesystem::path& path, bool create) : path_(path) {
  if (create && path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
      throw internal::SqliteError(path.parent_path().string() +
                                  ": cannot create archive directory: " + ec.message());
  }
  if (!create && !std::filesystem::exists(path))
    throw internal::SqliteError(path.string() + ": no such archive");
  db_ = std::make_unique<Connection>(path, create);
  Transaction t(*db_);
  db_->exec(kSupervisorSchemaSql);
  Statement version(db_->get(), "SELECT version FROM supervisor_schema");
  if (!version.step()) {
    Statement(db_->get(), "INSERT INTO supervisor_schema(version) VALUES (?)")
        .bind(1, kSchemaVersion)
        .run();
  } else if (version.column_int(0) != kSchemaVersion) {
    throw internal::SqliteError(path.string() + ": archive schema version " +
                                std::to_string(version.column_int(0)) + "; expected " +
                                std::to_string(kSchemaVersion));
  }
  t.commit();
}

Archive::~Archive() = default;

sqlite3* Archive::handle() { return db_->get(); }

std::optional<CampaignRecord> Archive::latest_campaign(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(), std::string("SELECT ") + kCampaignColumns +
                              " FROM campaigns WHERE name = ? ORDER BY id DESC LIMIT 1");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return read_campaign(s);
}

std::optional<CampaignRecord> Archive::campaign(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              std::string("SELECT ") + kCampaignColumns + " FROM campaigns WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_campaign(s);
}

std::vector<CampaignRecord> Archive::campaigns() {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              std::string("SELECT ") + kCampaignColumns + " FROM campaigns ORDER BY id");
  std::vector<CampaignRecord> out;
  while (s.step()) out.push_back(read_campaign(s));
  return out;
}

std::int64_t Archive::create_campaign(CampaignRecord c, const Provenance& p,
                                      const std::vector<EpisodeRecord>& episodes) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  Statement insert(db_->get(),
                   "INSERT INTO campaigns(name, experiment_file, experiment_text, "
                   "experiment_sha256, settings_json, seed, episodes_planned, git_commit, "
                   "git_dirty, autoexp_version, mujoco_version, ompl_version, host, created_at, "
                   "state) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,'running')");
  std::optional<std::int64_t> dirty;
  if (p.git_dirty) dirty = *p.git_dirty ? 1 : 0;
  insert.bind(1, c.name)
      .bind(2, c.experiment_file)
      .bind(3, c.experiment_text)
      .bind(4, c.experiment_sha256)
      .bind(5, json_text(c.settings))
      .bind(6, to_db(c.seed))
      .bind(7, c.episodes_planned)
      .bind(8, p.git_commit)
      .bind(9, dirty)
      .bind(10, p.autoexp_version)
      .bind(11, p.mujoco_version)
      .bind(12, p.ompl_version)
      .bind(13, p.host)
      .bind(14, wall_now())
      .run();
  const std::int64_t id = sqlite3_last_insert_rowid(db_->get());
  Statement episode(db_->get(),
                    "INSERT INTO episodes(campaign_id, episode_index, seed, variance_json, "
                    "is_control, control_of) VALUES (?,?,?,?,?,?)");
  std::map<std::int64_t, std::int64_t> id_of_index;
  for (const auto& e : episodes) {
    episode.reset();
    episode.bind(1, id).bind(2, e.index).bind(3, to_db(e.seed)).bind(4, json_text(e.variance));
    episode.bind(5, e.is_control ? 1 : 0);
    const auto original = id_of_index.find(e.control_of_index);
    if (original == id_of_index.end())
      episode.bind(6, std::nullopt);
    else
      episode.bind(6, original->second);
    episode.run();
    id_of_index[e.index] = sqlite3_last_insert_rowid(db_->get());
  }
  t.commit();
  return id;
}

std::vector<EpisodeRecord> Archive::unfinished_episodes(std::int64_t campaign_id) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              "SELECT e.id, e.episode_index, e.seed, e.variance_json, e.status, e.attempts, "
              "e.model_version, e.is_control, "
              "(SELECT count(*) FROM episode_attempts a WHERE a.episode_id = e.id AND a.status "
              "IN ('timeout','crashed','setup-failed')) "
              "FROM episodes e WHERE e.campaign_id = ? AND e.status IN "
              "('planned','running','interrupted') ORDER BY e.episode_index");
  s.bind(1, campaign_id);
  std::vector<EpisodeRecord> out;
  while (s.step()) {
    EpisodeRecord e;
    e.id = s.column_int(0);
    e.campaign_id = campaign_id;
    e.index = s.column_int(1);
    e.seed = from_db(s.column_int(2));
    e.variance = nlohmann::json::parse(s.column_text(3));
    e.status = s.column_text(4);
    e.attempts = static_cast<int>(s.column_int(5));
    e.model_version = s.column_text(6);
    e.is_control = s.column_int(7) != 0;
    e.infrastructure_failures = static_cast<int>(s.column_int(8));
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<int> Archive::recover_interrupted(std::int64_t campaign_id) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  std::vector<int> groups;
  Statement s(db_->get(),
              "SELECT a.process_groups FROM episode_attempts a JOIN episodes e ON e.id = "
              "a.episode_id WHERE e.campaign_id = ? AND a.status = 'running' AND a.backend_job IS "
              "NULL");
  s.bind(1, campaign_id);
  while (s.step())
    for (const auto& g : nlohmann::json::parse(s.column_text(0))) groups.push_back(g.get<int>());
  Statement(db_->get(),
            "UPDATE episode_attempts SET status = 'interrupted', ended_at = ?, failure_detail = "
            "'supervisor died' WHERE status = 'running' AND backend_job IS NULL AND episode_id "
            "IN (SELECT id FROM episodes WHERE campaign_id = ?)")
      .bind(1, wall_now())
      .bind(2, campaign_id)
      .run();
  Statement(db_->get(),
            "UPDATE episodes SET status = 'interrupted' WHERE campaign_id = ? AND status = "
            "'running' AND NOT EXISTS (SELECT 1 FROM episode_attempts a WHERE a.episode_id = "
            "episodes.id AND a.status = 'running' AND a.backend_job IS NOT NULL)")
      .bind(1, campaign_id)
      .run();
  t.commit();
  return groups;
}

std::int64_t Archive::begin_attempt(const EpisodeRecord& e, int attempt,
                                    const std::filesystem::path& dir) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  const double now = wall_now();
  Statement(db_->get(),
            "INSERT INTO episode_attempts(episode_id, attempt, status, started_at, episode_dir) "
            "VALUES (?,?,'running',?,?)")
      .bind(1, e.id)
      .bind(2, attempt)
      .bind(3, now)
      .bind(4, dir.string())
      .run();
  const std::int64_t id = sqlite3_last_insert_rowid(db_->get());
  Statement(db_->get(),
            "UPDATE episodes SET status = 'running', attempts = ?, model_version = ?, "
            "started_at = coalesce(started_at, ?), episode_dir = ? WHERE id = ?")
      .bind(1, attempt)
      .bind(2, e.model_version)
      .bind(3, now)
      .bind(4, dir.string())
      .bind(5, e.id)
      .run();
  t.commit();
  return id;
}

void Archive::set_process_groups(std::int64_t attempt_id, const std::vector<int>& groups) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(), "UPDATE episode_attempts SET process_groups = ? WHERE id = ?")
      .bind(1, nlohmann::json(groups).dump())
      .bind(2, attempt_id)
      .run();
}

void Archive::finish_attempt(const EpisodeRecord& e, std::int64_t attempt_id,
                             const EpisodeResult& r, bool final,
                             const std::filesystem::path& episode_db,
                             const IngestFunction& ingest) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  const std::string status = to_string(r.status);
  Statement(db_->get(),
            "UPDATE episode_attempts SET status = ?, ended_at = ?, process_groups = '[]', "
            "output_tail = ?, failure_worker = ?, failure_detail = ? WHERE id = ?")
      .bind(1, status)
      .bind(2, r.ended_at)
      .bind(3, sanitize_tail(r.tail))
      .bind(4, r.failure_worker)
      .bind(5, r.failure_detail)
      .bind(6, attempt_id)
      .run();
  Statement worker(db_->get(),
                   "INSERT INTO worker_runs(attempt_id, role, position, command, argv_json, "
                   "status, exit_code, signal, checklist_json, missing_items, quithook, "
                   "started_at, ended_at) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
  for (const auto& w : r.workers) {
    nlohmann::json checklist = nlohmann::json::object();
    for (const auto& [name, seconds] : w.checklist_times) checklist[name] = seconds;
    worker.reset();
    worker.bind(1, attempt_id).bind(2, w.role).bind(3, w.position).bind(4, w.command);
    worker.bind(5, json_text(w.argv)).bind(6, w.status);
    worker.bind(7, w.exit_code).bind(8, w.signal);
    worker.bind(9, json_text(checklist)).bind(10, json_text(w.missing));
    if (w.quithook.empty())
      worker.bind(11, std::nullopt);
    else
      worker.bind(11, w.quithook);
    worker.bind(12, w.started_at).bind(13, w.ended_at).run();
  }
  if (final) {
    IngestOutcome ingested;
    std::optional<std::string> ingest_error;
    std::error_code ec;
    if (ingest && std::filesystem::exists(episode_db, ec)) {
      const std::string key =
          "campaign " + std::to_string(e.campaign_id) + " episode " + std::to_string(e.index);
      try {
        ingested = ingest(db_->get(), episode_db, key);
      } catch (const std::exception& error) {
        // The recorder rolled its own part back; the episode is still final, with the reason.
        ingest_error = error.what();
      }
    }
    Statement(db_->get(),
              "UPDATE episodes SET status = ?, ended_at = ?, failure_worker = ?, "
              "failure_detail = ?, task_outcome = ?, ingested = ?, em_episode_id = ?, "
              "ingest_error = ? WHERE id = ?")
        .bind(1, status)
        .bind(2, r.ended_at)
        .bind(3, r.failure_worker)
        .bind(4, r.failure_detail)
        .bind(5, ingested.task_outcome)
        .bind(6, ingested.em_episode_id ? 1 : 0)
        .bind(7, ingested.em_episode_id)
        .bind(8, ingest_error)
        .bind(9, e.id)
        .run();
  } else {
    Statement(db_->get(), "UPDATE episodes SET status = ? WHERE id = ?")
        .bind(1, r.status == RunStatus::kInterrupted ? "interrupted" : "planned")
        .bind(2, e.id)
        .run();
  }
  t.commit();
}

void Archive::set_campaign_state(std::int64_t campaign_id, const std::string& state) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(),
            "UPDATE campaigns SET state = ?, finished_at = CASE WHEN ? = 'finished' THEN ? ELSE "
            "finished_at END WHERE id = ?")
      .bind(1, state)
      .bind(2, state)
      .bind(3, wall_now())
      .bind(4, campaign_id)
      .run();
}

void Archive::add_model_version(std::int64_t campaign_id, const ModelVersion& m) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(),
            "INSERT INTO model_versions(campaign_id, version, batch, directory, built_at, "
            "source_episodes, status, detail) VALUES (?,?,?,?,?,?,?,?)")
      .bind(1, campaign_id)
      .bind(2, m.version)
      .bind(3, m.batch)
      .bind(4, m.directory.string())
      .bind(5, wall_now())
      .bind(6, m.source_episodes)
      .bind(7, m.status)
      .bind(8, m.detail)
      .run();
}

std::vector<ModelVersion> Archive::model_versions(std::int64_t campaign_id) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              "SELECT version, batch, directory, source_episodes, status, coalesce(detail, '') "
              "FROM model_versions WHERE campaign_id = ? ORDER BY id");
  s.bind(1, campaign_id);
  std::vector<ModelVersion> out;
  while (s.step()) {
    ModelVersion m;
    m.version = s.column_text(0);
    m.batch = static_cast<int>(s.column_int(1));
    m.directory = s.column_text(2);
    m.source_episodes = static_cast<int>(s.column_int(3));
    m.status = s.column_text(4);
    m.detail = s.column_text(5);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<Archive::RunningAttempt> Archive::running_backend_attempts(std::int64_t campaign_id) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              "SELECT e.id, e.episode_index, e.seed, e.variance_json, e.status, e.attempts, "
              "e.model_version, e.is_control, "
              "(SELECT count(*) FROM episode_attempts x WHERE x.episode_id = e.id AND x.status "
              "IN ('timeout','crashed','setup-failed')), a.id, a.attempt, a.episode_dir, "
              "a.backend_job FROM episode_attempts a JOIN episodes e ON e.id = a.episode_id "
              "WHERE e.campaign_id = ? AND a.status = 'running' AND a.backend_job IS NOT NULL "
              "ORDER BY e.episode_index");
  s.bind(1, campaign_id);
  std::vector<RunningAttempt> out;
  while (s.step()) {
    RunningAttempt r;
    EpisodeRecord& e = r.episode;
    e.id = s.column_int(0);
    e.campaign_id = campaign_id;
    e.index = s.column_int(1);
    e.seed = from_db(s.column_int(2));
    e.variance = nlohmann::json::parse(s.column_text(3));
    e.status = s.column_text(4);
    e.attempts = static_cast<int>(s.column_int(5));
    e.model_version = s.column_text(6);
    e.is_control = s.column_int(7) != 0;
    e.infrastructure_failures = static_cast<int>(s.column_int(8));
    r.attempt_id = s.column_int(9);
    r.attempt = static_cast<int>(s.column_int(10));
    r.dir = s.column_text(11);
    r.backend_job = s.column_text(12);
    out.push_back(std::move(r));
  }
  return out;
}

std::int64_t Archive::add_submission(std::int64_t campaign_id, const std::string& job_name,
                                     const std::filesystem::path& manifest, int tasks) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(),
            "INSERT INTO slurm_submissions(campaign_id, job_name, manifest, tasks, submitted_at) "
            "VALUES (?,?,?,?,?)")
      .bind(1, campaign_id)
      .bind(2, job_name)
      .bind(3, manifest.string())
      .bind(4, tasks)
      .bind(5, wall_now())
      .run();
  return sqlite3_last_insert_rowid(db_->get());
}

void Archive::set_submission_job(std::int64_t submission_id, const std::string& job_id) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(), "UPDATE slurm_submissions SET job_id = ? WHERE id = ?")
      .bind(1, job_id)
      .bind(2, submission_id)
      .run();
}

std::vector<Archive::Submission> Archive::submissions(std::int64_t campaign_id) {
  std::lock_guard lock(mutex_);
  Statement s(db_->get(),
              "SELECT id, job_name, coalesce(job_id, '') FROM slurm_submissions WHERE "
              "campaign_id = ? ORDER BY id");
  s.bind(1, campaign_id);
  std::vector<Submission> out;
  while (s.step()) out.push_back({s.column_int(0), s.column_text(1), s.column_text(2)});
  return out;
}

void Archive::set_backend_job(std::int64_t attempt_id, const std::string& backend_job) {
  std::lock_guard lock(mutex_);
  Statement(db_->get(), "UPDATE episode_attempts SET backend_job = ? WHERE id = ?")
      .bind(1, backend_job)
      .bind(2, attempt_id)
      .run();
}

CampaignStatus Archive::status(std::int64_t campaign_id) {
  CampaignStatus st;
  {
    auto c = campaign(campaign_id);
    if (!c)
      throw internal::SqliteError(path_.string() + ": no campaign " + std::to_string(campaign_id));
    st.campaign = *c;
  }
  std::lock_guard lock(mutex_);
  Statement by_status(db_->get(),
                      "SELECT status, count(*) FROM episodes WHERE campaign_id = ? GROUP BY status "
                      "ORDER BY status");
  by_status.bind(1, campaign_id);
  while (by_status.step()) {
    const int n = static_cast<int>(by_status.column_int(1));
    st.by_status[by_status.column_text(0)] = n;
    st.episodes += n;
  }
  Statement totals(db_->get(),
                   "SELECT coalesce(sum(attempts),0), coalesce(sum(attempts > 1),0), "
                   "coalesce(sum(ingested),0), coalesce(min(started_at),0), "
                   "coalesce(max(ended_at),0) FROM episodes WHERE campaign_id = ?");
  totals.bind(1, campaign_id);
  if (totals.step()) {
    st.attempts = static_cast<int>(totals.column_int(0));
    st.retried_episodes = static_cast<int>(totals.column_int(1));
    st.ingested = static_cast<int>(totals.column_int(2));
    st.first_start = totals.column_double(3);
    st.last_end = totals.column_double(4);
  }
  // Duplicates: an index with two rows, or an episode with two attempts that both ran to
  // a task result (completed). Either would mean an episode was counted twice.
  Statement duplicates(db_->get(),
                       "SELECT (SELECT count(*) FROM (SELECT episode_index FROM episodes WHERE "
                       "campaign_id = ?1 GROUP BY episode_index HAVING count(*) > 1)) + "
                       "(SELECT count(*) FROM (SELECT a.episode_id FROM episode_attempts a JOIN "
                       "episodes e ON e.id = a.episode_id WHERE e.campaign_id = ?1 AND a.status "
                       "= 'completed' GROUP BY a.episode_id HAVING count(*) > 1))");
  duplicates.bind(1, campaign_id);
  if (duplicates.step()) st.duplicates = static_cast<int>(duplicates.column_int(0));
  return st;
}

}  // namespace autoexp::experimenter
