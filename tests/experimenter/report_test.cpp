// `autoexp report` on a real campaign archive: sections, escaping, absent-data notes, and the
// page as a person sees it in headless Chromium (one run: screenshot, DOM and console).
#include <catch2/catch.hpp>

#include <png.h>
#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "experimenter/campaign_export.h"
#include "experimenter/report.h"
#include "experimenter/report_html.h"
#include "learners/model_file.h"
#include "morning_support.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::morning_archive;
using autoexp::experimenter::testing::run_program;
using autoexp::experimenter::testing::scratch_dir;

namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every <svg ...>...</svg> element's inner text.
std::vector<std::string> svg_bodies(const std::string& html) {
  std::vector<std::string> out;
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at + 4)) {
    const auto open_end = html.find('>', at);
    const auto close = html.find("</svg>", open_end);
    if (open_end == std::string::npos || close == std::string::npos) break;
    out.push_back(html.substr(open_end + 1, close - open_end - 1));
  }
  return out;
}

bool draws_something(const std::string& body) {
  for (const char* tag :
       {"<rect", "<line", "<circle", "<polyline", "<path", "<polygon", "<ellipse", "<text"})
    if (body.find(tag) != std::string::npos) return true;
  return false;
}

struct Picture {
  unsigned width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Picture read_png(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, file.c_str()) != 0);
  image.format = PNG_FORMAT_RGBA;
  Picture p{image.width, image.height, std::vector<unsigned char>(PNG_IMAGE_SIZE(image))};
  REQUIRE(png_image_finish_read(&image, nullptr, p.rgba.data(), 0, nullptr) != 0);
  return p;
}

ReportSummary make_report(const std::filesystem::path& out) {
  const AskArchive archive(morning_archive());
  ReportOptions o;
  o.out = out;
  return write_report(archive, o);
}

}  // namespace

