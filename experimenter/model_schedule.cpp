// Learning schedule: batch gating, nightly rebuilds, learner child processes.
#include "experimenter/model_schedule.h"

#include <boost/process.hpp>

#include <chrono>
#include <cstdio>

namespace autoexp::experimenter {

namespace bp = boost::process;
namespace fs = std::filesystem;

std::vector<std::string> expand_learner_command(const std::vector<std::string>& command,
                                                const std::map<std::string, std::string>& values) {
  std::vector<std::string> out;
  for (std::string arg : command) {
    for (const auto& [key, value] : values) {
      const std::string token = "{" + key + "}";
      for (auto at = arg.find(token); at != std::string::npos;
           at = arg.find(token, at + value.size()))
        arg.replace(at, token.size(), value);
    }
    out.push_back(std::move(arg));
  }
  return out;
}

ModelSchedule::ModelSchedule(const Experiment& experiment, Archive& archive,
                             std::int64_t campaign_id, fs::path archive_path,
                             fs::path autoexp_program)
    : ex_(experiment),
      archive_(archive),
      campaign_id_(campaign_id),
      archive_path_(fs::absolute(archive_path)),
      program_(std::move(autoexp_program)),
      models_dir_(archive_path_.parent_path() / ("campaign-" + std::to_string(campaign_id)) /
                  "models"),
      versions_(archive.model_versions(campaign_id)) {}

int ModelSchedule::batch_of(std::int64_t index) const {
  const int n = ex_.campaign.learning.batch_episodes;
  return n > 0 ? static_cast<int>(index / n) : 0;
}

bool ModelSchedule::needs_build_before(std::int64_t index) const {
  const int batch = batch_of(index);
  if (batch == 0) return false;
  for (const auto& v : versions_)  // built or failed: the batch may start either way
    if (v.batch == batch && v.version.rfind("v", 0) == 0) return false;
  return true;
}

namespace {

std::string local_date(std::time_t now) {
  std::tm local{};
  localtime_r(&now, &local);
  char text[16];
  std::strftime(text, sizeof text, "%Y%m%d", &local);
  return text;
}

}  // namespace

bool ModelSchedule::nightly_due(std::time_t now) const {
  const std::string& at = ex_.campaign.learning.nightly_at;
  if (at.empty()) return false;
  std::tm local{};
  localtime_r(&now, &local);
  const int minutes = local.tm_hour * 60 + local.tm_min;
  const int due = std::stoi(at.substr(0, 2)) * 60 + std::stoi(at.substr(3, 2));
  if (minutes < due) return false;
  const std::string name = "nightly-" + local_date(now);
  for (const auto& v : versions_)
    if (v.version == name) return false;
  return true;
}

std::vector<std::string> ModelSchedule::learner_argv(const fs::path& out,
                                                     std::int64_t until) const {
  std::vector<std::string> command = ex_.campaign.learning.command;
  if (command.empty())
    command = {"{autoexp}", "learn",      "--archive",  "{archive}",       "--out",
               "{out}",     "--campaign", "{campaign}", "--until-episode", "{until}"};
  return expand_learner_command(command, {{"archive", archive_path_.string()},
                                          {"out", out.string()},
                                          {"campaign", std::to_string(campaign_id_)},
                                          {"until", std::to_string(until)},
                                          {"autoexp", program_.string()}});
}

std::optional<ModelVersion> ModelSchedule::build(std::int64_t next_index, std::int64_t until,
                                                 bool nightly, const std::atomic<bool>* stop,
                                                 std::time_t now) {
  ModelVersion m;
  m.batch = batch_of(next_index);
  m.version = nightly ? "nightly-" + local_date(now ? now : std::time(nullptr))
                      : "v" + std::to_string(m.batch);
  m.directory = models_dir_ / m.version;
  m.source_episodes = static_cast<int>(until);
  std::error_code ec;
  fs::remove_all(m.directory, ec);  // a killed earlier build of the same version
  fs::create_directories(models_dir_);
  const fs::path log = models_dir_ / (m.version + ".log");

  // The learner is a child process of its own, bounded by the learning timeout.
  const auto argv = learner_argv(m.directory, until);
  std::string failure;
  const auto exe = argv[0].find('/') == std::string::npos ? bp::search_path(argv[0])
                                                          : boost::filesystem::path(argv[0]);
  if (exe.empty() || !fs::exists(exe.string())) {
    failure = "learner command not found: " + argv[0];
  } else {
    std::error_code start_error;
    bp::group group;
    bp::child child(exe, std::vector<std::string>(argv.begin() + 1, argv.end()),
                    bp::std_in<bp::null, (bp::std_out & bp::std_err)> log.string(), group,
                    start_error);
    if (start_error) {
      failure = "cannot start the learner: " + start_error.message();
    } else {
      const auto deadline = std::chrono::steady_clock::now() +
                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(ex_.campaign.learning.timeout_s));
      bool finished = false;
      while (!finished && std::chrono::steady_clock::now() < deadline) {
        if (stop && stop->load()) {  // the supervisor stops: no model, nothing recorded
          group.terminate();
          child.wait();
          return std::nullopt;
        }
        finished = child.wait_for(std::chrono::milliseconds(100));
      }
      if (!finished) {
        group.terminate();
        child.wait();
        failure =
            "learner timed out after " + std::to_string(ex_.campaign.learning.timeout_s) + " s";
      } else if (child.exit_code() != 0) {
        failure = "learner exited with status " + std::to_string(child.exit_code());
      } else if (!fs::exists(m.directory / "manifest.json")) {
        failure = "learner wrote no " + (m.directory / "manifest.json").string();
      }
    }
  }
  m.status = failure.empty() ? "built" : "failed";
  m.detail = failure.empty() ? "log: " + log.string() : failure + "; log: " + log.string();
  archive_.add_model_version(campaign_id_, m);
  versions_.push_back(m);
  return m;
}

ModelChoice ModelSchedule::models_for(std::int64_t index) const {
  const int batch = batch_of(index);
  ModelChoice choice;
  for (const auto& v : versions_)  // oldest first: the last usable one wins
    if (v.status == "built" && v.batch <= batch) choice = {v.version, v.directory};
  return choice;
}

}  // namespace autoexp::experimenter
