// The learning schedule: batches wait for the models learned from all earlier batches,
// every episode records the model version it used, control episodes re-run batch-0 seeds,
// and a failed learner leaves the previous models in use without stopping the campaign.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <fstream>

#include "experimenter/campaign.h"
#include "experimenter/model_schedule.h"
#include "experimenter/progress.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::experiment_from;
using autoexp::experimenter::testing::scratch_dir;
using autoexp::experimenter::testing::testdata;

namespace {

std::string text_of(const std::filesystem::path& db, const std::string& sql) {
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

std::string yaml(bool failing_learner) {
  const std::string learner = (testdata() / "workers" / "learner.sh").string();
  return "workers:\n"
         "  - command: workers/models_env.sh\n"
         "    checklist: [{name: done, matchmode: match, template: 'worker: done'}]\n"
         "task-variances:\n"
         "  meal: {label: Meal, value-type: [choice], items: [[B, b], [L, l], [D, d]], default: "
         "[b]}\n"
         "campaign:\n"
         "  episodes: 9\n"
         "  jobs: 2\n"
         "  seed: 4\n"
         "  learning:\n"
         "    batch-episodes: 3\n"
         "    control-share: 0.34\n"
         "    command: [" +
         learner + ", --out, '{out}', --until, '{until}'" + (failing_learner ? ", --fail" : "") +
         "]\n";
}

}  // namespace

TEST_CASE("learner placeholders are expanded", "[learning]") {
  CHECK(expand_learner_command({"{autoexp}", "learn", "--out={out}", "{until}{until}"},
                               {{"autoexp", "/bin/a"}, {"out", "/m/v1"}, {"until", "6"}}) ==
        std::vector<std::string>{"/bin/a", "learn", "--out=/m/v1", "66"});
}

TEST_CASE("each batch runs with the models learned from the batches before it", "[learning]") {
  const auto dir = scratch_dir("batches");
  RunOptions o;
  o.archive = dir / "archive.db";
  const RunSummary s = run_campaign(experiment_from(yaml(false)), o);
  REQUIRE(count_of(s.status.by_status, "completed") == 9);
  const auto& db = *o.archive;
  CHECK(text_of(db,
                "SELECT group_concat(model_version, ',') FROM (SELECT model_version FROM "
                "episodes ORDER BY episode_index)") == ",,,v1,v1,v1,v2,v2,v2");
  CHECK(text_of(db,
                "SELECT group_concat(version || ':' || source_episodes || ':' || status, ' ') "
                "FROM model_versions") == "v1:3:built v2:6:built");
  // A batch's learner ran after every earlier episode ended and before the batch began.
  CHECK(text_of(db,
                "SELECT (SELECT built_at FROM model_versions WHERE version = 'v1') >= (SELECT "
                "max(ended_at) FROM episodes WHERE episode_index < 3) AND (SELECT built_at FROM "
                "model_versions WHERE version = 'v1') <= (SELECT min(started_at) FROM episodes "
                "WHERE episode_index BETWEEN 3 AND 5)") == "1");
  // Workers got the model directory in AUTOEXP_MODELS.
  const auto v2 = text_of(db, "SELECT directory FROM model_versions WHERE version = 'v2'");
  std::ifstream log(text_of(db, "SELECT episode_dir FROM episodes WHERE episode_index = 7") +
                    "/episode.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  CHECK(text.find("models=" + v2) != std::string::npos);
  CHECK(std::filesystem::exists(std::filesystem::path(v2) / "manifest.json"));
  // One control episode per later batch re-runs episode 0's seed and variance.
  CHECK(text_of(db, "SELECT group_concat(episode_index, ',') FROM episodes WHERE is_control") ==
        "3,6");
  CHECK(text_of(db,
                "SELECT count(*) FROM episodes c JOIN episodes o ON o.id = c.control_of WHERE "
                "c.is_control AND o.episode_index = 0 AND o.seed = c.seed AND o.variance_json "
                "= c.variance_json") == "2");
}

TEST_CASE("a failed learner leaves the previous models in use and is reported", "[learning]") {
  const auto dir = scratch_dir("learnfail");
  RunOptions o;
  o.archive = dir / "archive.db";
  const RunSummary s = run_campaign(experiment_from(yaml(true)), o);
  CHECK(count_of(s.status.by_status, "completed") == 9);
  CHECK(text_of(*o.archive, "SELECT group_concat(status, ',') FROM model_versions") ==
        "failed,failed");
  CHECK(text_of(*o.archive, "SELECT detail FROM model_versions LIMIT 1")
            .find("learner exited with status 1") == 0);
  CHECK(text_of(*o.archive, "SELECT count(*) FROM episodes WHERE model_version = ''") == "9");
}
