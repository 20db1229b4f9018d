-- The episodic-memory (EM) tables of autoexp (thesis 5.4, Tables 3.1 and 5.1).
--
-- One schema for both files that hold EMs: the per-episode `episode.db` a worker writes
-- (usually one episode) and the campaign archive the supervisor ingests them into (any
-- number of episodes, next to the supervisor's own campaigns/episodes tables of
-- experimenter/schema.sql). Every row below belongs to one memory, `em_episodes.id`;
-- all other ids are local to that memory, so copying a memory keeps them unchanged.
--
-- Times: `*_sim` are seconds of simulated time from the recorder's injected clock (they
-- make records deterministic); `*_wall` are wall-clock seconds since the Unix epoch,
-- kept beside them for the curious and never used in exports. Both are NULL when the
-- source (e.g. an imported OWL file) did not have them.
-- `individual` columns hold the OWL individual name an imported memory used, so that a
-- re-export names things as the original did; '' means "derive a name on export".

-- Schema version of these tables (one row). Bumped on incompatible changes.
CREATE TABLE IF NOT EXISTS em_schema (
  version INTEGER NOT NULL
);

-- One row per episodic memory.
CREATE TABLE IF NOT EXISTS em_episodes (
  id            INTEGER PRIMARY KEY,
  source_key    TEXT NOT NULL UNIQUE,      -- identity: "campaign 3 episode 17", "owl:FILE#NAME"
  origin        TEXT NOT NULL DEFAULT '',  -- file it was copied from ('' when recorded here)
  complete      INTEGER NOT NULL DEFAULT 0,-- 1 once the recorder closed the memory cleanly;
                                           -- 0 when the worker died while recording
  outcome       TEXT NOT NULL DEFAULT '',  -- task outcome the worker set (metadata "outcome")
  individual    TEXT NOT NULL DEFAULT '',  -- OWL name of the RobotExperiment
  start_sim     REAL,                      -- start of the first task context
  end_sim       REAL,                      -- end of the episode (finish) or last context
  start_wall    REAL,
  end_wall      REAL,
  task_count    INTEGER NOT NULL DEFAULT 0,-- rows in em_contexts (kept up to date on close)
  failure_count INTEGER NOT NULL DEFAULT 0,-- rows in em_failures
  stored_wall   REAL,                      -- when this row was written (ingest/import)
  summarized    INTEGER NOT NULL DEFAULT 0 -- 1 when em_task_summary holds its rows
);

-- set-meta-data: free key/value pairs of a memory (experiment name, seed, variance, ...).
CREATE TABLE IF NOT EXISTS em_metadata (
  episode_id INTEGER NOT NULL,
  key        TEXT NOT NULL,
  value      TEXT NOT NULL,
  PRIMARY KEY (episode_id, key)
) WITHOUT ROWID;

-- The hierarchical task tree: one row per task context (begin-context/end-context).
-- Context ids count 1, 2, ... in the order the contexts began, which is the depth-first
-- pre-order of the tree.
CREATE TABLE IF NOT EXISTS em_contexts (
  episode_id    INTEGER NOT NULL,
  id            INTEGER NOT NULL,
  parent_id     INTEGER NOT NULL,          -- enclosing context; 0 for top-level contexts
  sibling_index INTEGER NOT NULL,          -- 0-based order among the parent's children
  task_type     TEXT NOT NULL,             -- taskContext, e.g. "REPLACEABLE-FUNCTION-NAVIGATE"
  owl_class     TEXT NOT NULL DEFAULT 'CRAMAction', -- KnowRob class (CRAMAction, BaseMovement,..)
  start_sim     REAL NOT NULL,
  end_sim       REAL,                      -- NULL while open (memory incomplete)
  start_wall    REAL,
  end_wall      REAL,
  success       INTEGER,                   -- 1 success, 0 failure, NULL while open
  failure_class TEXT NOT NULL DEFAULT '',  -- why it failed ('' on success), e.g. ObjectNotFound
  individual    TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (episode_id, id)
) WITHOUT ROWID;
CREATE INDEX IF NOT EXISTS em_contexts_by_type ON em_contexts (task_type);

-- annotate-parameter: named, typed values of a context. `seq` numbers the annotations of a
-- memory in the order they were made. `kind`: rtp (Relevant Task Parameter, what learners
-- use), argument (call parameter of the plan), result (returned value), annotation (any
-- other note, e.g. CALLPATTERN). `value_type`: number (REAL), nominal (TEXT), bool
-- (INTEGER 0/1), pose (TEXT, JSON {"frame","x","y","z","qx","qy","qz","qw"}; metres and a
-- unit quaternion). `latest_context` is the highest context id begun when the annotation
-- was made: an ancestor's parameter is active for a descendant D iff latest_context < D.id.
CREATE TABLE IF NOT EXISTS em_parameters (
  episode_id     INTEGER NOT NULL,
  context_id     INTEGER NOT NULL,
  seq            INTEGER NOT NULL,
  kind           TEXT NOT NULL,
  name           TEXT NOT NULL,
  value_type     TEXT NOT NULL,
  value,                                   -- no affinity: REAL, INTEGER or TEXT as stored
  latest_context INTEGER NOT NULL,
  time_sim       REAL,
  time_wall      REAL,
  PRIMARY KEY (episode_id, context_id, seq)
) WITHOUT ROWID;

