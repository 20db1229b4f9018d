// `autoexp report`: one self-contained HTML page (inline SVG, inline CSS, no scripts, no
// network) about one campaign of an archive: header and provenance, the learning curve per
// batch, Table 7.2, success by task-variance dimension, base travel paths, grasp poses
// relative to the object (and MMVG costmaps when models hold them), learned decision trees,
// the failure taxonomy, the generalized task tree / prototypical experiences, and every
// episode with a link to its DOT/SVG task tree. Every archive string is HTML-escaped;
// sections without data say what is missing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experimenter/ask_archive.h"

namespace CLI {
class App;
}

namespace autoexp::experimenter {

/// Settings of a report.
struct ReportOptions {
  std::optional<std::int64_t> campaign;  ///< default: the latest campaign
  std::filesystem::path out;             ///< the HTML file (its directory is created)
  /// Write each episode's task tree as DOT (and SVG via Graphviz `dot`) into
  /// "<out stem>_files/" and link them from the episode table.
  bool episode_trees = true;
  /// Task type of grasps for the grasp-pose plot ("" = the type recording relative base
  /// poses most often); child frame of the robot base ("" = the first of kBaseFrames found).
  std::string grasp_task, base_frame;
};

/// What a report holds (for the command's summary line and the tests).
struct ReportSummary {
  std::filesystem::path file;
  std::int64_t campaign_id = 0;
  int episodes = 0;
  int svg_charts = 0;                 ///< <svg> elements in the page
  int episode_trees = 0;              ///< DOT files written
  std::vector<std::string> sections;  ///< section ids, in page order
  std::vector<std::string> absent;    ///< ids of sections that had no data
};

/// Writes the report; throws AskError for an unknown campaign and std::runtime_error for
/// I/O errors.
ReportSummary write_report(const AskArchive& archive, const ReportOptions& options);

/// Renders DOT text to SVG with Graphviz `dot` (found on PATH); nullopt when dot is missing
/// or fails. The XML prolog and DOCTYPE are stripped so that the result can be inlined.
std::optional<std::string> render_dot(const std::string& dot);

/// Registers `autoexp report --archive A [--campaign ID] --out report.html`.
void add_report_command(CLI::App& app);

}  // namespace autoexp::experimenter
