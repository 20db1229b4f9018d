// Collecting successful grasp base poses and fitting their MMVGs.
#include "learners/base_pose_costmaps.h"

#include <cmath>

#include "recorder/episode_data.h"
#include "recorder/query.h"

namespace autoexp::learners {

namespace {

// The last value of `name` among `params` annotated by a context of type `task` (any type
// when `task` is ""), nearest first as recorder::TaskInstance orders them.
template <typename Pred>
const recorder::Value* last_value(const std::vector<recorder::ActiveParameter>& params,
                                  const std::string& name, Pred accept) {
  const recorder::Value* found = nullptr;
  std::int64_t context = -1;
  for (const auto& p : params) {
    if (p.name != name || !accept(p)) continue;
    if (context != -1 && p.context_id != context) break;  // a farther ancestor
    context = p.context_id;
    found = &p.value;  // later annotations of the same context win
  }
  return found;
}

std::optional<double> number(const recorder::Value* v) {
  if (!v) return std::nullopt;
  if (const auto* d = std::get_if<double>(v); d && std::isfinite(*d)) return *d;
  return std::nullopt;
}

std::string label(const recorder::Value* v) {
  if (!v) return {};
  if (const auto* s = std::get_if<std::string>(v)) return *s;
  return recorder::value_to_text(*v);
}

}  // namespace

std::string costmap_key(const std::string& object_type, const std::string& location) {
  return location.empty() ? object_type : object_type + "@" + location;
}

std::map<std::string, std::vector<std::vector<double>>> base_pose_rows(
    const ExperienceSet& set, const CostmapOptions& options) {
  std::map<std::string, std::vector<std::vector<double>>> rows;
  auto any = [](const recorder::ActiveParameter&) { return true; };
  auto from_pose_task = [&](const recorder::ActiveParameter& p) {
    return p.task_type == options.pose_task;
  };
  for (const auto& t : set.instances) {
    if (t.task_type != options.grasp_task || t.outcome != recorder::kSuccessOutcome) continue;
    const auto active = recorder::active_parameters(t);
    const std::string type = label(last_value(active, options.type_parameter, any));
    const std::string location = label(last_value(active, options.location_parameter, any));
    if (type.empty()) continue;
    const auto& pose_params = options.pose_task.empty() ? t.own : t.inherited;
    auto value = [&](const std::string& name) {
      return options.pose_task.empty() ? number(last_value(pose_params, name, any))
                                       : number(last_value(pose_params, name, from_pose_task));
    };
    const auto d = value(options.distance_parameter);
    const auto a = value(options.angle_parameter);
    const bool with_yaw = !options.yaw_parameter.empty();
    const auto y = with_yaw ? value(options.yaw_parameter) : std::optional<double>(0.0);
    if (!d || !a || !y) continue;
    std::vector<double> row = {*d, *a};
    if (with_yaw) row.push_back(*y);
    rows[costmap_key(type, "")].push_back(row);
    if (!location.empty()) rows[costmap_key(type, location)].push_back(row);
  }
  return rows;
}

BasePoseCostmaps learn_base_pose_costmaps(const ExperienceSet& set, const CostmapOptions& options) {
  BasePoseCostmaps out;
  out.options = options;
  for (const auto& [key, rows] : base_pose_rows(set, options)) {
    out.counts[key] = rows.size();
    if (rows.size() < options.min_points) continue;
    const auto at = key.find('@');
    std::vector<MmvgDimension> dims = {MmvgDimension::linear(options.distance_parameter),
                                       MmvgDimension::angle(options.angle_parameter, false)};
    if (!options.yaw_parameter.empty()) {
      dims.push_back(MmvgDimension::angle(options.yaw_parameter, false));
    }
    BasePoseCostmap c{key.substr(0, at), at == std::string::npos ? "" : key.substr(at + 1),
                      rows.size(), Mmvg::fit(rows, std::move(dims), options.mmvg)};
    out.costmaps.emplace(key, std::move(c));
  }
  return out;
}

}  // namespace autoexp::learners
