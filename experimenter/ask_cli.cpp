// `autoexp ask`: one sub-command per question, sharing --archive, --campaign, --task, --json.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

#include "experimenter/ask.h"
#include "experimenter/internal/sqlite.h"
#include "recorder/error.h"

namespace autoexp::experimenter {

namespace {

struct AskArgs {
  std::string archive, task, object, location, by = "object,location,arm";
  std::int64_t campaign = 0, episode = 0;
  int depth = -1, min_attempts = 1;
  bool json = false;
};

// Runs one question; bad input becomes one line on stderr and exit code 2.
template <typename F>
void answer(const AskArgs& a, const char* question, F&& compute) {
  try {
    const AskArchive archive(a.archive);
    const nlohmann::json result = compute(archive);
    const std::string text =
        a.json ? result.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"
               : format_answer(result);
    std::fwrite(text.data(), 1, text.size(), stdout);
  } catch (const AskError& e) {
    std::fprintf(stderr, "autoexp ask %s: %s\n", question, e.what());
    throw CLI::RuntimeError(2);
  } catch (const recorder::RecorderError& e) {
    std::fprintf(stderr, "autoexp ask %s: %s\n", question, e.what());
    throw CLI::RuntimeError(2);
  } catch (const internal::SqliteError& e) {
    std::fprintf(stderr, "autoexp ask %s: %s\n", question, e.what());
    throw CLI::RuntimeError(2);
  }
}

AskScope scope_of(const AskArgs& a) {
  AskScope s;
  if (a.campaign > 0) s.campaign = a.campaign;
  s.task = a.task;
  return s;
}

}  // namespace

void add_ask_command(CLI::App& app) {
  auto a = std::make_shared<AskArgs>();
  auto* ask = app.add_subcommand("ask", "Answer the thesis's high-level questions from an archive");
  ask->require_subcommand(1);
  ask->add_option("--archive", a->archive, "Campaign archive")->required();
  ask->add_option("--campaign", a->campaign, "Campaign id (default: the latest)");
  ask->add_option("--task", a->task, "Task type to look at (default: chosen from the data)");
  ask->add_flag("--json", a->json, "Print the answer as JSON");

  auto* stand = ask->add_subcommand(
      "where-to-stand", "Good base poses relative to an object for grasping it, clustered");
  stand->fallthrough();
  stand->add_option("--object", a->object, "Object type, e.g. Cup")->required();
  stand->add_option("--location", a->location, "Only grasps from this location, e.g. fridge");
  stand->callback([a] {
    answer(*a, "where-to-stand", [&](const AskArchive& archive) {
      return ask_where_to_stand(
          archive, scope_of(*a), a->object,
          a->location.empty() ? std::nullopt : std::optional<std::string>(a->location));
    });
  });

  auto* hard = ask->add_subcommand("hardest", "Failure rates of grasps by object, location, arm");
  hard->fallthrough();
  hard->add_option("--by", a->by, "Comma-separated dimensions (object, location, arm, any RTP)");
  hard->add_option("--min-attempts", a->min_attempts, "Leave out smaller groups");
  hard->callback([a] {
    answer(*a, "hardest", [&](const AskArchive& archive) {
      std::vector<std::string> dims;
      std::stringstream in(a->by);
      for (std::string d; std::getline(in, d, ',');)
        if (!d.empty()) dims.push_back(d);
      return ask_hardest(archive, scope_of(*a), dims, a->min_attempts);
    });
  });

  auto* found =
      ask->add_subcommand("where-found", "Where objects of a type were found, by context");
  found->fallthrough();
  found->add_option("--object", a->object, "Object type")->required();
  found->callback([a] {
    answer(*a, "where-found", [&](const AskArchive& archive) {
      return ask_where_found(archive, scope_of(*a), a->object);
    });
  });

  auto* what = ask->add_subcommand("what-happened", "A readable narrative of one episode");
  what->fallthrough();
  what->add_option("--episode", a->episode, "Episode id (see `autoexp report`)")->required();
  what->add_option("--depth", a->depth, "Deepest task level shown (default: all)");
  what->callback([a] {
    answer(*a, "what-happened", [&](const AskArchive& archive) {
      return ask_what_happened(archive, a->episode, a->depth);
    });
  });

  auto* why =
      ask->add_subcommand("why-failed", "The failure chain of each failed task of an episode");
  why->fallthrough();
  why->add_option("--episode", a->episode, "Episode id")->required();
  why->callback([a] {
    answer(*a, "why-failed",
           [&](const AskArchive& archive) { return ask_why_failed(archive, a->episode); });
  });
}

}  // namespace autoexp::experimenter
