// Internal to `autoexp report`: the data every section reads and one function per section.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experimenter/ask_archive.h"
#include "experimenter/report.h"
#include "experimenter/report_svg.h"

namespace autoexp::experimenter::report {

/// What the sections share.
struct Context {
  const AskArchive& archive;
  const ReportOptions& options;
  CampaignInfo campaign;
  std::vector<EpisodeInfo> episodes;
  std::vector<ModelVersionInfo> models;
  std::filesystem::path files_dir;  ///< "<out stem>_files" (episode trees)
  std::string files_href;           ///< its name relative to the page
  /// SQL condition selecting the campaign's memories: "episode_id IN (...)" over ?1.
  static constexpr const char* kMemories =
      "episode_id IN (SELECT em_episode_id FROM episodes WHERE campaign_id = ?1 AND "
      "em_episode_id IS NOT NULL)";
};

/// One section of the page.
struct Section {
  std::string id, title;
  std::string html;     ///< body (already escaped)
  bool absent = false;  ///< true when it had no data and only says so
};

/// A file of a built model version's directory.
struct ModelFile {
  std::string version;
  std::filesystem::path file;
};
/// Every regular file under the directories of the campaign's built model versions, in
/// version then path order (directories that no longer exist are skipped).
std::vector<ModelFile> model_files(const Context& c);
/// At most `limit` bytes of a model file (with a note when cut).
std::string read_model_text(const std::filesystem::path& file, std::size_t limit);

/// A paragraph saying what is missing and when the section will appear.
std::string absent_note(const std::string& what);

/// The mean of `values` with a normal 95% interval (value only when n < 2).
Estimate mean_estimate(const std::vector<double>& values);
/// A rate with its Wilson 95% interval.
Estimate rate_estimate(std::int64_t successes, std::int64_t n);

Section header(const Context& c);
Section learning_curve(const Context& c);
Section table_7_2(const Context& c);
Section variance_dimensions(const Context& c);
Section travel_paths(const Context& c);
Section grasp_poses(const Context& c);
Section decision_trees(const Context& c);
Section failure_taxonomy(const Context& c);
Section generalized_tree(const Context& c);
/// The episode table; writes DOT/SVG task trees into files_dir when asked. `trees` counts
/// the DOT files written.
Section episode_table(const Context& c, int& trees);

}  // namespace autoexp::experimenter::report
