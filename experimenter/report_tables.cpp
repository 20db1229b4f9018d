// Report sections from SQL over the task trees: Table 7.2, the failure taxonomy and the
// generalized task tree of the campaign.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "experimenter/internal/sqlite.h"
#include "experimenter/report_html.h"
#include "experimenter/report_sections.h"
#include "recorder/stats.h"

namespace autoexp::experimenter::report {

namespace {

using internal::Statement;

bool archive_is_this_campaign(const Context& c) {
  Statement all(c.archive.db(), "SELECT count(*) FROM em_episodes");
  Statement mine(c.archive.db(),
                 "SELECT count(DISTINCT em_episode_id) FROM episodes WHERE campaign_id = ? AND "
                 "em_episode_id IS NOT NULL");
  mine.bind(1, c.campaign.id);
  return all.step() && mine.step() && all.column_int(0) == mine.column_int(0);
}

// Table 7.2 restricted to the campaign's memories (recorder::compute_stats covers a whole
// archive): the same definitions, Equation 7.1 included.
recorder::StatsTable campaign_stats(const Context& c) {
  if (archive_is_this_campaign(c)) return recorder::compute_stats(c.archive.db());
  recorder::StatsTable t;
  std::map<std::string, recorder::TaskTypeStats> rows;
  std::map<std::string, std::vector<double>> durations;
  Statement s(c.archive.db(),
              std::string("SELECT task_type, end_sim - start_sim FROM em_contexts WHERE ") +
                  Context::kMemories);
  s.bind(1, c.campaign.id);
  while (s.step()) {
    auto& r = rows[s.column_text(0)];
    r.task_type = s.column_text(0);
    ++r.occurrences;
    ++t.contexts;
    if (!s.column_is_null(1)) durations[r.task_type].push_back(s.column_double(1));
  }
  for (auto& [type, r] : rows) {
    auto& d = durations[type];
    r.finished = static_cast<std::int64_t>(d.size());
    if (d.empty()) continue;
    r.min_s = *std::min_element(d.begin(), d.end());
    r.max_s = *std::max_element(d.begin(), d.end());
    const double step = (r.max_s - r.min_s) / 10;
    std::array<std::int64_t, 10> counts{};
    for (const double v : d) {
      int bar = step > 0 ? static_cast<int>(std::floor((v - r.min_s) / step)) : 0;
      ++counts[static_cast<std::size_t>(std::clamp(bar, 0, 9))];
    }
    for (std::size_t i = 0; i < counts.size(); ++i)
      r.histogram[i] = static_cast<double>(counts[i]) / static_cast<double>(d.size());
  }
  Statement f(c.archive.db(),
              "SELECT c.task_type, f.failure_class, count(*) FROM em_failures f JOIN em_contexts c "
              "ON c.episode_id = f.episode_id AND c.id = f.context_id WHERE f.episode_id IN "
              "(SELECT em_episode_id FROM episodes WHERE campaign_id = ?1) GROUP BY 1, 2");
  f.bind(1, c.campaign.id);
  std::set<std::string> classes;
  while (f.step()) {
    rows[f.column_text(0)].failures[f.column_text(1)] = f.column_int(2);
    classes.insert(f.column_text(1));
  }
  t.failure_classes.assign(classes.begin(), classes.end());
  for (auto& [type, r] : rows) t.rows.push_back(std::move(r));
  Statement n(c.archive.db(),
              "SELECT count(*) FROM episodes WHERE campaign_id = ? AND em_episode_id IS NOT NULL");
  n.bind(1, c.campaign.id);
  if (n.step()) t.episodes = n.column_int(0);
  return t;
}

}  // namespace

Section table_7_2(const Context& c) {
  Section s{"table-7-2", "Task statistics (thesis Table 7.2)", "", false};
  if (!c.archive.has_memories()) {
    s.absent = true;
    s.html = absent_note("No episode of this archive has a recorded memory (episode.db) yet.");
    return s;
  }
  const recorder::StatsTable t = campaign_stats(c);
  if (t.rows.empty()) {
    s.absent = true;
    s.html = absent_note("No task contexts were recorded in this campaign's memories.");
    return s;
  }
  std::string h = fmt::format("<p>{} memories, {} task contexts.</p>", t.episodes, t.contexts);
  h += "<table class=\"data\"><thead><tr><th>task</th><th>occurrences</th><th>min s</th>"
       "<th>time histogram</th><th>max s</th>";
  for (const auto& cls : t.failure_classes) h += "<th>" + html_escape(cls) + "</th>";
  h += "</tr></thead><tbody>";
  for (const auto& r : t.rows) {
    h += "<tr><td>" + html_escape(r.task_type) + "</td><td>" + std::to_string(r.occurrences) +
         "</td><td>" + fixed(r.min_s, 2) + "</td><td>" + svg_histogram(r.histogram) + "</td><td>" +
         fixed(r.max_s, 2) + "</td>";
    for (const auto& cls : t.failure_classes) {
      const auto it = r.failures.find(cls);
      h += "<td>" + std::to_string(it == r.failures.end() ? 0 : it->second) + "</td>";
    }
    h += "</tr>";
  }
  h += "</tbody></table><p class=\"note\">Histogram: 10 equal steps between min and max "
       "(Equation 7.1), simulated seconds. Failure columns: failures thrown in tasks of that "
       "type.</p>";
  s.html = h;
  return s;
}

Section failure_taxonomy(const Context& c) {
  Section s{"taxonomy", "Failure taxonomy", "", false};
  if (!c.archive.has_memories()) {
    s.absent = true;
    s.html = absent_note("No memories, so no failures to classify.");
    return s;
  }
  // Per failure: the parent task, the task that threw it, its class, and its fate (the last
  // handling: caught by a context that then succeeded = recovered).
  Statement q(c.archive.db(),
              "SELECT coalesce(pc.task_type, '(top level)'), c.task_type, f.failure_class, "
              "count(*), sum(CASE WHEN h.action = 'caught' AND hc.success = 1 THEN 1 ELSE 0 END) "
              "FROM em_failures f "
              "JOIN em_contexts c ON c.episode_id = f.episode_id AND c.id = f.context_id "
              "LEFT JOIN em_contexts pc ON pc.episode_id = c.episode_id AND pc.id = c.parent_id "
              "LEFT JOIN em_failure_handling h ON h.episode_id = f.episode_id AND h.failure_id = "
              "f.id AND h.seq = (SELECT max(seq) FROM em_failure_handling x WHERE x.episode_id = "
              "f.episode_id AND x.failure_id = f.id) "
              "LEFT JOIN em_contexts hc ON hc.episode_id = h.episode_id AND hc.id = h.context_id "
              "WHERE f.episode_id IN (SELECT em_episode_id FROM episodes WHERE campaign_id = ?1) "
              "GROUP BY 1, 2, 3 ORDER BY 1, 2, 3");
  q.bind(1, c.campaign.id);
  std::map<std::string,
           std::map<std::string, std::vector<std::tuple<std::string, std::int64_t, std::int64_t>>>>
      tree;
  while (q.step())
    tree[q.column_text(0)][q.column_text(1)].emplace_back(q.column_text(2), q.column_int(3),
                                                          q.column_int(4));
  if (tree.empty()) {
    s.absent = true;
    s.html = absent_note("No failures were recorded in this campaign.");
    return s;
  }
  std::string h = "<ul class=\"taxonomy\">";
  for (const auto& [parent, children] : tree) {
    h += "<li><b>" + html_escape(parent) + "</b><ul>";
    for (const auto& [task, classes] : children) {
      h += "<li>" + html_escape(task) + "<ul>";
      for (const auto& [cls, n, recovered] : classes)
        h += fmt::format("<li><code>{}</code>: {} thrown, {} recovered ({})</li>", html_escape(cls),
                         n, recovered,
                         percent_text(static_cast<double>(recovered) / static_cast<double>(n)));
      h += "</ul></li>";
    }
    h += "</ul></li>";
  }
  h += "</ul><p class=\"note\">Nodes by parent task, failed sub-task and failure class (thesis "
       "6.1.2). Recovered: the last context that caught the failure ended successfully.</p>";
  s.html = h;
  return s;
}

Section generalized_tree(const Context& c) {
  Section s{"generalized", "Generalized task tree and prototypical experiences", "", false};
  std::string h;
  if (c.archive.has_memories()) {
    // Merge every task tree by its path of task types (thesis Algorithm 5.3).
    struct Node {
      std::int64_t n = 0, ok = 0;
      double duration = 0;
    };
    std::map<std::string, Node> nodes;
    std::map<std::pair<std::int64_t, std::int64_t>, std::string> paths;
    Statement q(c.archive.db(), std::string("SELECT episode_id, id, parent_id, task_type, success, "
                                            "end_sim - start_sim FROM em_contexts WHERE ") +
                                    Context::kMemories + " ORDER BY episode_id, id");
    q.bind(1, c.campaign.id);
    while (q.step()) {
      const auto memory = q.column_int(0);
      const auto parent = paths.find({memory, q.column_int(2)});
      const std::string path =
          (parent == paths.end() ? "" : parent->second + "/") + q.column_text(3);
      paths[{memory, q.column_int(1)}] = path;
      auto& node = nodes[path];
      ++node.n;
      node.ok += (!q.column_is_null(4) && q.column_int(4) == 1) ? 1 : 0;
      if (!q.column_is_null(5)) node.duration += q.column_double(5);
    }
    if (!nodes.empty() && nodes.size() <= 400) {
      std::string dot =
          "digraph generalized {\n  rankdir=LR;\n  node [shape=box, style=filled, fontsize=10, "
          "fontname=\"Helvetica\"];\n";
      std::map<std::string, int> ids;
      for (const auto& [path, node] : nodes) {
        const int id = static_cast<int>(ids.size());
        ids[path] = id;
        const auto slash = path.rfind('/');
        const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
        const double rate = static_cast<double>(node.ok) / static_cast<double>(node.n);
        std::string label;
        for (const char ch : name)
          label += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
        dot +=
            fmt::format("  n{} [label=\"{}\\n{}x, {:.0f}% ok, {:.1f} s\", fillcolor=\"{}\"];\n", id,
                        label, node.n, rate * 100, node.duration / static_cast<double>(node.n),
                        rate >= 0.9   ? "#c8e6c9"
                        : rate >= 0.5 ? "#fff3c4"
                                      : "#ffcdd2");
        if (slash != std::string::npos)
          dot += fmt::format("  n{} -> n{};\n", ids.at(path.substr(0, slash)), id);
      }
      dot += "}\n";
      if (const auto svg = render_dot(dot))
        h += "<div class=\"graph\">" + *svg + "</div>";
      else
        h += absent_note(
            "Graphviz `dot` is not installed: the generalized task tree cannot be drawn.");
      h += "<p class=\"note\">Every task tree of the campaign merged by task path: invocations, "
           "share "
           "of successes, mean simulated duration.</p>";
    } else if (nodes.size() > 400) {
      h += absent_note(fmt::format(
          "The generalized tree has {} distinct task paths: too many to draw.", nodes.size()));
    }
  }
  // Prototypical experiences (learners, issue 8): files whose name says so.
  bool found = false;
  for (const auto& m : model_files(c)) {
    const std::string name = m.file.filename().string();
    if (name.find("prototyp") == std::string::npos && name.find("experience") == std::string::npos)
      continue;
    found = true;
    h += "<h3>" + html_escape(m.version + ": " + name) + "</h3><pre>" +
         html_escape(read_model_text(m.file, 20000)) + "</pre>";
  }
  if (!found)
    h += absent_note(
        "No prototypical experiences: no model version of this campaign holds a prototypical-"
        "experience file (model_versions rows whose directory has a *prototyp* or *experience* "
        "file). They appear once `autoexp learn` builds them.");
  s.html = h;
  return s;
}

}  // namespace autoexp::experimenter::report
