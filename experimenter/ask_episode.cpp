// The per-episode questions of `autoexp ask`: what-happened (narrative) and why-failed
// (failure chains), read from the episode's memory through the recorder.
#include <algorithm>
#include <map>

#include "experimenter/ask.h"
#include "recorder/episode_data.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

namespace {

using recorder::ContextRecord;
using recorder::EpisodeData;

struct Tree {
  EpisodeData data;
  std::map<std::int64_t, const ContextRecord*> by_id;
  std::map<std::int64_t, std::vector<std::int64_t>> children;

  const ContextRecord& context(std::int64_t id) const { return *by_id.at(id); }
  int depth(std::int64_t id) const {
    int d = 0;
    for (auto c = by_id.at(id); c->parent_id != 0; c = by_id.at(c->parent_id)) ++d;
    return d;
  }
  // "set-table/fetch-and-place#2/fetch-object" (#n: 1-based among same-type siblings > 1).
  std::string path(std::int64_t id) const {
    std::vector<std::string> parts;
    for (auto c = by_id.at(id);; c = by_id.at(c->parent_id)) {
      const auto& siblings = children.at(c->parent_id);
      int same = 0, position = 0;
      for (const auto s : siblings) {
        if (by_id.at(s)->task_type != c->task_type) continue;
        ++same;
        if (s == c->id) position = same;
      }
      std::string part = c->task_type;
      if (same > 1) part.append("#").append(std::to_string(position));
      parts.push_back(std::move(part));
      if (c->parent_id == 0) break;
    }
    std::string out;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) join_to(out, "/", *it);
    return out;
  }
};

Tree load_tree(const AskArchive& archive, const EpisodeInfo& episode) {
  if (!episode.em_episode_id || !archive.has_memories())
    throw AskError("episode " + std::to_string(episode.id) +
                   " has no recorded memory (run status " + episode.status +
                   (episode.failure_detail.empty() ? "" : ": ") + episode.failure_detail + ")");
  Tree t;
  try {
    t.data = recorder::load_episode(archive.db(), *episode.em_episode_id);
  } catch (const recorder::RecorderError& e) {
    throw AskError(e.what());
  }
  t.children[0];
  for (const auto& c : t.data.contexts) {
    t.by_id[c.id] = &c;
    t.children[c.parent_id].push_back(c.id);
    t.children[c.id];
  }
  return t;
}

nlohmann::json parameters_of(const Tree& t, std::int64_t context) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& p : t.data.parameters) {
    if (p.context_id != context || p.kind == recorder::ParameterKind::kAnnotation) continue;
    if (const auto* pose = std::get_if<recorder::Pose>(&p.value))
      out[p.name] = {{"frame", pose->frame},
                     {"x", pose->x},
                     {"y", pose->y},
                     {"z", pose->z},
                     {"yaw", yaw_of(*pose)}};
    else if (const auto* number = std::get_if<double>(&p.value))
      out[p.name] = *number;
    else if (const auto* flag = std::get_if<bool>(&p.value))
      out[p.name] = *flag;
    else
      out[p.name] = recorder::value_to_text(p.value);
  }
  return out;
}

std::string outcome_of(const ContextRecord& c) {
  if (!c.success) return "open";
  return *c.success ? recorder::kSuccessOutcome
                    : (c.failure_class.empty() ? recorder::kUnnamedFailure : c.failure_class);
}

nlohmann::json episode_header(const EpisodeInfo& e) {
  return {{"episode", e.id},
          {"campaign", e.campaign_id},
          {"index", e.index},
          {"seed", std::to_string(e.seed)},
          {"variance", e.variance},
          {"model_version", e.model_version},
          {"run_status", e.status},
          {"task_outcome", e.task_outcome},
          {"success", e.success},
          {"duration_s", e.duration_sim ? nlohmann::json(*e.duration_sim) : nullptr}};
}

// Everything that happened to failure `id`: thrower and each catch/rethrow, with whether the
// last catcher recovered (ended successfully).
nlohmann::json failure_story(const Tree& t, const recorder::FailureRecord& f) {
  nlohmann::json steps = nlohmann::json::array();
  std::int64_t last_catcher = 0;
  bool rethrown_last = false;
  for (const auto& h : t.data.failure_handling) {
    if (h.failure_id != f.id) continue;
    const bool caught = h.action == recorder::FailureAction::kCaught;
    steps.push_back({{"action", caught ? "caught" : "rethrown"},
                     {"by", t.path(h.context_id)},
                     {"task", t.context(h.context_id).task_type}});
    if (caught) last_catcher = h.context_id;
    rethrown_last = !caught;
  }
  std::string fate = "not caught";
  if (last_catcher != 0) {
    const auto& c = t.context(last_catcher);
    if (rethrown_last)
      fate = "rethrown by " + c.task_type;
    else if (c.success && *c.success)
      fate = "handled by " + c.task_type;
    else
      fate = "caught by " + c.task_type + ", which failed too";
  }
  return {{"id", f.id},
          {"class", f.failure_class},
          {"message", f.message},
          {"thrown_in", t.path(f.context_id)},
          {"time_s", f.time_sim ? nlohmann::json(*f.time_sim) : nullptr},
          {"handling", steps},
          {"fate", fate}};
}

