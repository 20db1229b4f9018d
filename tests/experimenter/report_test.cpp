// `autoexp report` on a real campaign archive: sections, escaping, absent-data notes, and the
// page as a person sees it in headless Chromium (one run: screenshot, DOM and console).
#include <catch2/catch.hpp>

#include <png.h>

#include <fstream>
#include <set>
#include <sstream>

#include "experimenter/report.h"
#include "experimenter/report_html.h"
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
