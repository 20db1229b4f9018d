-- Supervisor tables of the campaign archive (SQLite, WAL, written only by the supervisor).
-- The episodic-memory tables (task tree, parameters, failures, ...) are the recorder's:
-- recorder/schema.sql. Both live in the same archive file; `episodes.id` is the key the
-- recorder's rows refer to. Times: wall clock, seconds since the Unix epoch (REAL).

CREATE TABLE IF NOT EXISTS supervisor_schema (
  version INTEGER NOT NULL               -- bumped on incompatible changes
);

-- One row per campaign: an experiment description run with fixed settings.
CREATE TABLE IF NOT EXISTS campaigns (
  id                INTEGER PRIMARY KEY,
  name              TEXT NOT NULL,       -- experiment file stem, e.g. "tablesetting"
  experiment_file   TEXT NOT NULL,       -- absolute path when the campaign was created
  experiment_text   TEXT NOT NULL,       -- exact contents of the description
  experiment_sha256 TEXT NOT NULL,       -- hex SHA-256 of experiment_text
  settings_json     TEXT NOT NULL,       -- effective settings (episodes, seed, --set, ...)
  seed              INTEGER NOT NULL,    -- campaign seed (uint64 stored as int64 bits)
  episodes_planned  INTEGER NOT NULL,
  git_commit        TEXT,                -- HEAD of the repository holding the file, NULL if none
  git_dirty         INTEGER,             -- 1 when that working tree had changes, NULL if no repo
  autoexp_version   TEXT NOT NULL,
  mujoco_version    TEXT NOT NULL,
  ompl_version      TEXT NOT NULL,
  host              TEXT NOT NULL,
  created_at        REAL NOT NULL,
  finished_at       REAL,                -- set when every episode is final
  state             TEXT NOT NULL DEFAULT 'running'  -- running | finished | stopped
);

-- One row per episode (index) of a campaign, written as 'planned' before any worker runs.
-- status: planned | running | interrupted (re-run on resume) | completed | timeout |
--         quithook | crashed | setup-failed (final).
CREATE TABLE IF NOT EXISTS episodes (
  id              INTEGER PRIMARY KEY,
  campaign_id     INTEGER NOT NULL REFERENCES campaigns(id),
  episode_index   INTEGER NOT NULL,
  seed            INTEGER NOT NULL,      -- episode seed (uint64 bits), see learners/random.h
  variance_json   TEXT NOT NULL,         -- sampled task variance, sorted keys
  model_version   TEXT NOT NULL DEFAULT '',  -- models used; '' before the first build
  status          TEXT NOT NULL DEFAULT 'planned',
  attempts        INTEGER NOT NULL DEFAULT 0,
  is_control      INTEGER NOT NULL DEFAULT 0, -- re-run of a batch-0 seed (experience loop)
  control_of      INTEGER REFERENCES episodes(id),
  started_at      REAL,
  ended_at        REAL,
  episode_dir     TEXT,                  -- directory of the final attempt
  failure_worker  TEXT,                  -- which worker ended the episode, if it failed
  failure_detail  TEXT,                  -- e.g. the checklist item missing, the quit hook
  task_outcome    TEXT,                  -- outcome recorded in episode.db, if ingested
  ingested        INTEGER NOT NULL DEFAULT 0,  -- 1 once episode.db was copied in
  em_episode_id   INTEGER,               -- the recorder's id of the ingested memory
  ingest_error    TEXT,                  -- why episode.db could not be ingested, if so
  UNIQUE (campaign_id, episode_index)
);
CREATE INDEX IF NOT EXISTS episodes_by_status ON episodes(campaign_id, status);

-- One row per attempt of an episode (retries of infrastructure failures, resumed runs).
CREATE TABLE IF NOT EXISTS episode_attempts (
  id             INTEGER PRIMARY KEY,
  episode_id     INTEGER NOT NULL REFERENCES episodes(id),
  attempt        INTEGER NOT NULL,       -- 1, 2, ...
  status         TEXT NOT NULL,          -- running, then the run status of this attempt
  started_at     REAL NOT NULL,
  ended_at       REAL,
  episode_dir    TEXT NOT NULL,
  process_groups TEXT NOT NULL DEFAULT '[]',  -- JSON [pgid, ...] while running (for resume)
  output_tail    TEXT NOT NULL DEFAULT '',    -- last lines of all worker output
  failure_worker TEXT,
  failure_detail TEXT,
  backend_job    TEXT,                   -- Slurm: "s<submission>:<array task>"; NULL = local
  UNIQUE (episode_id, attempt)
);

-- Slurm backend: one row per job-array submission.
CREATE TABLE IF NOT EXISTS slurm_submissions (
  id           INTEGER PRIMARY KEY,
  campaign_id  INTEGER NOT NULL REFERENCES campaigns(id),
  job_name     TEXT NOT NULL,            -- autoexp-c<campaign>-s<id>, to find it again
  job_id       TEXT,                     -- set once sbatch answered
  manifest     TEXT NOT NULL,            -- JSON file the array tasks read
  tasks        INTEGER NOT NULL,
  submitted_at REAL NOT NULL
);

-- One row per worker or cleaner process of an attempt.
CREATE TABLE IF NOT EXISTS worker_runs (
  attempt_id      INTEGER NOT NULL REFERENCES episode_attempts(id),
  role            TEXT NOT NULL,         -- worker | cleaner
  position        INTEGER NOT NULL,      -- order in the description, 0-based
  command         TEXT NOT NULL,
  argv_json       TEXT NOT NULL,
  status          TEXT NOT NULL,         -- completed | timeout | quithook | crashed |
                                         -- setup-failed | not-started | stopped
  exit_code       INTEGER,               -- exit status, NULL if killed by a signal
  signal          INTEGER,               -- terminating signal, NULL if it exited
  checklist_json  TEXT NOT NULL,         -- {"item": seconds after start, ...}
  missing_items   TEXT NOT NULL DEFAULT '[]',
  quithook        TEXT,                  -- name of the quit hook that fired
  started_at      REAL,
  ended_at        REAL,
  PRIMARY KEY (attempt_id, role, position)
);

-- Model versions built by the learner (experience loop).
-- A failed build leaves the previous models in use (its row says why).
CREATE TABLE IF NOT EXISTS model_versions (
  id            INTEGER PRIMARY KEY,
  campaign_id   INTEGER REFERENCES campaigns(id),
  version       TEXT NOT NULL,           -- "v<batch>" or "nightly-<date>"
  batch         INTEGER NOT NULL,        -- first batch that may use it
  directory     TEXT NOT NULL,
  built_at      REAL NOT NULL,
  source_episodes INTEGER NOT NULL,      -- learned from episodes with index < this
  status        TEXT NOT NULL,           -- built | failed
  detail        TEXT,                    -- learner log file, and why it failed
  UNIQUE (campaign_id, version)
);