-- Designators: nested key/value trees (JSON object in `body`).
CREATE TABLE IF NOT EXISTS em_designators (
  episode_id  INTEGER NOT NULL,
  id          INTEGER NOT NULL,
  owl_class   TEXT NOT NULL DEFAULT 'CRAMDesignator',
  body        TEXT NOT NULL DEFAULT '{}',
  time_sim    REAL,                        -- creation
  time_wall   REAL,
  individual  TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (episode_id, id)
) WITHOUT ROWID;

-- add-designator: a designator attached to a context with a purpose (perceptionRequest,
-- perceptionResult, parameterAnnotation, failureHandlingClauses, ...).
CREATE TABLE IF NOT EXISTS em_designator_uses (
  episode_id    INTEGER NOT NULL,
  seq           INTEGER NOT NULL,
  designator_id INTEGER NOT NULL,
  context_id    INTEGER NOT NULL,
  purpose       TEXT NOT NULL,
  time_sim      REAL,
  time_wall     REAL,
  PRIMARY KEY (episode_id, seq)
) WITHOUT ROWID;

-- equate-designators: `later_id` describes the same entity as `earlier_id` (a linear list).
CREATE TABLE IF NOT EXISTS em_designator_links (
  episode_id INTEGER NOT NULL,
  earlier_id INTEGER NOT NULL,
  later_id   INTEGER NOT NULL,
  time_sim   REAL,
  time_wall  REAL,
  PRIMARY KEY (episode_id, earlier_id, later_id)
) WITHOUT ROWID;

-- add-failure: a failure instance thrown in a context.
CREATE TABLE IF NOT EXISTS em_failures (
  episode_id    INTEGER NOT NULL,
  id            INTEGER NOT NULL,
  context_id    INTEGER NOT NULL,          -- context that threw it
  failure_class TEXT NOT NULL,             -- e.g. ObjectNotFound, LocationNotReached
  message       TEXT NOT NULL DEFAULT '',  -- e.g. "CRAM-PLAN-FAILURES:OBJECT-NOT-FOUND"
  time_sim      REAL,
  time_wall     REAL,
  individual    TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (episode_id, id)
) WITHOUT ROWID;

-- catch-failure / rethrow-failure: which context caught a failure, and which rethrew it.
-- A rethrow chain reads in `seq` order: caught by A, rethrown by A, caught by B, ...
CREATE TABLE IF NOT EXISTS em_failure_handling (
  episode_id INTEGER NOT NULL,
  seq        INTEGER NOT NULL,
  failure_id INTEGER NOT NULL,
  context_id INTEGER NOT NULL,
  action     TEXT NOT NULL,                -- caught | rethrown
  time_sim   REAL,
  time_wall  REAL,
  PRIMARY KEY (episode_id, seq)
) WITHOUT ROWID;

-- add-object: an object attached to a context with a purpose (objectActedOn, ...).
CREATE TABLE IF NOT EXISTS em_objects (
  episode_id  INTEGER NOT NULL,
  seq         INTEGER NOT NULL,
  context_id  INTEGER NOT NULL,
  purpose     TEXT NOT NULL,
  name        TEXT NOT NULL,               -- the object's identity in the world, e.g. "cup_1"
  object_type TEXT NOT NULL,               -- KnowRob class, e.g. "Cup"
  properties  TEXT NOT NULL DEFAULT '{}',  -- JSON object (pose, extents, colour, ...)
  time_sim    REAL,
  time_wall   REAL,
  individual  TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (episode_id, seq)
) WITHOUT ROWID;

-- add-image: a camera image file (path as given, usually relative to the episode
-- directory) taken while a context ran.
CREATE TABLE IF NOT EXISTS em_images (
  episode_id INTEGER NOT NULL,
  seq        INTEGER NOT NULL,
  context_id INTEGER NOT NULL,
  file       TEXT NOT NULL,
  camera     TEXT NOT NULL,
  time_sim   REAL,
  time_wall  REAL,
  individual TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (episode_id, seq)
) WITHOUT ROWID;

-- Throttled kinematic transforms (tf): child_frame_id's pose in frame_id, stored only when
-- it moved more than a threshold since its last stored sample or a keep-alive period of
-- simulated time passed. Metres; unit quaternion (qx, qy, qz, qw).
CREATE TABLE IF NOT EXISTS em_transforms (
  episode_id     INTEGER NOT NULL,
  seq            INTEGER NOT NULL,
  frame_id       TEXT NOT NULL,
  child_frame_id TEXT NOT NULL,
  time_sim       REAL NOT NULL,
  time_wall      REAL,
  x  REAL NOT NULL, y  REAL NOT NULL, z  REAL NOT NULL,
  qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL, qw REAL NOT NULL,
  PRIMARY KEY (episode_id, seq)
) WITHOUT ROWID;

-- Derived rows for fast statistics (thesis Table 7.2) over large archives: per memory and
-- task type, the number of contexts, the durations of those that ended and the failures
-- thrown in them. Written together with the memory by ingest and import (store_episode);
-- statistics read em_contexts directly for memories without them (em_episodes.summarized
-- = 0, e.g. an episode.db still being written).
CREATE TABLE IF NOT EXISTS em_task_summary (
  episode_id  INTEGER NOT NULL,
  task_type   TEXT NOT NULL,
  occurrences INTEGER NOT NULL,
  durations   BLOB NOT NULL,              -- simulated seconds (end - start) of the contexts
                                          -- that ended, in id order: 8-byte little-endian
                                          -- IEEE-754 doubles
  failures    BLOB NOT NULL,              -- failures thrown in them, per class: repeated
                                          -- (class length uint32, class bytes, count uint64),
                                          -- little-endian, by class
  PRIMARY KEY (episode_id, task_type)
) WITHOUT ROWID;
