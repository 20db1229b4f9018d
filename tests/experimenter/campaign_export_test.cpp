// Whole-campaign exports: one row per finished task instance, CSV/ARFF/JSON agree.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <sstream>

#include "experimenter/campaign_export.h"
#include "morning_support.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::autoexp_binary;
using autoexp::experimenter::testing::morning_archive;
using autoexp::experimenter::testing::run_program;

namespace {

std::int64_t finished_contexts(const AskArchive& a, const std::string& task = {}) {
  const std::string sql =
      "SELECT count(*) FROM em_contexts c JOIN em_episodes m ON m.id = c.episode_id WHERE "
      "m.complete = 1 AND c.end_sim IS NOT NULL" +
      (task.empty() ? std::string() : " AND c.task_type = '" + task + "'");
  sqlite3_stmt* s = nullptr;
  REQUIRE(sqlite3_prepare_v2(a.db(), sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(s) == SQLITE_ROW);
  const auto n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  return n;
}

// Fields of one ARFF data line (quotes respected).
std::size_t arff_fields(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (quoted && line[i] == '\\') {
      ++i;
    } else if (line[i] == '\'') {
      quoted = !quoted;
    } else if (!quoted && line[i] == ',') {
      ++n;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("one row per task instance with episode, variance, RTPs and outcome", "[export]") {
  const AskArchive a(morning_archive());
  const ExportTable t = campaign_table(a, {});
  CHECK(static_cast<std::int64_t>(t.rows.size()) == finished_contexts(a));
  CHECK(t.columns.front() == "campaign");
  CHECK(t.columns.back() == "outcome");
  for (const char* c :
       {"seed", "variance_mealtime", "variance_attendants", "task", "path", "duration_s",
        "object_type", "arm", "base_pose_relative_x", "base_pose_relative_yaw", "location"})
    CHECK(std::find(t.columns.begin(), t.columns.end(), c) != t.columns.end());
  // The pick-up rows inherit object_type and location from fetch-object.
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), name) -
                                    t.columns.begin());
  };
  bool seen = false;
  for (const auto& row : t.rows) {
    if (row[col("task")] != "pick-up") continue;
    seen = true;
    CHECK(row[col("object_type")].has_value());
    CHECK(row[col("location")].has_value());
    CHECK(row[col("base_pose_relative_frame")] == "object");
  }
  CHECK(seen);
}

TEST_CASE("CSV, ARFF and JSON hold the same table", "[export]") {
  const AskArchive a(morning_archive());
  CampaignExportOptions o;
  o.task_type = "pick-up";
  const ExportTable t = campaign_table(a, o);
  REQUIRE(static_cast<std::int64_t>(t.rows.size()) == finished_contexts(a, "pick-up"));

  std::istringstream csv(table_to_csv(t));
  std::string line;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  CHECK(lines == t.rows.size() + 1);

  std::istringstream arff(table_to_arff(t));
  std::size_t attributes = 0, data = 0;
  bool in_data = false;
  while (std::getline(arff, line)) {
    if (line.rfind("@attribute", 0) == 0) ++attributes;
    if (in_data && !line.empty()) {
      ++data;
      CHECK(arff_fields(line) == t.columns.size());
    }
    if (line == "@data") in_data = true;
  }
  CHECK(attributes == t.columns.size());
  CHECK(data == t.rows.size());

  const auto j = nlohmann::json::parse(table_to_json(t));
  CHECK(j["rows"].size() == t.rows.size());
  CHECK(j["columns"].size() == t.columns.size());
  CHECK(j["rows"][0]["distance"].is_number());
}

TEST_CASE("export-campaign on the command line", "[export]") {
  const auto out = autoexp::experimenter::testing::scratch_dir("export") / "campaign.csv";
  const auto r =
      run_program({autoexp_binary().string(), "export-campaign", "--archive",
                   morning_archive().string(), "--format", "csv", "--out", out.string()});
  REQUIRE(r.exit_code == 0);
  CHECK(std::filesystem::file_size(out) > 1000);
  const auto bad = run_program({autoexp_binary().string(), "export-campaign", "--archive",
                                morning_archive().string(), "--format", "csv", "--task", "juggle"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("juggle") != std::string::npos);
}
