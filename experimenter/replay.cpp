// Re-running an archived episode with the campaign's own description, seed, variance and
// model version (experimenter/episode_runner.h), and comparing the memories.
#include "experimenter/replay.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "experimenter/episode_runner.h"
#include "experimenter/experiment_parser.h"
#include "learners/random.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

namespace fs = std::filesystem;

namespace {

bool is_final(const std::string& status) {
  return status != "planned" && status != "running" && status != "interrupted";
}

fs::path fresh_directory(const ReplayOptions& options, std::int64_t episode_id) {
  fs::path dir = options.out;
  if (dir.empty())
    dir = fs::temp_directory_path() /
          ("autoexp-replay-" + std::to_string(episode_id) + "-" + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_empty(dir, ec))
    throw AskError(dir.string() + ": replay directory is not empty (give a new --out)");
  return dir;
}

// Sets one environment variable for its lifetime and restores the earlier value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

std::int64_t count_png(const fs::path& dir) {
  std::int64_t n = 0;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".png") ++n;
  return n;
}

}  // namespace

ReplayResult replay_episode(const AskArchive& archive, std::int64_t episode_id,
                            const ReplayOptions& options) {
  const EpisodeInfo episode = archive.episode(episode_id);
  if (!episode.em_episode_id || !archive.has_memories())
    throw AskError("episode " + std::to_string(episode_id) +
                   " has no archived memory to compare with (run status " + episode.status + ")");
  const CampaignInfo campaign = archive.campaign(episode.campaign_id);
  Experiment experiment;
  try {
    experiment = parse_experiment(campaign.experiment_text, campaign.experiment_file);
  } catch (const std::exception& e) {
    throw AskError("campaign " + std::to_string(campaign.id) +
                   ": stored experiment description does not parse: " + e.what());
  }
  recorder::EpisodeData archived;
  try {
    archived = recorder::load_episode(archive.db(), *episode.em_episode_id);
  } catch (const recorder::RecorderError& e) {
    throw AskError(e.what());
  }

  // The same request the supervisor made (experimenter/internal/campaign_context.cpp).
  ReplayResult result;
  result.episode_id = episode_id;
  result.episode_dir = fresh_directory(options, episode_id);
  EpisodeRequest request;
  request.experiment = &experiment;
  request.campaign_id = campaign.id;
  request.episode_index = episode.index;
  request.seed = episode.seed;
  request.variance = episode.variance;
  // AUTOEXP_MODELS: the directory of the episode's model version ("" before the first).
  for (const auto& v : archive.model_versions(campaign.id))
    if (!episode.model_version.empty() && v.version == episode.model_version)
      request.models = v.directory;
  if (!episode.model_version.empty() && request.models.empty())
    throw AskError("episode " + std::to_string(episode_id) + " used model version " +
                   episode.model_version + ", which model_versions does not list");
  request.episode_dir = result.episode_dir;
  request.command_dir = fs::path(campaign.experiment_file).parent_path();
  request.extra_path = options.extra_path;
  request.grace_period_s = options.grace_period_s;
  request.cleaner_timeout_s = experiment.campaign.cleaner_timeout_s;
  request.tail_lines = experiment.campaign.output_tail_lines;
  std::optional<ScopedEnv> frames_env;
  if (!options.frames.empty()) {
    std::error_code ec;
    if (fs::exists(options.frames) && !fs::is_empty(options.frames, ec))
      throw AskError(options.frames.string() + ": frames directory is not empty");
    fs::create_directories(options.frames, ec);
    if (ec) throw AskError(options.frames.string() + ": cannot create: " + ec.message());
    result.frames_dir = fs::absolute(options.frames);
    frames_env.emplace("AUTOEXP_FRAMES_DIR", result.frames_dir.string());
  }
  const EpisodeResult run = run_episode(request);
  frames_env.reset();
  if (!result.frames_dir.empty()) result.frame_count = count_png(result.frames_dir);
  result.run_status = to_string(run.status);
  result.contexts = static_cast<std::int64_t>(archived.contexts.size());

  if (result.run_status != episode.status) {
    result.divergence =
        Divergence{"episode", "run status", episode.status,
                   result.run_status + (run.failure_detail.empty() ? "" : " (") +
                       run.failure_detail + (run.failure_detail.empty() ? "" : ")")};
    return result;
  }
  const fs::path db = result.episode_dir / "episode.db";
  if (!fs::exists(db)) {
    result.divergence = Divergence{"episode", "episode.db", "recorded", "<absent>"};
    return result;
  }
  try {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    const std::unique_ptr<sqlite3, int (*)(sqlite3*)> replay_db(raw, &sqlite3_close_v2);
    if (rc != SQLITE_OK) throw recorder::RecorderError(db.string(), sqlite3_errstr(rc));
    const auto memories = recorder::list_episodes(replay_db.get());
    if (memories.empty()) {
      result.divergence = Divergence{"episode", "memory", "recorded", "<absent>"};
      return result;
    }
    const auto replayed = recorder::load_episode(replay_db.get(), memories.front().id);
    result.divergence = compare_memories(archived, replayed);
  } catch (const recorder::RecorderError& e) {
    result.divergence = Divergence{"episode", "episode.db", "readable", e.what()};
  }
  result.identical = !result.divergence;
  return result;
}

std::vector<std::int64_t> sample_episodes(const AskArchive& archive,
                                          std::optional<std::int64_t> campaign, int k,
                                          std::uint64_t seed) {
  std::vector<std::int64_t> ids;
  for (const auto& e : archive.episodes(archive.campaign(campaign).id))
    if (e.em_episode_id && is_final(e.status)) ids.push_back(e.id);
  // Partial Fisher-Yates with the project's seeded generator.
  Rng rng(stream_seed(seed, "replay-sample"));
  const std::size_t take = std::min(ids.size(), static_cast<std::size_t>(std::max(k, 0)));
  for (std::size_t i = 0; i < take; ++i) {
    const auto j = static_cast<std::size_t>(
        rng.uniform_int(static_cast<std::int64_t>(i), static_cast<std::int64_t>(ids.size()) - 1));
    std::swap(ids[i], ids[j]);
  }
  ids.resize(take);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string format_replay(const ReplayResult& r) {
  const std::string head = "episode " + std::to_string(r.episode_id) + ": ";
  if (r.identical) return head + "identical (" + std::to_string(r.contexts) + " tasks)";
  const auto& d = *r.divergence;
  return head + "differs at " + d.path + ": " + d.field + ": old " + d.old_value + ", new " +
         d.new_value;
}

nlohmann::json replay_to_json(const ReplayResult& r) {
  nlohmann::json j = {{"episode", r.episode_id},
                      {"identical", r.identical},
                      {"run_status", r.run_status},
                      {"tasks", r.contexts},
                      {"episode_dir", r.episode_dir.string()}};
  if (!r.frames_dir.empty()) {
    j["frames_dir"] = r.frames_dir.string();
    j["frames"] = r.frame_count;
  }
  if (r.divergence)
    j["divergence"] = {{"path", r.divergence->path},
                       {"field", r.divergence->field},
                       {"old", r.divergence->old_value},
                       {"new", r.divergence->new_value}};
  return j;
}

}  // namespace autoexp::experimenter
