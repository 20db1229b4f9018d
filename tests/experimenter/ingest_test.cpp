// The supervisor ingests each finished episode's episode.db into the archive in the same
// transaction that makes the episode final; a broken file leaves a clear reason.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include "autoexp/build_info.h"
#include "experimenter/campaign.h"
#include "experimenter/ingest_glue.h"
#include "experimenter/progress.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::experiment_from;
using autoexp::experimenter::testing::scratch_dir;

namespace {

std::string query_text(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  std::string value = "<none>";
  if (sqlite3_prepare_v2(raw, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_text(stmt, 0))
    value = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  sqlite3_finalize(stmt);
  sqlite3_close(raw);
  return value;
}

std::string worker_yaml(const std::string& argument) {
  const auto worker = std::filesystem::path(autoexp::kBuildDir) / "bin" / "em_worker";
  return "workers:\n  - command: " + worker.string() + "\n" +
         (argument.empty() ? "" : "    parameters: [" + argument + "]\n") +
         "    checklist: [{name: done, matchmode: match, template: 'worker: done'}]\n"
         "campaign: {episodes: 3, jobs: 2, seed: 3}\n";
}

}  // namespace

TEST_CASE("finished episodes' memories are ingested into the archive", "[ingest]") {
  const auto dir = scratch_dir("ingest");
  RunOptions o;
  o.archive = dir / "archive.db";
  o.ingest = recorder_ingest();
  const RunSummary s = run_campaign(experiment_from(worker_yaml("")), o);
  CHECK(s.status.ingested == 3);
  CHECK(query_text(*o.archive, "SELECT count(*) FROM episodes WHERE task_outcome = 'table-set'") ==
        "3");
  CHECK(query_text(*o.archive, "SELECT count(DISTINCT em_episode_id) FROM episodes") == "3");
  CHECK(query_text(*o.archive, "SELECT count(*) FROM episodes WHERE ingest_error IS NOT NULL") ==
        "0");
}

TEST_CASE("a broken episode.db is reported and changes nothing else", "[ingest]") {
  const auto dir = scratch_dir("ingestbad");
  RunOptions o;
  o.archive = dir / "archive.db";
  o.ingest = recorder_ingest();
  const RunSummary s = run_campaign(experiment_from(worker_yaml("garbage")), o);
  CHECK(count_of(s.status.by_status, "completed") == 3);
  CHECK(s.status.ingested == 0);
  const std::string error = query_text(*o.archive, "SELECT ingest_error FROM episodes LIMIT 1");
  CHECK(error.find("episode.db") != std::string::npos);
}
