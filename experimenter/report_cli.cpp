// `autoexp report`: writes the campaign report and prints where it is.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "experimenter/internal/sqlite.h"
#include "experimenter/report.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

void add_report_command(CLI::App& app) {
  struct Args {
    std::string archive, out = "report.html", grasp_task, base_frame;
    std::int64_t campaign = 0;
    bool no_trees = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "report", "A self-contained HTML report of a campaign (plots, Table 7.2, models, episodes)");
  cmd->add_option("--archive", a->archive, "Campaign archive")->required();
  cmd->add_option("--campaign", a->campaign, "Campaign id (default: the latest)");
  cmd->add_option("--out", a->out, "HTML file to write (default report.html)");
  cmd->add_option("--grasp-task", a->grasp_task,
                  "Task type of grasps (default: the one recording relative base poses)");
  cmd->add_option("--base-frame", a->base_frame, "Child frame of the robot base in the transforms");
  cmd->add_flag("--no-trees", a->no_trees, "Do not write each episode's DOT/SVG task tree");
  cmd->callback([a] {
    try {
      const AskArchive archive(a->archive);
      ReportOptions o;
      if (a->campaign > 0) o.campaign = a->campaign;
      o.out = a->out;
      o.episode_trees = !a->no_trees;
      o.grasp_task = a->grasp_task;
      o.base_frame = a->base_frame;
      const ReportSummary s = write_report(archive, o);
      std::string absent;
      for (const auto& id : s.absent) join_to(absent, ", ", id);
      std::printf("%s: campaign %lld, %d episodes, %d charts, %d task trees%s\n", s.file.c_str(),
                  static_cast<long long>(s.campaign_id), s.episodes, s.svg_charts, s.episode_trees,
                  absent.empty() ? "" : ("; no data yet for: " + absent).c_str());
    } catch (const AskError& e) {
      std::fprintf(stderr, "autoexp report: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const recorder::RecorderError& e) {
      std::fprintf(stderr, "autoexp report: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const internal::SqliteError& e) {
      std::fprintf(stderr, "autoexp report: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace autoexp::experimenter
