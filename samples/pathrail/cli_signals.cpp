#include "cli_signals.hpp"

#include <csignal>

#include "pathrail/import.hpp"

namespace pathrail::cli {

namespace {

// Async-signal-safe only: unlink the temporaries, then die of the same signal. SA_RESETHAND has
// restored the default action and the signal stays blocked until the handler returns, so the
// raise() takes effect then.
extern "C" void remove_temporaries_and_die(int sig) {
  (void)remove_pending_temporaries();
  (void)std::raise(sig);
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_die;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction old {};
    // A signal the caller ignores (nohup, a background job's SIGINT) stays ignored.
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace pathrail::cli
