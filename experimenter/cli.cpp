// The supervisor's sub-commands of `autoexp`.
#include "experimenter/cli.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "experimenter/experiment_parser.h"

namespace autoexp::experimenter {

namespace {

constexpr int kExitBadInput = 2;

void add_validate(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("validate", "Check an experiment description and list every problem");
  cmd->add_option("file", *file, "Experiment description (YAML)")->required();
  cmd->callback([file] {
    try {
      const Experiment ex = load_experiment(*file);
      std::printf("%s: valid: %zu workers, %zu cleaners, %zu task variances\n", file->c_str(),
                  ex.workers.size(), ex.cleaners.size(), ex.variances.size());
    } catch (const ExperimentError& e) {
      for (const auto& p : e.problems()) std::fprintf(stderr, "%s\n", p.c_str());
      throw CLI::RuntimeError(kExitBadInput);
    }
  });
}

}  // namespace

void add_commands(CLI::App& app) { add_validate(app); }

}  // namespace autoexp::experimenter
