// `autoexp report`: the page, its header, the learning curve, success by variance dimension
// and the episode table; the other sections live in report_*.cpp.
#include "experimenter/report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "experimenter/experiment_parser.h"
#include "experimenter/report_html.h"
#include "experimenter/report_sections.h"
#include "recorder/episode_data.h"
#include "recorder/export.h"

namespace autoexp::experimenter {

namespace report {

std::string absent_note(const std::string& what) {
  return "<p class=\"absent\">" + html_escape(what) + "</p>";
}

Estimate mean_estimate(const std::vector<double>& values) {
  Estimate e;
  e.n = static_cast<long long>(values.size());
  if (values.empty()) return e;
  double sum = 0;
  for (const double v : values) sum += v;
  e.value = sum / static_cast<double>(values.size());
  e.low = e.high = e.value;
  if (values.size() >= 2) {
    double ss = 0;
    for (const double v : values) ss += (v - e.value) * (v - e.value);
    const double sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
    const double half = 1.959963984540054 * sd / std::sqrt(static_cast<double>(values.size()));
    e.low = e.value - half;
    e.high = e.value + half;
  }
  return e;
}

Estimate rate_estimate(std::int64_t successes, std::int64_t n) {
  const auto [lo, hi] = wilson_interval(successes, n);
  return {n ? static_cast<double>(successes) / static_cast<double>(n) : 0.0, lo, hi, n};
}

namespace {

std::string row(const std::string& key, const std::string& value_html) {
  return "<tr><th>" + html_escape(key) + "</th><td>" + value_html + "</td></tr>";
}

std::string variance_value(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string out;
    for (const auto& item : v) join_to(out, "+", variance_value(item));
    return out.empty() ? "(none)" : out;
  }
  if (v.is_number_float()) return fmt::format("{:.2f}", v.get<double>());
  return v.dump();
}

}  // namespace

Section header(const Context& c) {
  Section s{"campaign", "Campaign " + std::to_string(c.campaign.id) + ": " + c.campaign.name, "",
            false};
  const auto& k = c.campaign;
  std::string meta;
  try {
    const Experiment ex = parse_experiment(k.experiment_text, k.experiment_file);
    for (const auto& [key, value] : {std::pair{"author", ex.meta.author},
                                     {"email", ex.meta.email},
                                     {"website", ex.meta.website},
                                     {"version", ex.meta.version}})
      if (!value.empty()) join_to(meta, "; ", std::string(key) + ": " + value);
    std::string variances;
    for (const auto& v : ex.variances)
      variances +=
          (variances.empty() ? "" : ", ") + v.name + (v.label.empty() ? "" : " (" + v.label + ")");
    if (!variances.empty()) join_to(meta, "; ", std::string("task variances: ") + variances);
  } catch (const std::exception& e) {
    meta = std::string("(stored description does not parse: ") + e.what() + ")";
  }
  std::map<std::string, int> by_status;
  double first = 0, last = 0;
  int finished = 0, successes = 0;
  for (const auto& e : c.episodes) {
    ++by_status[e.status];
    if (e.started_at && (first == 0 || *e.started_at < first)) first = *e.started_at;
    if (e.ended_at) last = std::max(last, *e.ended_at);
    if (e.status != "planned" && e.status != "running" && e.status != "interrupted") ++finished;
    if (e.success) ++successes;
  }
  std::string statuses;
  for (const auto& [status, n] : by_status)
    statuses += "<span class=\"status " + html_escape(status) + "\">" + html_escape(status) + ": " +
                std::to_string(n) + "</span> ";
  const double wall = last > first ? last - first : 0;
  std::string h = "<table class=\"kv\">";
  h += row("description", html_escape(meta.empty() ? "-" : meta));
  h += row("experiment file", html_escape(k.experiment_file) + " <small>sha256 " +
                                  html_escape(k.experiment_sha256.substr(0, 16)) + "…</small>");
  h += row("settings", "<code>" +
                           html_escape(k.settings.dump(-1, ' ', false,
                                                       nlohmann::json::error_handler_t::replace)) +
                           "</code>");
  h += row("provenance",
           html_escape(
               fmt::format("commit {}{}; autoexp {}, MuJoCo {}, OMPL {}; host {}",
                           k.git_commit.value_or("(not in a git repository)"),
                           k.git_dirty ? (*k.git_dirty ? " (dirty working tree)" : " (clean)") : "",
                           k.autoexp_version, k.mujoco_version, k.ompl_version, k.host)));
  h += row("state", html_escape(k.state + ", created " + utc_time(k.created_at) +
                                (k.finished_at ? ", finished " + utc_time(*k.finished_at) : "")));
  h +=
      row("episodes", html_escape(fmt::format(
                          "{} planned, {} final, {} successful ({})", k.episodes_planned, finished,
                          successes, finished ? percent_text(double(successes) / finished) : "-")) +
                          "<br/>" + statuses);
  h += row("wall time",
           html_escape(wall > 0 ? fmt::format("{:.1f} s ({:.2f} h), {:.0f} episodes/hour", wall,
                                              wall / 3600, finished / (wall / 3600))
                                : "-"));
  h += "</table>";
  h += "<p class=\"note\">An episode counts as successful when its run completed and the "
       "worker's outcome is <code>success</code> (the tablesetter: every required object rests "
       "upright in its seat region); without an outcome, when every top-level task of its "
       "memory succeeded.</p>";
  s.html = h;
  return s;
}

Section learning_curve(const Context& c) {
  Section s{"learning-curve", "Learning curve per batch", "", false};
  // Batches: model versions in order of their first episode; "" is batch 0.
  std::vector<std::string> order;
  for (const auto& e : c.episodes)
    if (std::find(order.begin(), order.end(), e.model_version) == order.end())
      order.push_back(e.model_version);
  std::vector<std::string> labels;
  for (const auto& v : order) labels.push_back(v.empty() ? "batch 0 (no models)" : v);
  std::set<std::string> classes;
  for (const auto& e : c.episodes)
    for (const auto& [cls, n] : e.failures) classes.insert(cls);
  bool any_control = false;
  for (const auto& e : c.episodes) any_control |= e.is_control;

  std::vector<CurveSeries> success, duration, failures;
  for (const bool control : {false, true}) {
    if (control && !any_control) continue;
    const std::string suffix = control ? " (control episodes)" : "";
    CurveSeries sr{"success rate" + suffix, {}, control}, du{"duration" + suffix, {}, control};
    std::map<std::string, CurveSeries> per_class;
    for (const auto& cls : classes) per_class[cls] = CurveSeries{cls + suffix, {}, control};
    CurveSeries total{"all failures" + suffix, {}, control};
    for (const auto& batch : order) {
      std::int64_t n = 0, ok = 0;
      std::vector<double> durations, all;
      std::map<std::string, std::vector<double>> counts;
      for (const auto& e : c.episodes) {
        if (e.model_version != batch || e.is_control != control) continue;
        if (e.status == "planned" || e.status == "running" || e.status == "interrupted") continue;
        ++n;
        ok += e.success ? 1 : 0;
        if (e.duration_sim) durations.push_back(*e.duration_sim);
        double sum = 0;
        for (const auto& cls : classes) {
          const auto it = e.failures.find(cls);
          const double v = it == e.failures.end() ? 0.0 : static_cast<double>(it->second);
          counts[cls].push_back(v);
          sum += v;
        }
        all.push_back(sum);
      }
      auto opt = [&](bool has, Estimate e) {
        return has ? std::optional<Estimate>(e) : std::nullopt;
      };
      sr.points.push_back(opt(n > 0, rate_estimate(ok, n)));
      du.points.push_back(opt(!durations.empty(), mean_estimate(durations)));
      total.points.push_back(opt(n > 0, mean_estimate(all)));
      for (auto& [cls, series] : per_class)
        series.points.push_back(opt(n > 0, mean_estimate(counts[cls])));
    }
    success.push_back(sr);
    duration.push_back(du);
    failures.push_back(total);
    // Per class for the batches themselves; control episodes as one total line.
    if (!control)
      for (auto& [cls, series] : per_class) failures.push_back(series);
  }
  std::string h;
  if (order.size() < 2)
    h += absent_note(
        "Only one batch so far: no episode of this campaign used a model version (episodes."
        "model_version is empty), so there is no curve yet. It appears as soon as the experience "
        "loop rebuilds models between batches; batch 0 is shown as the baseline.");
  if (!any_control)
    h += "<p class=\"note\">No control episodes (episodes.is_control) in this campaign.</p>";
  h += "<div class=\"charts\">";
  h += svg_curves("Success rate", labels, success, "success rate", 1.0, true);
  h += svg_curves("Failures per episode by class", labels, failures, "failures / episode");
  h += svg_curves("Episode duration (simulated)", labels, duration, "seconds");
  h += "</div><p class=\"note\">Whiskers: 95% intervals (Wilson for rates, normal for means). "
       "Hollow markers and dashed lines: control episodes.</p>";
  s.html = h;
  return s;
}

Section variance_dimensions(const Context& c) {
  Section s{"variance", "Success rate by task-variance dimension", "", false};
  std::map<std::string, std::map<std::string, std::pair<std::int64_t, std::int64_t>>> dims;
  std::set<std::string> multiple;
  for (const auto& e : c.episodes) {
    if (e.status == "planned" || e.status == "running" || e.status == "interrupted") continue;
    for (const auto& [name, value] : e.variance.items()) {
      auto& cell = dims[name][variance_value(value)];
      ++cell.second;
      cell.first += e.success ? 1 : 0;
      // Multiple-choice: also per item present, when some episode had several.
      if (value.is_array()) {
        if (value.size() > 1) multiple.insert(name);
        for (const auto& item : value) {
          auto& each = dims[name + " (includes)"][variance_value(item)];
          ++each.second;
          each.first += e.success ? 1 : 0;
        }
      }
    }
  }
  for (auto it = dims.begin(); it != dims.end();) {
    const auto cut = it->first.find(" (includes)");
    if (cut != std::string::npos && !multiple.count(it->first.substr(0, cut)))
      it = dims.erase(it);
    else
      ++it;
  }
  if (dims.empty()) {
    s.absent = true;
    s.html = absent_note(
        "The episodes of this campaign have no task variance (run with --no-variance "
        "or a description without task-variances).");
    return s;
  }
  std::string h = "<div class=\"charts\">";
  for (const auto& [name, values] : dims) {
    std::vector<Bar> bars;
    for (const auto& [value, counts] : values)
      bars.push_back({value, rate_estimate(counts.first, counts.second)});
    h += svg_bars(name, bars, "success rate");
  }
  s.html = h + "</div>";
  return s;
}

Section episode_table(const Context& c, int& trees) {
  Section s{"episodes", "Episodes", "", false};
  if (c.options.episode_trees) std::filesystem::create_directories(c.files_dir);
  std::string h =
      "<table class=\"data\"><thead><tr><th>id</th><th>index</th><th>seed</th><th>variance</th>"
      "<th>model</th><th>control</th><th>run status</th><th>task outcome</th><th>success</th>"
      "<th>sim s</th><th>tasks</th><th>failures</th><th>task tree</th></tr></thead><tbody>";
  for (const auto& e : c.episodes) {
    std::string variance;
    for (const auto& [name, value] : e.variance.items())
      join_to(variance, ", ", name + "=" + variance_value(value));
    std::int64_t failures = 0;
    for (const auto& [cls, n] : e.failures) failures += n;
    std::string links = "-";
    if (c.options.episode_trees && e.em_episode_id) {
      const std::string stem = "episode-" + std::to_string(e.id);
      const auto dot =
          recorder::export_dot(recorder::load_episode(c.archive.db(), *e.em_episode_id));
      recorder::write_text_file(c.files_dir / (stem + ".dot"), dot);
      ++trees;
      links = "<a href=\"" + html_escape(c.files_href + "/" + stem + ".dot") + "\">DOT</a>";
      if (const auto svg = render_dot(dot)) {
        recorder::write_text_file(c.files_dir / (stem + ".svg"),
                                  "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + *svg);
        links += " <a href=\"" + html_escape(c.files_href + "/" + stem + ".svg") + "\">SVG</a>";
      }
    }
    h += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
        e.success ? "ok" : "failed", e.id, e.index, e.seed, html_escape(variance),
        html_escape(e.model_version.empty() ? "-" : e.model_version), e.is_control ? "yes" : "",
        html_escape(e.status), html_escape(e.task_outcome), e.success ? "yes" : "no",
        e.duration_sim ? fixed(*e.duration_sim, 1) : "-", e.task_count, failures, links);
  }
  s.html = h + "</tbody></table>";
  return s;
}

}  // namespace report

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px; color: #222; max-width: 1280px; }
h1 { font-size: 22px; } h2 { font-size: 18px; border-bottom: 1px solid #ccc; padding-top: 12px; }
table.kv th { text-align: left; vertical-align: top; padding-right: 16px; white-space: nowrap; }
table.data { border-collapse: collapse; font-size: 12px; }
table.data th, table.data td { border: 1px solid #ddd; padding: 2px 6px; }
table.data tr.failed td { background: #fff3f3; }
.charts { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
.absent { background: #fff8e0; border-left: 4px solid #e0b000; padding: 6px 10px; }
.note { color: #555; font-size: 12px; }
.status { display: inline-block; padding: 1px 6px; margin: 1px; background: #eee; border-radius: 3px; }
.status.completed { background: #dff0d8; } .status.crashed, .status.timeout { background: #f2dede; }
pre { background: #f6f6f6; padding: 8px; overflow-x: auto; font-size: 12px; }
nav a { margin-right: 10px; } ul.taxonomy { font-size: 13px; }
.graph svg { max-width: 100%; height: auto; }
)";

int count_svgs(const std::string& html) {
  int n = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 4))
    ++n;
  return n;
}

}  // namespace

ReportSummary write_report(const AskArchive& archive, const ReportOptions& options) {
  report::Context c{archive, options, archive.campaign(options.campaign), {}, {}, {}, {}};
  c.episodes = archive.episodes(c.campaign.id);
  c.models = archive.model_versions(c.campaign.id);
  const auto out = std::filesystem::absolute(options.out);
  c.files_href = out.stem().string() + "_files";
  c.files_dir = out.parent_path() / c.files_href;
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());

  ReportSummary summary;
  summary.file = out;
  summary.campaign_id = c.campaign.id;
  summary.episodes = static_cast<int>(c.episodes.size());
  std::vector<report::Section> sections;
  sections.push_back(report::header(c));
  sections.push_back(report::learning_curve(c));
  sections.push_back(report::table_7_2(c));
  sections.push_back(report::variance_dimensions(c));
  sections.push_back(report::travel_paths(c));
  sections.push_back(report::grasp_poses(c));
  sections.push_back(report::decision_trees(c));
  sections.push_back(report::failure_taxonomy(c));
  sections.push_back(report::generalized_tree(c));
  sections.push_back(report::episode_table(c, summary.episode_trees));

  const std::string title =
      "autoexp report: campaign " + std::to_string(c.campaign.id) + " (" + c.campaign.name + ")";
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"/><title>" +
                     html_escape(title) + "</title><style>" + kStyle + "</style></head><body><h1>" +
                     html_escape(title) + "</h1><nav>";
  for (const auto& s : sections)
    html += "<a href=\"#" + s.id + "\">" + html_escape(s.title) + "</a>";
  html += "</nav>";
  for (const auto& s : sections) {
    html += "<section id=\"" + s.id + "\"><h2>" + html_escape(s.title) + "</h2>" + s.html +
            "</section>\n";
    summary.sections.push_back(s.id);
    if (s.absent) summary.absent.push_back(s.id);
  }
  html += "<p class=\"note\">Generated by autoexp from " + html_escape(archive.path().string()) +
          ".</p></body></html>\n";
  summary.svg_charts = count_svgs(html);
  recorder::write_text_file(out, html);
  return summary;
}

}  // namespace autoexp::experimenter
