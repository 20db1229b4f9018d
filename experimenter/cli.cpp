// The supervisor's sub-commands of `autoexp`: run, validate, status.
#include "experimenter/cli.h"

#include <unistd.h>

#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "experimenter/campaign.h"
#include "experimenter/experiment_parser.h"
#include "experimenter/ingest_glue.h"
#include "experimenter/progress.h"
#include "experimenter/signals.h"
#include "experimenter/status_report.h"
#include "experimenter/variance.h"

namespace autoexp::experimenter {

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitCleanersFailed = 3;
constexpr int kExitInterrupted = 130;

std::filesystem::path own_bin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

Experiment load_or_exit(const std::string& file) {
  try {
    return load_experiment(file);
  } catch (const ExperimentError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "%s\n", p.c_str());
    throw CLI::RuntimeError(kExitBadInput);
  }
}

void add_validate(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto* cmd =
      app.add_subcommand("validate", "Check an experiment description and list every problem");
  cmd->add_option("file", *file, "Experiment description (YAML)")->required();
  cmd->callback([file] {
    const Experiment ex = load_or_exit(*file);
    std::printf("%s: valid: %zu workers, %zu cleaners, %zu task variances\n", file->c_str(),
                ex.workers.size(), ex.cleaners.size(), ex.variances.size());
  });
}

struct RunArgs {
  std::string file;
  std::string archive;
  int episodes = 0, jobs = 0, retries = -1;
  std::string seed;
  bool no_variance = false, new_campaign = false;
  std::vector<std::string> sets;
};

void add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run", "Run (or resume) the campaign of an experiment description; safe to kill and rerun");
  cmd->add_option("file", a->file, "Experiment description (YAML)")->required();
  cmd->add_option("--archive", a->archive,
                  "Archive file (default: campaign.archive, else runs/<name>/archive.db)");
  cmd->add_option("--episodes", a->episodes, "Episodes in the campaign")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--jobs", a->jobs, "Episodes run at once")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "Campaign seed (unsigned 64-bit)");
  cmd->add_option("--retries", a->retries, "Re-runs of infrastructure failures per episode")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-variance", a->no_variance, "Use every task variance's default");
  cmd->add_option("--set", a->sets, "Fix one task variance: NAME=VALUE (multiple-choice: a,b)");
  cmd->add_flag("--new-campaign", a->new_campaign, "Start a new campaign instead of resuming");
  cmd->callback([a] {
    const Experiment ex = load_or_exit(a->file);
    RunOptions o;
    if (!a->archive.empty()) o.archive = a->archive;
    if (a->episodes > 0) o.episodes = a->episodes;
    if (a->jobs > 0) o.jobs = a->jobs;
    if (a->retries >= 0) o.retries = a->retries;
    if (!a->seed.empty()) {
      std::size_t used = 0;
      try {
        if (a->seed[0] != '-') o.seed = std::stoull(a->seed, &used, 0);
      } catch (const std::exception&) {
      }
      if (!o.seed || used != a->seed.size()) {
        std::fprintf(stderr, "autoexp run: --seed %s: expected an unsigned 64-bit integer\n",
                     a->seed.c_str());
        throw CLI::RuntimeError(kExitBadInput);
      }
    }
    o.no_variance = a->no_variance;
    o.new_campaign = a->new_campaign;
    for (const auto& s : a->sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "autoexp run: --set %s: expected NAME=VALUE\n", s.c_str());
        throw CLI::RuntimeError(kExitBadInput);
      }
      o.overrides[s.substr(0, eq)] = s.substr(eq + 1);
    }
    try {
      validate_overrides(ex.variances, o.overrides);
    } catch (const VarianceOverrideError& e) {
      std::fprintf(stderr, "autoexp run: %s\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
    if (ex.campaign.backend != "local") {
      std::fprintf(stderr,
                   "autoexp run: backend '%s' is not available in this build; expected local\n",
                   ex.campaign.backend.c_str());
      throw CLI::RuntimeError(kExitBadInput);
    }
    o.ingest = recorder_ingest();
    o.extra_path = {own_bin_dir().string()};
    o.interactive = ::isatty(STDERR_FILENO) != 0;
    const bool tty = o.interactive;
    o.progress = [tty](const std::string& line) {
      if (tty)
        std::fprintf(stderr, "\r\033[K%s", line.c_str());
      else
        spdlog::info("{}", line);
    };
    std::atomic<bool> stop{false};
    o.stop = &stop;
    install_stop_handlers(&stop);
    RunSummary s;
    try {
      s = run_campaign(ex, o);
    } catch (const CampaignConflict& e) {
      remove_stop_handlers();
      std::fprintf(stderr, "autoexp run: %s\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
    remove_stop_handlers();
    if (tty) std::fprintf(stderr, "\n");
    if (s.already_finished) {
      std::printf(
          "campaign %lld in %s is already finished (%d episodes); nothing to do "
          "(--new-campaign runs another)\n",
          static_cast<long long>(s.campaign_id), s.archive.c_str(), s.status.episodes);
      return;
    }
    print_status(stdout, s.status);
    if (s.stopped_by_cleaners) {
      std::fprintf(stderr, "autoexp run: stopped: %s\n", s.stop_reason.c_str());
      throw CLI::RuntimeError(kExitCleanersFailed);
    }
    if (s.interrupted) {
      std::fprintf(stderr, "autoexp run: interrupted; rerun the same command to resume\n");
      throw CLI::RuntimeError(kExitInterrupted);
    }
  });
}

void add_status(CLI::App& app) {
  auto archive = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* cmd =
      app.add_subcommand("status", "Episodes of every campaign in an archive, by run status");
  cmd->add_option("--archive", *archive, "Archive file")->required();
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([archive, json] {
    if (!std::filesystem::exists(*archive)) {
      std::fprintf(stderr, "autoexp status: %s: no such archive\n", archive->c_str());
      throw CLI::RuntimeError(kExitBadInput);
    }
    Archive a(*archive, /*create=*/false);
    std::vector<CampaignStatus> all;
    for (const auto& c : a.campaigns()) all.push_back(a.status(c.id));
    if (*json) {
      std::printf("%s\n", status_json(all).dump(2).c_str());
    } else {
      if (all.empty()) std::printf("%s: no campaigns\n", archive->c_str());
      for (const auto& s : all) print_status(stdout, s);
    }
  });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_run(app);
  add_validate(app);
  add_status(app);
}

}  // namespace autoexp::experimenter
