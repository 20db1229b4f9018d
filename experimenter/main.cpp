// `autoexp`: the command-line front of autoexp. Each module registers its own
// sub-commands; this file only wires them together and maps errors to exit codes.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "autoexp/build_info.h"
#include "experimenter/cli.h"
#include "learners/cli.h"
#include "recorder/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"autoexp: long-term robot experimentation and learning from experience"};
  app.set_version_flag("--version", std::string("autoexp ") + autoexp::kVersion);
  app.require_subcommand(1);
  autoexp::experimenter::add_commands(app);
  autoexp::recorder::add_commands(app);
  autoexp::learners::add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoexp: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
