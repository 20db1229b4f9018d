// LearnedExperience: the plans' experience layer over a model version.
#include "scenario/plans/learned_experience.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "learners/model_version.h"
#include "learners/prototypical_experience.h"

namespace autoexp::scenario::plans {

namespace {

std::map<std::string, std::string> situation_labels(const Situation& situation) {
  std::map<std::string, std::string> out;
  if (!situation.is_object()) return out;
  for (const auto& [k, v] : situation.items()) {
    if (v.is_string()) out[k] = v.get<std::string>();
  }
  return out;
}

// Candidates reordered by predicted success (stable); hopeless ones (below `min_success`) are
// dropped unless all are, or kept last with `keep_hopeless` (for candidates the plan still
// filters by what it sees: a hopeless one may be the only feasible one).
template <typename T>
std::vector<T> rank(const std::vector<T>& valid, const std::vector<std::optional<double>>& success,
                    double min_success, bool keep_hopeless = false) {
  std::vector<std::size_t> order(valid.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  bool any_known = false;
  for (const auto& s : success) any_known = any_known || s.has_value();
  if (!any_known) return {};
  auto value = [&](std::size_t i) { return success[i].value_or(1.0); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return value(a) > value(b); });
  const bool all_hopeless = order.empty() || value(order.front()) < min_success;
  std::vector<T> out;
  for (std::size_t i : order) {
    if (keep_hopeless || all_hopeless || value(i) >= min_success) out.push_back(valid[i]);
  }
  return out;
}

/// Candidates predicted within `margin` of the best keep their order (the heuristic's) and
/// come first; the others follow, best first. Empty when no candidate is worse than that (or
/// none is known): the ranking has nothing to say. As in rank(), candidates below `min_success`
/// are dropped unless `keep_hopeless` or every candidate is.
template <typename T>
std::vector<T> rank_beyond_margin(const std::vector<T>& valid,
                                  const std::vector<std::optional<double>>& success, double margin,
                                  double min_success, bool keep_hopeless) {
  double best = -1;
  for (const auto& s : success) {
    if (s) best = std::max(best, *s);
  }
  if (best < 0) return {};
  const bool keep = keep_hopeless || best < min_success;
  std::vector<T> out, worse;
  std::vector<std::optional<double>> worse_success;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    const double value = success[i].value_or(best);
    if (value < best - margin) {
      worse.push_back(valid[i]);
      worse_success.push_back(success[i]);
    } else if (keep || value >= min_success) {
      out.push_back(valid[i]);
    }
  }
  if (worse.empty()) return {};
  for (auto& c : rank(worse, worse_success, min_success, keep)) out.push_back(c);
  return out;
}

}  // namespace

std::unique_ptr<LearnedExperience> LearnedExperience::load(const std::filesystem::path& dir,
                                                           LearnedExperienceConfig config) {
  const learners::ModelDirectory models = learners::ModelDirectory::open(dir);
  auto out = std::unique_ptr<LearnedExperience>(new LearnedExperience());
  out->config_ = std::move(config);
  const auto name = std::filesystem::absolute(dir).lexically_normal().filename().string();
  out->version_ = name.empty() ? models.name() : name;
  if (models.has("residence_priors.json")) {
    try {
      out->priors_ = learners::ResidencePriors::from_json(models.json("residence_priors.json"));
    } catch (const std::invalid_argument& e) {
      throw learners::ModelFileError((dir / "residence_priors.json").string(), e.what());
    }
  }
  if (models.has("costmaps/index.json")) {
    const nlohmann::json index = models.json("costmaps/index.json");
    for (const auto& entry : index.at("costmaps")) {
      if (!entry.contains("model")) continue;
      auto any = models.model(entry.at("model").get<std::string>());
      if (auto* m = std::get_if<learners::Mmvg>(&any)) {
        out->costmaps_.emplace(entry.at("key").get<std::string>(), std::move(*m));
      }
    }
  }
  if (models.has("expectation/models.json")) {
    out->expectation_.emplace(learners::ExpectationModel::load(models));
  }
  if (models.has("prototypical_experience.json")) {
    out->prototypical_ = models.json("prototypical_experience.json");
  }
  return out;
}

std::optional<bool> LearnedExperience::skip_optional_step(
    const std::vector<std::string>& chain) const {
  if (prototypical_.is_null()) return std::nullopt;
  return learners::skipping_ranks_better(prototypical_, chain);
}

