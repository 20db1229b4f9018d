// Registration of the learners sub-commands of `autoexp`: `tree` (J48 / REPTree with Weka's
// options and output) and `mmvg` (MMVG costmaps). The work is in learners/commands.h.
#include "learners/cli.h"

#include <cstdio>
#include <exception>
#include <memory>

#include "learners/commands.h"

namespace autoexp::learners {

namespace {

constexpr int kExitBadInput = 2;

// Runs a command body, printing its output or its one-line error.
template <typename F>
void run_printing(const char* name, F&& body) {
  try {
    const std::string out = body();
    std::fwrite(out.data(), 1, out.size(), stdout);
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoexp %s: error: %s\n", name, e.what());
    throw CLI::RuntimeError(kExitBadInput);
  }
}

void add_tree(CLI::App& app) {
  auto c = std::make_shared<TreeCommand>();
  auto* cmd = app.add_subcommand(
      "tree",
      "Train a J48 (C4.5) or REPTree model like Weka 3.6 and print it; extra options "
      "(-C 0.25 -M 2 -U -B -R -N 3 … / -M 2 -V 0.001 -N 3 -S 1 -L -1 -P) are Weka's");
  cmd->allow_extras();
  cmd->add_option("--algorithm", c->algorithm, "j48 or reptree")->capture_default_str();
  cmd->add_option("--arff", c->arff, "Training data (ARFF)");
  cmd->add_option("--class", c->class_attribute,
                  "Class attribute: name, 1-based index, first, last");
  cmd->add_flag("--print", c->print, "Print the model (the default when nothing else is asked)");
  cmd->add_option("--cv", c->cv_folds, "Stratified cross-validation with this many folds");
  cmd->add_option("--seed", c->seed, "Cross-validation seed (Weka's -s)")->capture_default_str();
  cmd->add_option("--test", c->test_arff, "Evaluate on this test set (ARFF)");
  cmd->add_flag("--predictions", c->predictions, "Per-instance predictions (Weka's -p 0)");
  cmd->add_option("--save", c->save, "Write the model to this JSON file");
  cmd->add_option("--model", c->model, "Use a saved model instead of training");
  cmd->add_option("--threads", c->threads, "Threads for growing J48 (same tree for any value)")
      ->capture_default_str();
  cmd->callback([cmd, c] {
    c->weka_options = cmd->remaining();
    run_printing("tree", [&] { return run_tree_command(*c); });
  });
}

void add_mmvg(CLI::App& app) {
  auto c = std::make_shared<MmvgCommand>();
  auto* cmd = app.add_subcommand(
      "mmvg", "Fit a mixed multivariate Gaussian (thesis 5.6) on table columns; costmaps");
  cmd->add_option("--csv", c->csv, "Table with a header line");
  cmd->add_option("--jsonl", c->jsonl, "Or: one JSON array per line (give --names)");
  cmd->add_option("--names", c->names, "Column names of --jsonl")->delimiter(',');
  cmd->add_option("--columns", c->columns,
                  "Columns NAME[:linear|angle|angle-deg|nominal], comma separated")
      ->delimiter(',')
      ->required();
  cmd->add_option("--where", c->where, "Keep rows with NAME=VALUE (repeatable)");
  cmd->add_option("--kmax", c->kmax, "Largest k tried (default 10; 5 with --original-tool)");
  cmd->add_option("--seed", c->seed, "Seed")->capture_default_str();
  cmd->add_option("--weights", c->weights, "equal (thesis) or size")->capture_default_str();
  cmd->add_flag("--original-tool", c->original_tool,
                "Compatibility mode of the thesis's tool (raw degrees, quirky silhouette)");
  cmd->add_option("--save", c->save, "Write the model to this JSON file");
  cmd->add_option("--costmap", c->costmap, "Write a PGM costmap over the first two columns");
  cmd->add_option("--grid", c->grid, "Costmap grid xmin,xmax,ymin,ymax,resolution");
  cmd->add_option("--fixed", c->fixed, "NAME=VALUE for the other columns of the costmap")
      ->delimiter(',');
  cmd->add_flag("--unnormalised", c->unnormalised, "Costmap of the thesis's unnormalised form");
  cmd->add_option("--samples", c->samples, "Print this many seeded samples");
  cmd->callback([c] { run_printing("mmvg", [&] { return run_mmvg_command(*c); }); });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_tree(app);
  add_mmvg(app);
}

}  // namespace autoexp::learners
