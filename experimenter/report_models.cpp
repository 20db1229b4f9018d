// Report sections from the learner's model files (model_versions rows): the learned
// decision trees, printed as Weka does; and Graphviz rendering for the report.
#include <boost/process.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "experimenter/report_html.h"
#include "experimenter/report_sections.h"
#include "learners/model_file.h"

namespace autoexp::experimenter {

namespace fs = std::filesystem;

namespace report {

std::vector<ModelFile> model_files(const Context& c) {
  std::vector<ModelFile> out;
  for (const auto& v : c.models) {
    if (v.status != "built") continue;
    std::error_code ec;
    if (!fs::is_directory(v.directory, ec)) continue;
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(v.directory, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file()) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (auto& f : files) out.push_back({v.version, std::move(f)});
  }
  return out;
}

std::string read_model_text(const fs::path& file, std::size_t limit) {
  std::ifstream in(file, std::ios::binary);
  std::string text(limit + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > limit) {
    text.resize(limit);
    text += "\n… (cut; see " + file.string() + ")";
  }
  return text;
}

namespace {

// Weka text of the J48/REPTree model in `j`: an autoexp model file (learners/model_file.h),
// or a bare J48/REPTree JSON (header, options, tree) anywhere inside (depth <= 3).
void find_trees(const nlohmann::json& j, const std::string& where, int depth,
                std::vector<std::pair<std::string, std::string>>& out) {
  if (!j.is_object() || depth > 3) return;
  if (j.contains("format") && j["format"] == learners::kModelFormat) {
    try {
      const auto model = learners::model_from_document(j, where);
      if (const auto* tree = std::get_if<learners::J48>(&model))
        out.emplace_back(where, tree->to_string());
      else if (const auto* rep = std::get_if<learners::RepTree>(&model))
        out.emplace_back(where, rep->to_string());
    } catch (const std::exception& e) {
      out.emplace_back(where, std::string("(unreadable model file: ") + e.what() + ")");
    }
    return;
  }
  if (j.contains("tree") && j.contains("header") && j.contains("options")) {
    try {
      out.emplace_back(where, learners::J48::from_json(j).to_string());
      return;
    } catch (const std::exception&) {
    }
    try {
      out.emplace_back(where, learners::RepTree::from_json(j).to_string());
    } catch (const std::exception& e) {
      out.emplace_back(where, std::string("(not a J48 or REPTree model: ") + e.what() + ")");
    }
    return;
  }
  for (const auto& [key, value] : j.items()) find_trees(value, where + "/" + key, depth + 1, out);
}

}  // namespace

Section decision_trees(const Context& c) {
  Section s{"models", "Model versions and learned decision trees", "", false};
  if (c.models.empty()) {
    s.absent = true;
    s.html = absent_note(
        "No model versions for this campaign (the model_versions table has no rows): the learned "
        "C4.5/J48 expectation models and REPTree durations appear here once `autoexp learn` "
        "built models between batches.");
    return s;
  }
  std::string h =
      "<table class=\"data\"><thead><tr><th>version</th><th>status</th><th>built</th>"
      "<th>source episodes</th><th>directory</th><th>detail</th></tr></thead><tbody>";
  for (const auto& v : c.models)
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                     html_escape(v.version), html_escape(v.status), utc_time(v.built_at),
                     v.source_episodes, html_escape(v.directory), html_escape(v.detail));
  h += "</tbody></table>";
  int trees = 0;
  for (const auto& m : model_files(c)) {
    const std::string name = m.file.filename().string();
    const std::string ext = m.file.extension().string();
    std::vector<std::pair<std::string, std::string>> found;
    if (ext == ".json") {
      std::ifstream in(m.file);
      const auto j = nlohmann::json::parse(in, nullptr, false);
      if (!j.is_discarded()) find_trees(j, name, 0, found);
    } else if (ext == ".txt" || ext == ".model") {
      const std::string text = read_model_text(m.file, 40000);
      if (text.find("J48") != std::string::npos || text.find("REPTree") != std::string::npos)
        found.emplace_back(name, text);
    }
    for (const auto& [where, text] : found) {
      ++trees;
      h += "<h3>" + html_escape(m.version + ": " + where) + "</h3><pre>" + html_escape(text) +
           "</pre>";
    }
  }
  if (trees == 0)
    h += absent_note(
        "The model directories hold no J48/REPTree models (autoexp model files or Weka text "
        "files).");
  s.html = h;
  return s;
}

}  // namespace report

std::optional<std::string> render_dot(const std::string& dot) {
  namespace bp = boost::process;
  const auto program = bp::search_path("dot");
  if (program.empty()) return std::nullopt;
  try {
    bp::opstream in;
    bp::ipstream out;
    bp::child child(program, "-Tsvg", bp::std_in<in, bp::std_out> out, bp::std_err > bp::null);
    // Write everything first (dot reads all input before writing), then read the result.
    in << dot;
    in.flush();
    in.pipe().close();
    std::ostringstream svg;
    svg << out.rdbuf();
    child.wait();
    if (child.exit_code() != 0) return std::nullopt;
    std::string text = svg.str();
    const auto start = text.find("<svg");
    if (start == std::string::npos) return std::nullopt;
    return text.substr(start);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace autoexp::experimenter
