// Async-signal-safe stop handling: the handler touches only atomics, kill() and _exit().
#include "experimenter/signals.h"

#include <signal.h>
#include <unistd.h>

namespace autoexp::experimenter {

namespace {

constexpr int kMaxGroups = 4096;
std::atomic<int> g_groups[kMaxGroups];
std::atomic<bool>* g_stop = nullptr;
std::atomic<int> g_signals{0};

void on_signal(int signal_number) {
  const int count = g_signals.fetch_add(1) + 1;
  if (g_stop) g_stop->store(true);
  if (count >= 2 && signal_number == SIGINT) {
    for (auto& g : g_groups) {
      const int pgid = g.load();
      if (pgid > 0) ::kill(-pgid, SIGKILL);
    }
    static const char message[] = "\nautoexp: second interrupt: workers killed\n";
    [[maybe_unused]] auto n = ::write(2, message, sizeof message - 1);
    ::_exit(130);
  }
}

}  // namespace

void install_stop_handlers(std::atomic<bool>* stop) {
  g_stop = stop;
  g_signals = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

void remove_stop_handlers() {
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  g_stop = nullptr;
}

void register_process_group(int pgid) {
  for (auto& g : g_groups) {
    int expected = 0;
    if (g.compare_exchange_strong(expected, pgid)) return;
  }
}

void unregister_process_group(int pgid) {
  for (auto& g : g_groups) {
    int expected = pgid;
    if (g.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace autoexp::experimenter
