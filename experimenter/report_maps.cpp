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
#include "learners/model_file.h"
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

// Heat maps of a learned MMVG (learners/mmvg.h), one per mixture (combination of nominal
// labels): over its first two linear dimensions (x, y), each cell the best mixture value
// over 16 headings of its first angle dimension (the other linear dimensions at the first
// Gaussian's mean). Empty when the model has fewer than two linear dimensions.
std::vector<std::pair<std::string, DensityGrid>> mmvg_maps(const learners::Mmvg& model) {
  using Kind = learners::MmvgDimension::Kind;
  const auto& dims = model.dimensions();
  std::vector<int> linear, feature_of(dims.size(), -1);
  int angle = -1, feature = 0;
  for (std::size_t d = 0; d < dims.size(); ++d) {
    feature_of[d] = feature;
    if (dims[d].kind == Kind::kLinear) linear.push_back(static_cast<int>(d)), feature += 1;
    if (dims[d].kind == Kind::kAngle) {
      if (angle < 0) angle = static_cast<int>(d);
      feature += model.options().original_tool ? 1 : 2;  // raw number or (cos, sin)
    }
  }
  std::vector<std::pair<std::string, DensityGrid>> out;
  if (linear.size() < 2) return out;
  const int dx = linear[0], dy = linear[1];
  for (const auto& mixture : model.mixtures()) {
    if (mixture.gaussians.empty()) continue;
    std::string label;
    std::size_t nominal = 0;
    std::vector<double> values(dims.size(), 0);
    for (std::size_t d = 0; d < dims.size(); ++d) {
      if (dims[d].kind == Kind::kNominal) {
        const int l = nominal < mixture.labels.size() ? mixture.labels[nominal++] : 0;
        values[d] = l;
        if (l >= 0 && l < static_cast<int>(dims[d].labels.size()))
          join_to(label, ", ", dims[d].name + "=" + dims[d].labels[static_cast<std::size_t>(l)]);
      } else if (dims[d].kind == Kind::kLinear) {
        values[d] = mixture.gaussians.front().mean(feature_of[d]);
      }
    }
    DensityGrid g;
    g.x_min = g.y_min = 1e300;
    g.x_max = g.y_max = -1e300;
    for (const auto& gauss : mixture.gaussians) {
      const double sx = 3 * std::sqrt(gauss.covariance(feature_of[dx], feature_of[dx]));
      const double sy = 3 * std::sqrt(gauss.covariance(feature_of[dy], feature_of[dy]));
      g.x_min = std::min(g.x_min, gauss.mean(feature_of[dx]) - sx);
      g.x_max = std::max(g.x_max, gauss.mean(feature_of[dx]) + sx);
      g.y_min = std::min(g.y_min, gauss.mean(feature_of[dy]) - sy);
      g.y_max = std::max(g.y_max, gauss.mean(feature_of[dy]) + sy);
    }
    g.columns = g.rows = 48;
    g.values.assign(48 * 48, 0);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.columns; ++c) {
        values[static_cast<std::size_t>(dx)] =
            g.x_min + (c + 0.5) * (g.x_max - g.x_min) / g.columns;
        values[static_cast<std::size_t>(dy)] = g.y_min + (r + 0.5) * (g.y_max - g.y_min) / g.rows;
        double best = 0;
        for (int h = 0; h < (angle < 0 ? 1 : 16); ++h) {
          if (angle >= 0) {
            const double turn = 2 * 3.14159265358979323846 * h / 16;
            values[static_cast<std::size_t>(angle)] = dims[static_cast<std::size_t>(angle)].degrees
                                                          ? turn * 180 / 3.14159265358979323846
                                                          : turn;
          }
          best = std::max(best, model.unnormalised(values));
        }
        g.values[static_cast<std::size_t>(r * g.columns + c)] = best;
      }
    out.emplace_back(label.empty() ? "all" : label, std::move(g));
  }
  return out;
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
  // MMVG costmaps from the models (learners' model files of kind mmvg).
  int maps = 0;
  for (const auto& m : model_files(c)) {
    if (m.file.extension() != ".json") continue;
    std::ifstream in(m.file);
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("kind", "") != "mmvg") continue;
    try {
      const auto model = learners::model_from_document(j, m.file.string());
      const auto& mmvg = std::get<learners::Mmvg>(model);
      std::string dims;
      for (const auto& d : mmvg.dimensions()) join_to(dims, ", ", d.name);
      for (const auto& [label, grid] : mmvg_maps(mmvg)) {
        ++maps;
        h +=
            svg_grasps("MMVG " + m.version + ": " + m.file.filename().string() + " (" + label + ")",
                       {}, grid, "over (" + dims + "); best heading per cell");
      }
    } catch (const std::exception& e) {
      h += absent_note(m.file.string() + ": unreadable MMVG model file: " + e.what());
    }
  }
  if (maps == 0)
    h += absent_note(
        "No MMVG costmaps: no model version of this campaign holds an MMVG model file "
        "(learners/model_file.h, kind mmvg). They appear once the experience loop learns "
        "them.");
  s.html = h;
  return s;
}

}  // namespace autoexp::experimenter::report
