// Selecting memories of an archive and reading them for the learners.
#include "learners/experience_source.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "learners/internal/sqlite_read.h"
#include "recorder/error.h"

namespace autoexp::learners {

namespace {

using recorder::ParameterKind;

// The supervisor's episodes of the selection that have an ingested memory.
std::vector<SourceEpisode> campaign_episodes(sqlite3* db, const std::string& path,
                                             const ExperienceSelection& s) {
  if (!internal::has_table(db, "campaigns") || !internal::has_table(db, "episodes")) {
    throw ExperienceError(path,
                          "--campaign given, but the archive has no supervisor tables "
                          "(campaigns, episodes): it holds no campaign");
  }
  {
    internal::Query c(db, "SELECT 1 FROM campaigns WHERE id = ?");
    c.bind(1, *s.campaign);
    if (!c.step()) throw ExperienceError(path, fmt::format("no campaign {}", *s.campaign));
  }
  internal::Query q(db,
                    "SELECT em_episode_id, episode_index, is_control, model_version "
                    "FROM episodes WHERE campaign_id = ? AND em_episode_id IS NOT NULL "
                    "AND (?2 IS NULL OR episode_index < ?2) ORDER BY em_episode_id");
  q.bind(1, *s.campaign);
  if (s.until_episode) {
    q.bind(2, *s.until_episode);
  } else {
    q.bind_null(2);
  }
  std::vector<SourceEpisode> out;
  while (q.step()) {
    SourceEpisode e;
    e.em_episode_id = q.integer(0);
    e.episode_index = q.integer(1);
    e.is_control = q.integer(2) != 0;
    e.model_version = q.text(3);
    out.push_back(std::move(e));
  }
  return out;
}

// Keeps only parameters of the given kinds.
void restrict_kinds(recorder::TaskInstance& t, const std::set<ParameterKind>& kinds) {
  auto drop = [&](std::vector<recorder::ActiveParameter>& v) {
    v.erase(
        std::remove_if(v.begin(), v.end(),
                       [&](const recorder::ActiveParameter& p) { return !kinds.count(p.kind); }),
        v.end());
  };
  drop(t.own);
  drop(t.inherited);
}

}  // namespace

std::string kinds_text(const std::vector<ParameterKind>& kinds) {
  std::string out;
  for (ParameterKind k : kinds) {
    if (!out.empty()) out += ",";
    out += recorder::to_string(k);
  }
  return out;
}

ExperienceSet load_experience(const std::string& path, const ExperienceSelection& selection) {
  if (selection.until_episode && !selection.campaign) {
    throw ExperienceError(path,
                          "--until-episode needs --campaign (episode indices are per "
                          "campaign)");
  }
  internal::SqliteHandle handle;
  try {
    handle = internal::open_read_only(path);
  } catch (const std::runtime_error& e) {
    throw ExperienceError(path, e.what());
  }
  sqlite3* db = handle.get();
  if (!internal::has_table(db, "em_episodes") || !internal::has_table(db, "em_contexts")) {
    throw ExperienceError(path,
                          "no episodic-memory tables (em_episodes, em_contexts): not an "
                          "autoexp archive");
  }
  ExperienceSet set;
  set.selection = selection;
  try {
    // Which memories, and which of them are complete.
    std::map<std::int64_t, recorder::EpisodeSummary> summaries;
    for (auto& s : recorder::list_episodes(db)) summaries.emplace(s.id, std::move(s));
    std::vector<SourceEpisode> wanted;
    if (selection.campaign) {
      wanted = campaign_episodes(db, path, selection);
    } else {
      for (const auto& [id, s] : summaries) {
        SourceEpisode e;
        e.em_episode_id = id;
        wanted.push_back(std::move(e));
      }
    }
    for (auto& e : wanted) {
      auto it = summaries.find(e.em_episode_id);
      if (it == summaries.end() || !it->second.complete) {
        ++set.skipped_episodes;
        continue;
      }
      e.source_key = it->second.source_key;
      set.episodes.push_back(std::move(e));
    }
    if (set.episodes.empty()) {
      set.kinds = selection.kinds.empty() ? std::vector<ParameterKind>{ParameterKind::kRtp}
                                          : selection.kinds;
      return set;
    }

    // Every ended context with RTPs and arguments; the kinds are resolved afterwards.
    recorder::TaskQuery query;
    for (const auto& e : set.episodes) query.episodes.push_back(e.em_episode_id);
    query.kinds = selection.kinds.empty()
                      ? std::vector<ParameterKind>{ParameterKind::kRtp, ParameterKind::kArgument}
                      : selection.kinds;
    set.instances = recorder::query_task_instances(db, query);
    set.kinds = selection.kinds;
    if (set.kinds.empty()) {
      bool any_rtp = false;
      for (const auto& t : set.instances) {
        for (const auto& p : t.own) any_rtp = any_rtp || p.kind == ParameterKind::kRtp;
        if (any_rtp) break;
      }
      set.kinds = {any_rtp ? ParameterKind::kRtp : ParameterKind::kArgument};
    }
    const std::set<ParameterKind> keep(set.kinds.begin(), set.kinds.end());
    for (auto& t : set.instances) restrict_kinds(t, keep);

    // The whole memories for the structural models.
    set.memories.reserve(set.episodes.size());
    for (const auto& e : set.episodes) {
      set.memories.push_back(recorder::load_episode(db, e.em_episode_id));
    }
  } catch (const recorder::RecorderError& e) {
    throw ExperienceError(path, e.detail());
  }
  return set;
}

}  // namespace autoexp::learners
