#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <string>

namespace wmr {

namespace {

// Lock-free, so the handler may touch it (async-signal-safe).
std::atomic<int> requested_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int signal) {
  int none = 0;
  if (!requested_signal.compare_exchange_strong(none, signal)) {
    // The second signal: the user insists, so die the default way at once.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") +
                         (signal == SIGINT ? "SIGINT (Ctrl-C)" : "SIGTERM")),
      signal_(signal) {}

void install_interrupt_handlers() {
  for (const int signal : {SIGINT, SIGTERM}) {
    // A signal the parent ignores (nohup, a shell's background job) stays ignored.
    struct sigaction previous {};
    sigaction(signal, nullptr, &previous);
    if (previous.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(signal, &action, nullptr);
  }
}

bool interrupt_requested() { return requested_signal.load(std::memory_order_relaxed) != 0; }

void throw_if_interrupted() {
  const int signal = requested_signal.load(std::memory_order_relaxed);
  if (signal != 0) throw Interrupted(signal);
}

void request_interrupt(int signal) { requested_signal.store(signal); }

void clear_interrupt() { requested_signal.store(0); }

}  // namespace wmr
