// The recorder's `autoexp` sub-commands: export, import-owl, stats, episodes.
#include "recorder/cli.h"

#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/export.h"
#include "recorder/internal/sqlite.h"
#include "recorder/internal/text.h"
#include "recorder/owl_import.h"
#include "recorder/query.h"
#include "recorder/stats.h"

namespace autoexp::recorder {

namespace {

constexpr int kExitBadInput = 2;

// Runs `body`; a RecorderError becomes one line on stderr and exit code 2.
template <typename F>
void guarded(const char* command, F&& body) {
  try {
    body();
  } catch (const RecorderError& e) {
    std::fprintf(stderr, "autoexp %s: error: %s\n", command, e.what());
    throw CLI::RuntimeError(kExitBadInput);
  }
}

[[noreturn]] void bad_input(const char* command, const std::string& message) {
  std::fprintf(stderr, "autoexp %s: error: %s\n", command, message.c_str());
  throw CLI::RuntimeError(kExitBadInput);
}

void emit(const std::string& text, const std::string& out) {
  if (out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    write_text_file(out, text);
  }
}

std::vector<ParameterKind> parse_kinds(const std::string& list, const char* command) {
  std::vector<ParameterKind> kinds;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto kind = parse_parameter_kind(item);
    if (!kind) {
      bad_input(command, "--kinds: unknown parameter kind '" + item +
                             "' (expected rtp, argument, result or annotation)");
    }
    kinds.push_back(*kind);
  }
  if (kinds.empty()) bad_input(command, "--kinds: give at least one kind");
  return kinds;
}

// A file name for a task type (ARFF per type).
std::string file_stem(const std::string& task_type) {
  std::string out;
  for (const char c : task_type) {
    const auto u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) || c == '-' || c == '_' || c == '.') ? c : '_';
  }
  return out.empty() ? "task" : out;
}

struct ExportArgs {
  std::string archive, format, out, task, kinds = "rtp";
  std::int64_t episode = 0;
};

void run_export(const ExportArgs& a) {
  const auto db = internal::open_database(a.archive, internal::OpenMode::kReadOnly);
  if (a.format == "arff") {
    TaskQuery query;
    query.kinds = parse_kinds(a.kinds, "export");
    if (a.episode != 0) {
      load_episode(db.get(), a.episode);  // checks that it exists
      query.episodes = {a.episode};
    }
    std::vector<std::string> types;
    if (!a.task.empty()) {
      types.push_back(a.task);
    } else {
      if (a.out.empty()) bad_input("export", "--format arff without --task needs --out DIRECTORY");
      for (const auto& t : list_task_types(db.get())) types.push_back(t.task_type);
    }
    for (const auto& type : types) {
      query.task_type = type;
      const auto instances = query_task_instances(db.get(), query);
      const std::string text = export_arff(instances, "autoexp-" + type);
      if (a.task.empty()) {
        std::filesystem::create_directories(a.out);
        write_text_file(std::filesystem::path(a.out) / (file_stem(type) + ".arff"), text);
      } else {
        emit(text, a.out);
      }
    }
    return;
  }
  if (a.episode == 0) bad_input("export", "--episode is required for --format " + a.format);
  const EpisodeData data = load_episode(db.get(), a.episode);
  if (a.format == "dot") {
    emit(export_dot(data), a.out);
  } else if (a.format == "owl") {
    emit(export_owl(data), a.out);
  } else if (a.out.empty()) {
    const std::string text = "{\"tf\": " + export_tf_json(data) +
                             ", \"logged_designators\": " + export_designators_json(data) + "}\n";
    emit(text, "");
  } else {
    std::filesystem::create_directories(a.out);
    write_text_file(std::filesystem::path(a.out) / "tf.json", export_tf_json(data));
    write_text_file(std::filesystem::path(a.out) / "logged_designators.json",
                    export_designators_json(data));
  }
}

