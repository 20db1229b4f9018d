// Registration of the learners sub-commands of `autoexp`.
#include "learners/cli.h"

namespace autoexp::learners {

void add_commands(CLI::App& /*app*/) {}

}  // namespace autoexp::learners