TEST_CASE("html_escape escapes markup and repairs invalid UTF-8", "[report]") {
  CHECK(html_escape("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  CHECK(html_escape("caf\xC3\xA9") == "caf\xC3\xA9");
  CHECK(html_escape("bad \xC3 byte") == "bad \xEF\xBF\xBD byte");
  CHECK(html_escape(std::string("nul\0x", 5)) == "nul\xEF\xBF\xBDx");
  CHECK(html_escape("\xED\xA0\x80") == "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
}

TEST_CASE("the report has every section, escapes archive strings, says what is absent",
          "[report]") {
  const auto dir = scratch_dir("report");
  const ReportSummary s = make_report(dir / "report.html");
  const std::string html = read(s.file);
  CHECK(s.episodes == 24);
  CHECK(s.sections == std::vector<std::string>{"campaign", "learning-curve", "table-7-2",
                                               "variance", "paths", "grasps", "models", "taxonomy",
                                               "generalized", "episodes"});
  // No model versions or learned files yet: said plainly.
  CHECK(s.absent == std::vector<std::string>{"models"});
  CHECK(html.find("No model versions for this campaign") != std::string::npos);
  CHECK(html.find("No MMVG costmaps") != std::string::npos);
  CHECK(html.find("No prototypical experiences") != std::string::npos);
  CHECK(html.find("Only one batch so far") != std::string::npos);
  // The experiment's email field holds markup: escaped, never raw.
  CHECK(html.find("&lt;b&gt;&amp;amp; &quot;friends&quot;&lt;/b&gt;") != std::string::npos);
  CHECK(html.find("<b>&amp;") == std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("http://") == html.find("http://www.w3.org"));  // no network references
  // Every SVG draws something; Table 7.2 lists the worker's task types.
  const auto bodies = svg_bodies(html);
  CHECK(static_cast<int>(bodies.size()) == s.svg_charts);
  CHECK(bodies.size() > 20);
  for (const auto& b : bodies) CHECK(draws_something(b));
  for (const char* task :
       {"set-table", "fetch-and-place", "search-at-location", "pick-up", "put-down", "navigate"})
    CHECK(html.find(std::string("<td>") + task + "</td>") != std::string::npos);
  CHECK(html.find("ManipulationPoseUnreachable") != std::string::npos);
  // Per-episode task trees next to the page.
  CHECK(s.episode_trees == 24);
  const auto files = dir / "report_files";
  REQUIRE(std::filesystem::exists(files));
  std::size_t svgs = 0;
  for (const auto& f : std::filesystem::directory_iterator(files))
    svgs += f.path().extension() == ".svg";
  CHECK(svgs == 24);
  CHECK(html.find("href=\"report_files/episode-1.svg\"") != std::string::npos);
}

TEST_CASE("the report renders in headless Chromium", "[report][chromium]") {
  const auto dir = scratch_dir("report-chromium");
  const ReportSummary s = make_report(dir / "report.html");
  const auto shot = dir / "screenshot.png";
  const auto r = run_program(
      {"/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
       "--no-first-run", "--disable-background-networking", "--disable-component-update",
       "--disable-sync", "--user-data-dir=" + (dir / "profile").string(), "--enable-logging=stderr",
       "--v=0", "--hide-scrollbars", "--window-size=1280,2400", "--screenshot=" + shot.string(),
       "--dump-dom", "file://" + s.file.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // No console messages (errors, CSP, failed loads) at all.
  CHECK(r.err.find(":CONSOLE") == std::string::npos);
  CHECK(r.err.find("Failed to load") == std::string::npos);
  // The DOM the browser built keeps every chart, each with content.
  const auto bodies = svg_bodies(r.out);
  CHECK(static_cast<int>(bodies.size()) == s.svg_charts);
  for (const auto& b : bodies) CHECK(draws_something(b));
  CHECK(r.out.find("Task statistics (thesis Table 7.2)") != std::string::npos);
  // The screenshot is not blank: many non-white pixels of many colours.
  const Picture p = read_png(shot);
  CHECK(p.width == 1280);
  std::size_t ink = 0;
  std::set<unsigned> colours;
  for (std::size_t i = 0; i + 3 < p.rgba.size(); i += 4) {
    const unsigned rgb = (p.rgba[i] << 16) | (p.rgba[i + 1] << 8) | p.rgba[i + 2];
    if (rgb != 0xFFFFFF) ++ink;
    colours.insert(rgb);
  }
  CHECK(ink > p.rgba.size() / 4 / 50);  // > 2% of the page
  CHECK(colours.size() > 50);
}

TEST_CASE("model sections render as soon as model versions and files exist", "[report]") {
  // A copy of the campaign archive as the experience loop would leave it: a second batch run
  // with model version v1 (some of it control episodes), v1's directory holding a J48 model
  // trained on the pick-up tasks and an MMVG costmap.
  const auto dir = scratch_dir("report-models");
  const auto archive = dir / "archive.db";
  std::filesystem::copy_file(morning_archive(), archive);
  const auto models = dir / "models" / "v1";
  std::filesystem::create_directories(models);
  {
    const AskArchive a(archive);
    CampaignExportOptions o;
    o.task_type = "pick-up";
    const auto t = campaign_table(a, o);
    const auto col = [&](const std::string& n) {
      return static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), n) -
                                      t.columns.begin());
    };
    autoexp::learners::Dataset data(
        "pick-up", {autoexp::learners::Attribute::numeric("distance"),
                    autoexp::learners::Attribute::nominal("outcome", {"Success", "Failure"})});
    for (const auto& row : t.rows) {
      const double values[] = {std::stod(*row[col("distance")]),
                               *row[col("outcome")] == "Success" ? 0.0 : 1.0};
      data.add_row(values);
    }
    autoexp::learners::save_model((models / "expectation-pick-up.json").string(),
                                  autoexp::learners::J48::train(data));
    // An MMVG over the relative base poses (x, y, yaw) of successful grasps, per object.
    std::vector<std::string> objects;
    std::vector<std::vector<double>> rows;
    for (const auto& row : t.rows) {
      if (*row[col("outcome")] != "Success") continue;
      const std::string object = *row[col("object_type")];
      auto it = std::find(objects.begin(), objects.end(), object);
      if (it == objects.end()) it = objects.insert(objects.end(), object);
      rows.push_back({std::stod(*row[col("base_pose_relative_x")]),
                      std::stod(*row[col("base_pose_relative_y")]),
                      std::stod(*row[col("base_pose_relative_yaw")]),
                      static_cast<double>(it - objects.begin())});
    }
    using autoexp::learners::MmvgDimension;
    autoexp::learners::save_model(
        (models / "costmap-pick-up.json").string(),
        autoexp::learners::Mmvg::fit(rows, {MmvgDimension::linear("x"), MmvgDimension::linear("y"),
                                            MmvgDimension::angle("yaw", false),
                                            MmvgDimension::nominal("object_type", objects)}));
  }
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(archive.c_str(), &db) == SQLITE_OK);
  const std::string sql =
      "INSERT INTO model_versions(campaign_id, version, batch, directory, built_at, "
      "source_episodes, status) VALUES (1, 'v1', 1, '" +
      models.string() +
      "', 1700000000, 12, 'built');"
      "UPDATE episodes SET model_version = 'v1' WHERE episode_index >= 12;"
      "UPDATE episodes SET is_control = 1 WHERE episode_index >= 20;";
  REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);

  const AskArchive a(archive);
  ReportOptions o;
  o.out = dir / "report.html";
  o.episode_trees = false;
  const ReportSummary s = write_report(a, o);
  const std::string html = read(s.file);
  CHECK(s.absent.empty());
  CHECK(html.find("Only one batch so far") == std::string::npos);
  CHECK(html.find("(control episodes)") != std::string::npos);
  CHECK(html.find("J48 pruned tree") != std::string::npos);
  CHECK(html.find("MMVG v1: costmap-pick-up.json (object_type=Plate)") != std::string::npos);
  CHECK(html.find("No MMVG costmaps") == std::string::npos);
  for (const auto& b : svg_bodies(html)) CHECK(draws_something(b));
}

TEST_CASE("Table 7.2 of one campaign in a two-campaign archive equals the recorder's", "[report]") {
  const auto dir = scratch_dir("report-two");
  const auto archive = dir / "archive.db";
  std::filesystem::copy_file(morning_archive(), archive);
  const auto r = run_program(
      {autoexp::experimenter::testing::autoexp_binary().string(), "run",
       (autoexp::experimenter::testing::testdata() / "morning" / "tablesetting.yaml").string(),
       "--archive", archive.string(), "--new-campaign", "--episodes", "3", "--seed", "5"},
      {}, dir);
  REQUIRE(r.exit_code == 0);
  // The single-campaign archive's table (recorder::compute_stats) against campaign 1's.
  const auto table_of = [](const std::filesystem::path& file, std::int64_t campaign) {
    const AskArchive a(file);
    ReportOptions o;
    o.campaign = campaign;
    o.out = file.parent_path() / ("table-" + std::to_string(campaign) + ".html");
    o.episode_trees = false;
    const std::string html = read(write_report(a, o).file);
    const auto start = html.find("<section id=\"table-7-2\">");
    return html.substr(start, html.find("</section>", start) - start);
  };
  const auto one = scratch_dir("report-one") / "archive.db";
  std::filesystem::copy_file(morning_archive(), one);
  CHECK(table_of(archive, 1) == table_of(one, 1));
  CHECK(table_of(archive, 2) != table_of(archive, 1));
  CHECK(table_of(archive, 2).find("3 memories") != std::string::npos);
}