void add_export(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", "Export an episodic memory as DOT, OWL, JSON or ARFF");
  cmd->add_option("--archive", args->archive, "Archive or episode.db")->required();
  cmd->add_option("--episode", args->episode,
                  "Memory id (see `autoexp episodes`); for ARFF optional (default: all)");
  cmd->add_option("--format", args->format, "dot | owl | json | arff")
      ->required()
      ->check(CLI::IsMember({"dot", "owl", "json", "arff"}));
  cmd->add_option("--out", args->out,
                  "Output file (dot, owl, arff --task) or directory (json, arff); default stdout");
  cmd->add_option("--task", args->task, "ARFF: the task type (default: one file per type)");
  cmd->add_option("--kinds", args->kinds,
                  "ARFF: parameter kinds used as attributes, e.g. rtp,argument (default rtp)");
  cmd->callback([args] { guarded("export", [&] { run_export(*args); }); });
}

void add_import_owl(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto archive = std::make_shared<std::string>();
  auto* cmd =
      app.add_subcommand("import-owl", "Import a SEMREC/KnowRob OWL memory into an archive");
  cmd->add_option("file", *file, "OWL file (e.g. cram_log.owl)")->required();
  cmd->add_option("--archive", *archive, "Archive (created if missing)")->required();
  cmd->callback([file, archive] {
    guarded("import-owl", [&] {
      const auto db = internal::open_database(*archive, internal::OpenMode::kCreate);
      internal::exec(db.get(), "PRAGMA journal_mode = WAL");
      for (const auto& r : import_owl(db.get(), *file)) {
        std::printf("%s episode %lld: %lld task contexts, %lld failures (%s)\n",
                    r.already_present ? "already imported as" : "imported as",
                    static_cast<long long>(r.em_episode_id), static_cast<long long>(r.task_count),
                    static_cast<long long>(r.failure_count),
                    internal::printable(r.source_key).c_str());
      }
    });
  });
}

void add_stats(CLI::App& app) {
  auto archive = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "stats", "Per task type: occurrences, time histogram, failures (thesis Table 7.2)");
  cmd->add_option("--archive", *archive, "Archive or episode.db")->required();
  cmd->add_option("--task", *task, "Only this task type");
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([archive, task, json] {
    guarded("stats", [&] {
      const auto db = internal::open_database(*archive, internal::OpenMode::kReadOnly);
      const auto table = compute_stats(db.get(), *task);
      if (!task->empty() && table.rows.empty()) {
        bad_input("stats", "no task contexts of type '" + *task + "' in " + *archive);
      }
      const std::string text =
          *json
              ? stats_to_json(table).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                    "\n"
              : format_stats(table);
      std::fwrite(text.data(), 1, text.size(), stdout);
    });
  });
}

void add_episodes(CLI::App& app) {
  auto archive = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("episodes", "List the episodic memories in an archive");
  cmd->add_option("--archive", *archive, "Archive or episode.db")->required();
  cmd->callback([archive] {
    guarded("episodes", [&] {
      const auto db = internal::open_database(*archive, internal::OpenMode::kReadOnly);
      std::printf("%6s  %-8s  %6s  %8s  %10s  %-12s  %s\n", "id", "state", "tasks", "failures",
                  "duration_s", "outcome", "source");
      for (const auto& e : list_episodes(db.get())) {
        const std::string duration =
            e.start_sim && e.end_sim ? fmt::format("{:.3f}", *e.end_sim - *e.start_sim) : "-";
        std::printf("%6lld  %-8s  %6lld  %8lld  %10s  %-12s  %s\n", static_cast<long long>(e.id),
                    e.complete ? "complete" : "partial", static_cast<long long>(e.task_count),
                    static_cast<long long>(e.failure_count), duration.c_str(),
                    internal::printable(e.outcome.empty() ? "-" : e.outcome).c_str(),
                    internal::printable(e.source_key).c_str());
      }
    });
  });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_export(app);
  add_import_owl(app);
  add_stats(app);
  add_episodes(app);
}

}  // namespace autoexp::recorder