nlohmann::json chain_of(const Tree& t, std::int64_t id) {
  const auto& c = t.context(id);
  nlohmann::json node = {{"path", t.path(id)},
                         {"task", c.task_type},
                         {"failure_class", outcome_of(c)},
                         {"parameters", parameters_of(t, id)}};
  nlohmann::json own = nlohmann::json::array(), rethrown = nlohmann::json::array();
  for (const auto& f : t.data.failures)
    if (f.context_id == id) own.push_back(failure_story(t, f));
  for (const auto& h : t.data.failure_handling)
    if (h.context_id == id && h.action == recorder::FailureAction::kRethrown)
      for (const auto& f : t.data.failures)
        if (f.id == h.failure_id) rethrown.push_back(failure_story(t, f));
  node["thrown_here"] = own;
  node["rethrown_here"] = rethrown;
  nlohmann::json causes = nlohmann::json::array();
  for (const auto child : t.children.at(id)) {
    const auto& cc = t.context(child);
    if (cc.success && !*cc.success) causes.push_back(chain_of(t, child));
  }
  node["failed_subtasks"] = causes;
  return node;
}

}  // namespace

nlohmann::json ask_what_happened(const AskArchive& archive, std::int64_t episode_id,
                                 int max_depth) {
  const EpisodeInfo episode = archive.episode(episode_id);
  const Tree t = load_tree(archive, episode);
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& c : t.data.contexts) {
    const int depth = t.depth(c.id);
    if (max_depth >= 0 && depth > max_depth) continue;
    nlohmann::json step = {
        {"context", c.id},
        {"depth", depth},
        {"task", c.task_type},
        {"start_s", c.start_sim},
        {"duration_s", c.end_sim ? nlohmann::json(*c.end_sim - c.start_sim) : nullptr},
        {"outcome", outcome_of(c)},
        {"parameters", parameters_of(t, c.id)}};
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& f : t.data.failures)
      if (f.context_id == c.id) failures.push_back(failure_story(t, f));
    step["failures"] = failures;
    nlohmann::json objects = nlohmann::json::array();
    for (const auto& o : t.data.objects)
      if (o.context_id == c.id)
        objects.push_back({{"name", o.name}, {"type", o.object_type}, {"purpose", o.purpose}});
    step["objects"] = objects;
    steps.push_back(std::move(step));
  }
  nlohmann::json answer = {{"question", "what-happened"}};
  answer.update(episode_header(episode));
  answer["tasks"] = t.data.contexts.size();
  answer["failures"] = t.data.failures.size();
  answer["steps"] = steps;
  return answer;
}

nlohmann::json ask_why_failed(const AskArchive& archive, std::int64_t episode_id) {
  const EpisodeInfo episode = archive.episode(episode_id);
  const Tree t = load_tree(archive, episode);
  nlohmann::json chains = nlohmann::json::array();
  // Top-most failed contexts: failed top-level tasks (whose failed sub-tasks form their
  // chain), and failed tasks whose parent recovered from them.
  for (const auto& c : t.data.contexts) {
    if (!c.success || *c.success) continue;
    const bool recovered = c.parent_id != 0 && t.context(c.parent_id).success.value_or(false);
    if (c.parent_id != 0 && !recovered) continue;  // part of its parent's chain
    auto chain = chain_of(t, c.id);
    chain["recovered"] = recovered;
    chains.push_back(std::move(chain));
  }
  // Failures recovered from: caught last by a context that succeeded.
  std::map<std::string, std::int64_t> recovered;
  for (const auto& f : t.data.failures) {
    const auto story = failure_story(t, f);
    const std::string fate = story["fate"];
    if (fate.rfind("handled by ", 0) == 0) ++recovered[f.failure_class + " " + fate];
  }
  nlohmann::json answer = {{"question", "why-failed"}};
  answer.update(episode_header(episode));
  answer["failed_tasks"] = chains;
  answer["recovered"] = recovered;
  return answer;
}

}  // namespace autoexp::experimenter