std::vector<ResidenceCandidate> LearnedExperience::residence_locations(
    const std::string& object_type, const Situation& situation) const {
  std::vector<ResidenceCandidate> out;
  if (!priors_) return out;
  for (const auto& p : priors_->lookup(object_type, situation_labels(situation))) {
    if (p.found >= config_.min_found) out.push_back({p.location, p.probability, kFromExperience});
  }
  return out;
}

std::vector<BasePoseCandidate> LearnedExperience::base_poses(const std::string& object_type,
                                                             const std::string& purpose,
                                                             const Situation& situation, Rng& rng,
                                                             int count) const {
  std::vector<BasePoseCandidate> out;
  if (purpose != "grasp" || count <= 0) return out;
  // The most specific costmap: at the object's location when the situation names it.
  const std::string location =
      situation.is_object() && situation.contains("location") && situation["location"].is_string()
          ? situation["location"].get<std::string>()
          : std::string();
  const learners::Mmvg* model = nullptr;
  if (!location.empty()) {
    auto it = costmaps_.find(learners::costmap_key(object_type, location));
    if (it != costmaps_.end()) model = &it->second;
  }
  if (!model) {
    auto it = costmaps_.find(object_type);
    if (it == costmaps_.end()) return out;
    model = &it->second;
  }
  // Oversample; keep the samples whose grasp the expectation model predicts to succeed most
  // often (Algorithm 5.6: the costmap says where grasps succeeded, not how often they failed
  // there), the densest first among equals.
  struct Sample {
    double success = 0, density = 0;
    std::vector<double> pose;
  };
  std::vector<Sample> samples;
  const int n = count * std::max(1, config_.oversampling);
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.pose = model->sample(rng);
    s.density = model->density(s.pose);
    learners::ParameterValues params{{"object-type", object_type},
                                     {"robot-object-distance", s.pose[0]}};
    if (!location.empty()) params.emplace("location", location);
    if (s.pose.size() > 2) {
      // The grasp's own angle RTP is the object's bearing in the robot frame.
      params.emplace("robot-object-angle", -s.pose[2]);
      params.emplace("base-yaw-offset", s.pose[2]);
    }
    s.success = predicted_success(config_.grasp_task, params).value_or(0.0);
    samples.push_back(std::move(s));
  }
  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) {
    return a.success != b.success ? a.success > b.success : a.density > b.density;
  });
  for (int i = 0; i < count && i < static_cast<int>(samples.size()); ++i) {
    const auto& s = samples[static_cast<std::size_t>(i)].pose;
    BasePoseCandidate c;
    c.distance = s[0];
    c.angle = s[1];
    c.yaw_offset = s.size() > 2 ? s[2] : 0.0;
    c.source = kFromExperience;
    out.push_back(c);
  }
  return out;
}

std::optional<double> LearnedExperience::predicted_success(
    const std::string& task_type, const learners::ParameterValues& params) const {
  if (!expectation_) return std::nullopt;
  double weighted = 0, weight = 0;
  for (const learners::GttNode* node : expectation_->tree().nodes_of(task_type)) {
    const auto p = expectation_->predict(*node, params);
    if (!p.known) continue;
    weighted += p.success() * static_cast<double>(node->instances);
    weight += static_cast<double>(node->instances);
  }
  if (weight <= 0) return std::nullopt;
  return weighted / weight;
}

std::vector<GraspCandidate> LearnedExperience::rank_grasps(const std::string& object_type,
                                                           const std::vector<GraspCandidate>& valid,
                                                           const Situation&) const {
  std::vector<std::optional<double>> success;
  for (const auto& g : valid) {
    success.push_back(
        predicted_success(config_.grasp_task,
                          {{"object-type", object_type}, {"arm", g.arm}, {"grasp-type", g.grasp}}));
  }
  return rank_beyond_margin(valid, success, config_.grasp_margin, config_.min_success, false);
}

std::vector<PlacementCandidate> LearnedExperience::rank_placements(
    const std::string& object_type, const std::vector<PlacementCandidate>& valid,
    const Situation&) const {
  std::vector<std::optional<double>> success;
  for (const auto& p : valid) {
    success.push_back(predicted_success(config_.place_task, {{"object-type", object_type},
                                                             {"placement-x", p.x},
                                                             {"placement-y", p.y},
                                                             {"placement-yaw", p.yaw}}));
  }
  // None is dropped: the plan filters the spots by free space afterwards.
  return rank_beyond_margin(valid, success, config_.placement_margin, 0.0, true);
}

}  // namespace autoexp::scenario::plans
