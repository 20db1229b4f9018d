// Report sections over space: aggregated travel paths of the robot base (thesis Figure 1.7
// left) and grasp base poses relative to the object with their density and, when models
// hold them, MMVG costmaps (Figures 1.7 right, 5.12).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "experimenter/internal/sqlite.h"
#include "experimenter/report_html.h"
#include "experimenter/report_sections.h"
#include "recorder/episode_data.h"

namespace autoexp::experimenter::report {

namespace {

using internal::Statement;

std::string base_frame(const Context& c) {
  if (!c.options.base_frame.empty()) return c.options.base_frame;
  Statement q(c.archive.db(),
              std::string("SELECT child_frame_id, count(*) FROM em_transforms WHERE ") +
                  Context::kMemories + " GROUP BY 1 ORDER BY 2 DESC");
  q.bind(1, c.campaign.id);
  std::vector<std::string> frames;
  while (q.step()) frames.push_back(q.column_text(0));
  for (const auto preferred : kBaseFrames)
    for (const auto& f : frames)
      if (f == preferred) return f;
  for (const auto& f : frames)
    if (f.find("base") != std::string::npos) return f;
  return {};
}

std::string grasp_task(const Context& c) {
  if (!c.options.grasp_task.empty()) return c.options.grasp_task;
  Statement q(c.archive.db(),
              "SELECT c.task_type, count(*) FROM em_parameters p JOIN em_contexts c ON "
              "c.episode_id = p.episode_id AND c.id = p.context_id WHERE p.episode_id IN (SELECT "
              "em_episode_id FROM episodes WHERE campaign_id = ?1) AND p.kind = 'rtp' AND "
              "p.value_type = 'pose' AND lower(p.name) LIKE '%relative%' GROUP BY 1 ORDER BY 2 "
              "DESC, 1 LIMIT 1");
  q.bind(1, c.campaign.id);
  return q.step() ? q.column_text(0) : std::string();
}

// Gaussian kernel density of `points` on a grid covering them (bandwidth in metres).
DensityGrid kernel_density(const std::vector<GraspPoint>& points, double bandwidth) {
  DensityGrid g;
  g.x_min = g.y_min = 1e300;
  g.x_max = g.y_max = -1e300;
  for (const auto& p : points) {
    g.x_min = std::min(g.x_min, p.x), g.x_max = std::max(g.x_max, p.x);
    g.y_min = std::min(g.y_min, p.y), g.y_max = std::max(g.y_max, p.y);
  }
  const double pad = 3 * bandwidth;
  g.x_min -= pad, g.x_max += pad, g.y_min -= pad, g.y_max += pad;
  g.columns = g.rows = 48;
  g.values.assign(static_cast<std::size_t>(g.columns * g.rows), 0);
  for (int r = 0; r < g.rows; ++r)
    for (int col = 0; col < g.columns; ++col) {
      const double x = g.x_min + (col + 0.5) * (g.x_max - g.x_min) / g.columns;
      const double y = g.y_min + (r + 0.5) * (g.y_max - g.y_min) / g.rows;
      double v = 0;
      for (const auto& p : points) {
        const double d2 = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
        v += std::exp(-d2 / (2 * bandwidth * bandwidth));
      }
      g.values[static_cast<std::size_t>(r * g.columns + col)] = v;
    }
  return g;
}

// The x/y marginal of an equally weighted Gaussian mixture (thesis Equation 5.3) found in a
// model file: an array "clusters", "components" or "gaussians" of {"mean": [x, y, ...],
// "covariance": [[..], ..]} anywhere in the JSON (depth <= 3).
std::optional<DensityGrid> mixture_density(const nlohmann::json& j, int depth = 0) {
  if (depth > 3 || !(j.is_object() || j.is_array())) return std::nullopt;
  if (j.is_object())
    for (const char* key : {"clusters", "components", "gaussians"}) {
      if (!j.contains(key) || !j[key].is_array() || j[key].empty()) continue;
      struct G {
        double mx, my, a, b, d;  // mean and inverse of the 2x2 covariance [[a b][b d]]
        double norm;
      };
      std::vector<G> gs;
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& g : j[key]) {
        if (!g.is_object() || !g.contains("mean") || !g.contains("covariance")) return std::nullopt;
        const auto& m = g["mean"];
        const auto& cv = g["covariance"];
        if (!m.is_array() || m.size() < 2 || !cv.is_array() || cv.size() < 2) return std::nullopt;
        const double sxx = cv[0][0].get<double>(), sxy = cv[0][1].get<double>(),
                     syy = cv[1][1].get<double>();
        const double det = sxx * syy - sxy * sxy;
        if (!(det > 0)) continue;
        gs.push_back({m[0].get<double>(), m[1].get<double>(), syy / det, -sxy / det, sxx / det,
                      1 / std::sqrt(det)});
        const double sx = std::sqrt(sxx), sy = std::sqrt(syy);
        x0 = std::min(x0, gs.back().mx - 3 * sx), x1 = std::max(x1, gs.back().mx + 3 * sx);
        y0 = std::min(y0, gs.back().my - 3 * sy), y1 = std::max(y1, gs.back().my + 3 * sy);
      }
      if (gs.empty()) return std::nullopt;
      DensityGrid grid{x0, x1, y0, y1, 60, 60, {}};
      grid.values.assign(3600, 0);
      for (int r = 0; r < 60; ++r)
        for (int col = 0; col < 60; ++col) {
          const double x = x0 + (col + 0.5) * (x1 - x0) / 60, y = y0 + (r + 0.5) * (y1 - y0) / 60;
          double v = 0;
          for (const auto& g : gs) {
            const double dx = x - g.mx, dy = y - g.my;
            v += g.norm * std::exp(-0.5 * (g.a * dx * dx + 2 * g.b * dx * dy + g.d * dy * dy));
          }
          grid.values[static_cast<std::size_t>(r * 60 + col)] = v / static_cast<double>(gs.size());
        }
      return grid;
    }
  for (const auto& [k, v] : j.items())
    if (auto d = mixture_density(v, depth + 1)) return d;
  return std::nullopt;
}

}  // namespace

