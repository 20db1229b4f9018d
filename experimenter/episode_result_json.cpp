// JSON (de)serialisation of episode results, and atomic file writes.
#include "experimenter/episode_result_json.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace autoexp::experimenter {

namespace {

nlohmann::json worker_json(const WorkerResult& w) {
  nlohmann::json checklist = nlohmann::json::array();
  for (const auto& [name, t] : w.checklist_times) checklist.push_back({name, t});
  return {{"role", w.role},
          {"position", w.position},
          {"command", w.command},
          {"argv", w.argv},
          {"status", w.status},
          {"exit_code", w.exit_code ? nlohmann::json(*w.exit_code) : nlohmann::json()},
          {"signal", w.signal ? nlohmann::json(*w.signal) : nlohmann::json()},
          {"checklist", checklist},
          {"missing", w.missing},
          {"quithook", w.quithook},
          {"started_at", w.started_at},
          {"ended_at", w.ended_at}};
}

WorkerResult worker_from(const nlohmann::json& j) {
  WorkerResult w;
  w.role = j.at("role").get<std::string>();
  w.position = j.at("position").get<int>();
  w.command = j.at("command").get<std::string>();
  w.argv = j.at("argv").get<std::vector<std::string>>();
  w.status = j.at("status").get<std::string>();
  if (!j.at("exit_code").is_null()) w.exit_code = j["exit_code"].get<int>();
  if (!j.at("signal").is_null()) w.signal = j["signal"].get<int>();
  for (const auto& item : j.at("checklist"))
    w.checklist_times.emplace_back(item.at(0).get<std::string>(), item.at(1).get<double>());
  w.missing = j.at("missing").get<std::vector<std::string>>();
  w.quithook = j.at("quithook").get<std::string>();
  w.started_at = j.at("started_at").get<double>();
  w.ended_at = j.at("ended_at").get<double>();
  return w;
}

}  // namespace

RunStatus run_status_from_string(const std::string& name) {
  for (RunStatus s : {RunStatus::kCompleted, RunStatus::kTimeout, RunStatus::kQuithook,
                      RunStatus::kCrashed, RunStatus::kSetupFailed, RunStatus::kInterrupted})
    if (name == to_string(s)) return s;
  throw std::runtime_error("unknown run status '" + name + "'");
}

nlohmann::json to_json(const EpisodeResult& r) {
  nlohmann::json workers = nlohmann::json::array();
  for (const auto& w : r.workers) workers.push_back(worker_json(w));
  return {{"status", to_string(r.status)},
          {"failure_worker", r.failure_worker},
          {"failure_detail", r.failure_detail},
          {"workers", workers},
          {"cleaners_ok", r.cleaners_ok},
          {"cleaner_failure", r.cleaner_failure},
          {"tail", r.tail},
          {"started_at", r.started_at},
          {"ended_at", r.ended_at}};
}

EpisodeResult episode_result_from_json(const nlohmann::json& j) {
  try {
    EpisodeResult r;
    r.status = run_status_from_string(j.at("status").get<std::string>());
    r.failure_worker = j.at("failure_worker").get<std::string>();
    r.failure_detail = j.at("failure_detail").get<std::string>();
    for (const auto& w : j.at("workers")) r.workers.push_back(worker_from(w));
    r.cleaners_ok = j.at("cleaners_ok").get<bool>();
    r.cleaner_failure = j.at("cleaner_failure").get<std::string>();
    for (const auto& line : j.at("tail")) r.tail.push_back(line.get<std::string>());
    r.started_at = j.at("started_at").get<double>();
    r.ended_at = j.at("ended_at").get<double>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed episode result: ") + e.what());
  }
}

void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j) {
  const auto tmp = path.string() + ".tmp";
  const std::string text = j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(tmp + ": cannot write");
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error(tmp + ": write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path.string() + ": cannot rename into place");
}

}  // namespace autoexp::experimenter
