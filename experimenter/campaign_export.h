// Whole-campaign exports (`autoexp export-campaign`): one row per task instance with the
// episode's identity and task variance, the task, its active RTPs (own and inherited) and
// its outcome, as CSV (spreadsheets, pandas), ARFF (Weka) or JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experimenter/ask_archive.h"
#include "recorder/value.h"

namespace CLI {
class App;
}

namespace autoexp::experimenter {

/// What to export.
struct CampaignExportOptions {
  std::optional<std::int64_t> campaign;  ///< default: the latest campaign
  std::string task_type;                 ///< "" = every task type
  /// Parameter kinds that become columns (RTPs by default).
  std::vector<recorder::ParameterKind> kinds = {recorder::ParameterKind::kRtp};
};

/// The type of a column: numbers, a closed set of labels, or free text (ids, paths).
enum class ColumnType { kNumeric, kNominal, kString };

/// A table: named typed columns and rows of optional cells (nullopt = missing).
struct ExportTable {
  std::string relation;
  std::vector<std::string> columns;
  std::vector<ColumnType> types;
  std::vector<std::vector<std::optional<std::string>>> rows;
};

/// Builds the table. Columns, in order: campaign, episode (episodes.id), index, seed,
/// model_version, is_control, run_status, episode_success, variance_<name> per variance
/// (lists joined with '+'), task, path, context, depth, start_s, duration_s (simulated s),
/// then one column per parameter name in first-seen order (poses as NAME_x, NAME_y, NAME_z
/// metres, NAME_yaw radians, NAME_frame), and last `outcome` (Success or the failure class).
/// Episodes without a memory contribute no rows. AskError for an unknown campaign/task.
ExportTable campaign_table(const AskArchive& archive, const CampaignExportOptions& options);

/// RFC 4180 CSV with a header row; missing cells are empty.
std::string table_to_csv(const ExportTable& table);
/// ARFF: numeric, nominal ({sorted labels}) and string attributes; missing cells are '?';
/// names and labels quoted as Weka does.
std::string table_to_arff(const ExportTable& table);
/// JSON: {"relation", "columns": [{"name", "type"}], "rows": [{column: value}]}, numbers as
/// numbers, missing cells left out.
std::string table_to_json(const ExportTable& table);

/// Registers `autoexp export-campaign --archive A --format csv|arff|json [--out FILE]`.
void add_campaign_export_command(CLI::App& app);

}  // namespace autoexp::experimenter
