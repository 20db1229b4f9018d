// SIGINT/SIGTERM handling of the supervisor: the first signal asks for a clean stop (tear
// down, cleaners, exit 130); a second SIGINT kills every live worker group at once.
#pragma once

#include <atomic>

namespace autoexp::experimenter {

/// Installs the handlers; `stop` is set by the first SIGINT or SIGTERM.
void install_stop_handlers(std::atomic<bool>* stop);
/// Restores the default dispositions.
void remove_stop_handlers();
/// Registers a live worker process group (for the second-SIGINT kill).
void register_process_group(int pgid);
void unregister_process_group(int pgid);

}  // namespace autoexp::experimenter
