// `autoexp export-campaign`: a whole campaign as one table (CSV, ARFF or JSON).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

#include "experimenter/campaign_export.h"
#include "experimenter/internal/sqlite.h"
#include "recorder/error.h"
#include "recorder/export.h"

namespace autoexp::experimenter {

void add_campaign_export_command(CLI::App& app) {
  struct Args {
    std::string archive, format, out, task, kinds = "rtp";
    std::int64_t campaign = 0;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "export-campaign",
      "A whole campaign as one table: a row per task instance with RTPs and outcome");
  cmd->add_option("--archive", a->archive, "Campaign archive")->required();
  cmd->add_option("--format", a->format, "csv | arff | json")
      ->required()
      ->check(CLI::IsMember({"csv", "arff", "json"}));
  cmd->add_option("--out", a->out, "Output file (default: stdout)");
  cmd->add_option("--campaign", a->campaign, "Campaign id (default: the latest)");
  cmd->add_option("--task", a->task, "Only this task type");
  cmd->add_option("--kinds", a->kinds,
                  "Parameter kinds as columns, e.g. rtp,argument (default rtp)");
  cmd->callback([a] {
    try {
      CampaignExportOptions o;
      if (a->campaign > 0) o.campaign = a->campaign;
      o.task_type = a->task;
      o.kinds.clear();
      std::stringstream in(a->kinds);
      for (std::string k; std::getline(in, k, ',');) {
        const auto kind = recorder::parse_parameter_kind(k);
        if (!kind)
          throw AskError("--kinds: unknown parameter kind '" + k +
                         "' (expected rtp, argument, result or annotation)");
        o.kinds.push_back(*kind);
      }
      if (o.kinds.empty()) throw AskError("--kinds: give at least one kind");
      const AskArchive archive(a->archive);
      const ExportTable table = campaign_table(archive, o);
      const std::string text = a->format == "csv"    ? table_to_csv(table)
                               : a->format == "arff" ? table_to_arff(table)
                                                     : table_to_json(table);
      if (a->out.empty()) {
        std::fwrite(text.data(), 1, text.size(), stdout);
      } else {
        recorder::write_text_file(a->out, text);
        std::printf("%s: %zu rows, %zu columns\n", a->out.c_str(), table.rows.size(),
                    table.columns.size());
      }
    } catch (const AskError& e) {
      std::fprintf(stderr, "autoexp export-campaign: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const recorder::RecorderError& e) {
      std::fprintf(stderr, "autoexp export-campaign: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const internal::SqliteError& e) {
      std::fprintf(stderr, "autoexp export-campaign: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace autoexp::experimenter
