// Array-task side of the Slurm backend: manifest I/O and running one task's episodes.
#include "experimenter/slurm_task.h"

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "experimenter/episode_result_json.h"
#include "experimenter/experiment_parser.h"

namespace autoexp::experimenter {

namespace fs = std::filesystem;

void write_manifest(const fs::path& path, const SlurmManifest& m) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& task : m.tasks) {
    nlohmann::json episodes = nlohmann::json::array();
    for (const auto& e : task)
      episodes.push_back({{"episode_id", e.record.id},
                          {"index", e.record.index},
                          {"seed", std::to_string(e.record.seed)},
                          {"variance", e.record.variance},
                          {"models", e.record.model_version},
                          {"models_dir", e.models_dir.string()},
                          {"attempt", e.attempt},
                          {"attempt_id", e.attempt_id},
                          {"dir", e.dir.string()}});
    tasks.push_back(episodes);
  }
  write_json_atomically(path, {{"format", "autoexp-slurm-manifest"},
                               {"version", 1},
                               {"campaign_id", m.campaign_id},
                               {"experiment_file", m.experiment_file.string()},
                               {"experiment_text", m.experiment_text},
                               {"results_dir", m.results_dir.string()},
                               {"extra_path", m.extra_path},
                               {"grace_period_s", m.grace_period_s},
                               {"tasks", tasks}});
}

SlurmManifest read_manifest(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the Slurm manifest");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != "autoexp-slurm-manifest" || j.at("version") != 1)
      throw std::runtime_error("not an autoexp Slurm manifest of version 1");
    SlurmManifest m;
    m.campaign_id = j.at("campaign_id").get<std::int64_t>();
    m.experiment_file = j.at("experiment_file").get<std::string>();
    m.experiment_text = j.at("experiment_text").get<std::string>();
    m.results_dir = j.at("results_dir").get<std::string>();
    m.extra_path = j.at("extra_path").get<std::vector<std::string>>();
    m.grace_period_s = j.at("grace_period_s").get<double>();
    for (const auto& task : j.at("tasks")) {
      auto& episodes = m.tasks.emplace_back();
      for (const auto& e : task) {
        SlurmManifest::Episode ep;
        ep.record.id = e.at("episode_id").get<std::int64_t>();
        ep.record.campaign_id = m.campaign_id;
        ep.record.index = e.at("index").get<std::int64_t>();
        ep.record.seed = std::stoull(e.at("seed").get<std::string>());
        ep.record.variance = e.at("variance");
        ep.record.model_version = e.at("models").get<std::string>();
        ep.attempt = e.at("attempt").get<int>();
        ep.attempt_id = e.at("attempt_id").get<std::int64_t>();
        ep.dir = e.at("dir").get<std::string>();
        ep.models_dir = e.at("models_dir").get<std::string>();
        episodes.push_back(std::move(ep));
      }
    }
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

namespace {

// A worker killed by a signal may be the first sign of scancel or the time limit, whose
// SIGTERM reaches this process a moment later: wait briefly for it before trusting the
// result.
bool stopped_soon_after(const EpisodeResult& r, const std::atomic<bool>* stop) {
  if (!stop) return false;
  bool signalled = false;
  for (const auto& w : r.workers) signalled = signalled || w.signal.has_value();
  const auto deadline = std::chrono::steady_clock::now() +
                        (signalled && r.status != RunStatus::kCompleted ? std::chrono::seconds(2)
                                                                        : std::chrono::seconds(0));
  do {
    if (stop->load()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < deadline);
  return stop->load();
}

}  // namespace

int run_slurm_task(const SlurmManifest& m, int task, const std::atomic<bool>* stop) {
  if (task < 0 || task >= static_cast<int>(m.tasks.size()))
    throw std::runtime_error("array task " + std::to_string(task) + " is not in the manifest (" +
                             std::to_string(m.tasks.size()) + " tasks)");
  const Experiment ex = parse_experiment(m.experiment_text, m.experiment_file);
  for (const auto& e : m.tasks[static_cast<std::size_t>(task)]) {
    if (stop && stop->load()) return 143;
    const fs::path result = m.results_dir / ("attempt-" + std::to_string(e.attempt_id) + ".json");
    if (fs::exists(result)) continue;  // a requeued task: this one is done
    std::error_code ec;
    fs::remove_all(e.dir, ec);
    EpisodeRequest request;
    request.experiment = &ex;
    request.campaign_id = m.campaign_id;
    request.episode_index = e.record.index;
    request.seed = e.record.seed;
    request.variance = e.record.variance;
    request.models = e.models_dir.string();
    request.episode_dir = e.dir;
    request.command_dir = ex.file.parent_path();
    request.extra_path = m.extra_path;
    request.grace_period_s = m.grace_period_s;
    request.cleaner_timeout_s = ex.campaign.cleaner_timeout_s;
    request.tail_lines = ex.campaign.output_tail_lines;
    request.stop = stop;
    const EpisodeResult r = run_episode(request);
    // scancel and the time limit signal every process of the task at once: a worker may
    // die of that signal before the stop flag tore the episode down. Either way the result
    // is not the episode's own; the supervisor maps the task's Slurm state instead.
    if (r.status == RunStatus::kInterrupted || stopped_soon_after(r, stop)) return 143;
    write_json_atomically(result, to_json(r));
    std::printf("autoexp slurm-task: episode %lld attempt %d: %s\n",
                static_cast<long long>(e.record.index), e.attempt, to_string(r.status));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace autoexp::experimenter
