// tablesetter: the table-setting episode worker (thesis 7.1) and its helper commands.
#include <CLI/CLI.hpp>

#include "scenario/tablesetter/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"tablesetter: table-setting tasks, problems and scenes of the autoexp kitchen"};
  app.require_subcommand(1);
  autoexp::scenario::tablesetter::add_commands(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
