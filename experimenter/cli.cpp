// The supervisor's sub-commands of `autoexp`: run, validate, status.
#include "experimenter/cli.h"

#include <unistd.h>

#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "experimenter/ask.h"
#include "experimenter/campaign.h"
#include "experimenter/campaign_export.h"
#include "experimenter/experiment_parser.h"
#include "experimenter/ingest_glue.h"
#include "experimenter/internal/campaign_context.h"
#include "experimenter/learning_curve.h"
#include "experimenter/progress.h"
#include "experimenter/replay.h"
#include "experimenter/report.h"
#include "experimenter/signals.h"
#include "experimenter/slurm_task.h"
#include "experimenter/status_report.h"
#include "experimenter/variance.h"

namespace autoexp::experimenter {

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitCleanersFailed = 3;
constexpr int kExitInterrupted = 130;

std::filesystem::path own_executable() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe;
}

std::filesystem::path own_bin_dir() { return own_executable().parent_path(); }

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
  std::string backend, partition;
  int array_parallelism = -1, episodes_per_task = 0;
  std::vector<std::string> sbatch_args;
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
  cmd->add_option("--backend", a->backend, "Where episodes run: local (default) or slurm")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--partition", a->partition, "Slurm partition");
  cmd->add_option("--array-parallelism", a->array_parallelism,
                  "Slurm: array tasks at once (0 = no limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--episodes-per-task", a->episodes_per_task, "Slurm: episodes per array task")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sbatch-arg", a->sbatch_args, "Slurm: extra sbatch argument (repeatable)")
      ->allow_extra_args(false);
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
    if (!a->backend.empty()) o.backend = a->backend;
    if (!a->partition.empty()) o.partition = a->partition;
    if (a->array_parallelism >= 0) o.array_parallelism = a->array_parallelism;
    if (a->episodes_per_task > 0) o.episodes_per_task = a->episodes_per_task;
    o.sbatch_args = a->sbatch_args;
    o.autoexp_program = own_executable();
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

void add_slurm_task(CLI::App& app) {
  auto manifest = std::make_shared<std::string>();
  auto task = std::make_shared<int>(-1);
  auto* cmd =
      app.add_subcommand("slurm-task", "Run one Slurm array task's episodes (used by job scripts)");
  cmd->group("Internal");
  cmd->add_option("--manifest", *manifest, "Submission manifest (JSON)")->required();
  cmd->add_option("--task", *task, "Array task index ($SLURM_ARRAY_TASK_ID)")->required();
  cmd->callback([manifest, task] {
    const SlurmManifest m = read_manifest(*manifest);
    std::atomic<bool> stop{false};
    install_stop_handlers(&stop);
    const int code = run_slurm_task(m, *task, &stop);
    remove_stop_handlers();
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

void add_cancel(CLI::App& app) {
  auto archive = std::make_shared<std::string>();
  auto campaign = std::make_shared<std::int64_t>(0);
  auto* cmd =
      app.add_subcommand("cancel", "Cancel a Slurm campaign's jobs (scancel); resume with run");
  cmd->add_option("--archive", *archive, "Archive file")->required();
  cmd->add_option("--campaign", *campaign, "Campaign id (default: the latest)");
  cmd->callback([archive, campaign] {
    if (!std::filesystem::exists(*archive)) {
      std::fprintf(stderr, "autoexp cancel: %s: no such archive\n", archive->c_str());
      throw CLI::RuntimeError(kExitBadInput);
    }
    Archive a(*archive, /*create=*/false);
    const auto all = a.campaigns();
    if (all.empty()) {
      std::fprintf(stderr, "autoexp cancel: %s: no campaigns\n", archive->c_str());
      throw CLI::RuntimeError(kExitBadInput);
    }
    const std::int64_t id = *campaign > 0 ? *campaign : all.back().id;
    if (!a.campaign(id)) {
      std::fprintf(stderr, "autoexp cancel: %s: no campaign %lld\n", archive->c_str(),
                   static_cast<long long>(id));
      throw CLI::RuntimeError(kExitBadInput);
    }
    internal::cancel_slurm_jobs(a, id, *archive);
    std::printf("campaign %lld: Slurm jobs cancelled; `autoexp run` resumes it\n",
                static_cast<long long>(id));
  });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_run(app);
  add_validate(app);
  add_status(app);
  add_cancel(app);
  add_slurm_task(app);
  add_report_command(app);
  add_replay_command(app);
  add_ask_command(app);
  add_campaign_export_command(app);
  add_learning_curve_command(app);
}

}  // namespace autoexp::experimenter
