#include "apps/signals.hpp"

#include <csignal>

namespace wmr {

namespace {

// A signal handler reaches its state only through a global; this is the program's one, set
// once by main() before any signal is handled.
StopSource* signal_target = nullptr;

extern "C" void on_signal(int signal) {
  if (!signal_target->request(signal)) {
    // The second signal: the user insists, so die the default way at once.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

void install_signal_handlers(StopSource& source) {
  signal_target = &source;
  // A closed terminal (SIGHUP) ends the work as SIGTERM does: its default, an exit on the
  // spot, would leave the staging folder behind.
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    sigaction(signal, nullptr, &previous);
    if (previous.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(signal, &action, nullptr);
  }
}

}  // namespace wmr