Section travel_paths(const Context& c) {
  Section s{"paths", "Aggregated travel paths of the robot base", "", false};
  const std::string frame = c.archive.has_memories() ? base_frame(c) : std::string();
  if (frame.empty()) {
    s.absent = true;
    s.html = absent_note(
        "No robot base transforms in this campaign's memories (em_transforms has no child frame "
        "base_footprint, base_link, robot_base or *base*).");
    return s;
  }
  std::vector<std::vector<MapPoint>> paths;
  std::string parent;
  Statement q(c.archive.db(),
              std::string("SELECT episode_id, x, y, frame_id FROM em_transforms WHERE "
                          "child_frame_id = ?2 AND ") +
                  Context::kMemories + " ORDER BY episode_id, seq");
  q.bind(1, c.campaign.id).bind(2, frame);
  std::int64_t current = -1;
  while (q.step()) {
    if (q.column_int(0) != current) {
      current = q.column_int(0);
      paths.emplace_back();
    }
    paths.back().push_back({q.column_double(1), q.column_double(2)});
    parent = q.column_text(3);
  }
  // Places: objects whose properties carry x and y, labelled by location (else type).
  std::map<std::string, std::pair<MapPoint, int>> places;
  Statement o(c.archive.db(), std::string("SELECT object_type, properties FROM em_objects WHERE ") +
                                  Context::kMemories + " AND properties LIKE '%\"x\"%'");
  o.bind(1, c.campaign.id);
  while (o.step()) {
    const auto p = nlohmann::json::parse(o.column_text(1), nullptr, false);
    if (!p.is_object() || !p.contains("x") || !p.contains("y") || !p["x"].is_number() ||
        !p["y"].is_number())
      continue;
    const std::string label = p.contains("location") && p["location"].is_string()
                                  ? p["location"].get<std::string>()
                                  : o.column_text(0);
    auto& place = places[label];
    place.first.x += p["x"].get<double>();
    place.first.y += p["y"].get<double>();
    ++place.second;
  }
  std::vector<MapMarker> markers;
  for (const auto& [label, place] : places)
    markers.push_back({{place.first.x / place.second, place.first.y / place.second}, label});
  s.html = svg_paths("Base travel paths (" + frame + " in " + parent + ")", paths, markers) +
           fmt::format(
               "<p class=\"note\">{} episodes, {} stored base poses (throttled tf). Orange: "
               "places where objects were perceived (mean position per location).</p>",
               paths.size(), [&] {
                 std::size_t n = 0;
                 for (const auto& p : paths) n += p.size();
                 return n;
               }());
  return s;
}

Section grasp_poses(const Context& c) {
  Section s{"grasps", "Where the robot stood to grasp (relative to the object)", "", false};
  const std::string task = c.archive.has_memories() ? grasp_task(c) : std::string();
  std::string h;
  if (task.empty()) {
    s.absent = true;
    h += absent_note(
        "No task in this campaign records a relative base pose RTP (base_pose_relative).");
  } else {
    std::map<std::string, std::vector<GraspPoint>> by_object;
    for (const auto& i : c.archive.instances(c.campaign.id, task)) {
      const auto active = recorder::active_parameters(i);
      const auto* p = find_relative_pose(active);
      if (!p) continue;
      const auto& pose = std::get<recorder::Pose>(p->value);
      std::string object = parameter_text(find_parameter(active, kObjectTypeRtp));
      by_object[object.empty() ? "(any object)" : object].push_back(
          {pose.x, pose.y, yaw_of(pose), i.outcome == recorder::kSuccessOutcome});
    }
    h += "<div class=\"charts\">";
    int plots = 0;
    for (const auto& [object, points] : by_object) {
      if (++plots > 8) break;
      std::vector<GraspPoint> good;
      for (const auto& p : points)
        if (p.success) good.push_back(p);
      std::optional<DensityGrid> density;
      if (!good.empty()) density = kernel_density(good, 0.06);
      h += svg_grasps(
          fmt::format("{}: {} of {} grasps succeeded", object, good.size(), points.size()), points,
          density, "object frame, metres; heat: density of successful grasps");
    }
    h += "</div><p class=\"note\">Task " + html_escape(task) +
         ". Green: successful grasps, red: failed ones, tick: robot heading. The heat map is a "
         "Gaussian kernel density (0.06 m) of the successful base poses, not the learned MMVG.</p>";
  }
  // MMVG costmaps from the models.
  int maps = 0;
  for (const auto& m : model_files(c)) {
    const std::string name = m.file.filename().string();
    if (m.file.extension() != ".json") continue;
    if (name.find("mmvg") == std::string::npos && name.find("costmap") == std::string::npos)
      continue;
    std::ifstream in(m.file);
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) continue;
    if (const auto d = mixture_density(j)) {
      ++maps;
      h += svg_grasps("MMVG costmap " + m.version + ": " + name, {}, d,
                      "equally weighted mixture (Equation 5.3), x/y marginal");
    }
  }
  if (maps == 0)
    h += absent_note(
        "No MMVG costmaps: no model version of this campaign holds a *mmvg*/*costmap* "
        "JSON file with Gaussian clusters (mean, covariance). They appear once the "
        "experience loop learns them.");
  s.html = h;
  return s;
}

}  // namespace autoexp::experimenter::report
