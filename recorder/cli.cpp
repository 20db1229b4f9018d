// Registration of the recorder sub-commands of `autoexp`.
#include "recorder/cli.h"

namespace autoexp::recorder {

void add_commands(CLI::App& /*app*/) {}

}  // namespace autoexp::recorder
