#include "python/interrupts.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

namespace py = pybind11;

namespace wmr {

namespace {

// Signal handlers reach their state only through globals. The count and the guard are
// lock-free, so the handler may touch them; the handler passed on to is written before ours is
// installed, by one thread at a time (the GIL's holder), and only read by the handler.
std::atomic<std::uint64_t> interrupts_seen{0};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
std::atomic<bool> passing_on{false};
struct sigaction wrapped {};  // what ours passes SIGINT on to: Python's own C handler
bool wrapped_known = false;   // set once, the first time ours goes in front

bool same_handler(const struct sigaction& a, const struct sigaction& b) {
  const bool info = (a.sa_flags & SA_SIGINFO) != 0;
  if (info != ((b.sa_flags & SA_SIGINFO) != 0)) return false;
  return info ? a.sa_sigaction == b.sa_sigaction : a.sa_handler == b.sa_handler;
}

extern "C" void count_and_pass_on(int signal, siginfo_t* info, void* context) {
  interrupts_seen.fetch_add(1, std::memory_order_relaxed);
  // A handler of another library's that went in front of ours and passes SIGINT back to us
  // would otherwise make the two call each other without end.
  if (passing_on.exchange(true)) return;
  if ((wrapped.sa_flags & SA_SIGINFO) != 0) {
    wrapped.sa_sigaction(signal, info, context);
  } else if (wrapped.sa_handler != SIG_DFL && wrapped.sa_handler != SIG_IGN) {
    wrapped.sa_handler(signal);
  }
  passing_on.store(false);
}

// Puts count_and_pass_on in front of Python's own C handler for SIGINT: the first time, and
// again whenever Python has put its handler back (a signal.signal() of the user's). Any other
// handler in front (a debugger's, a library's) is left alone, and so is an ignored or default
// SIGINT: nothing would raise KeyboardInterrupt then.
void chain_handler() {
  struct sigaction current {};
  if (sigaction(SIGINT, nullptr, &current) != 0) return;
  if ((current.sa_flags & SA_SIGINFO) != 0 && current.sa_sigaction == count_and_pass_on) return;
  if ((current.sa_flags & SA_SIGINFO) == 0 &&
      (current.sa_handler == SIG_DFL || current.sa_handler == SIG_IGN)) {
    return;
  }
  if (wrapped_known && !same_handler(current, wrapped)) return;
  wrapped = current;
  wrapped_known = true;
  struct sigaction ours = current;
  ours.sa_sigaction = count_and_pass_on;
  ours.sa_flags = current.sa_flags | SA_SIGINFO;
  sigaction(SIGINT, &ours, nullptr);
}

std::atomic<int> active_calls{0};
std::atomic<bool> exiting{false};

}  // namespace

ActiveCall::ActiveCall() { active_calls.fetch_add(1); }
ActiveCall::~ActiveCall() { active_calls.fetch_sub(1); }

void stop_for_exit(double limit_s) {
  exiting.store(true);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  without_gil([&] {
    while (active_calls.load() > 0 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

std::uint64_t interrupt_mark() {
  chain_handler();
  return interrupts_seen.load(std::memory_order_relaxed);
}

InterruptWatch::InterruptWatch(std::optional<std::uint64_t> since) {
  start_ = interrupt_mark();
  if (since) start_ = *since;
  const py::module_ threading = py::module_::import("threading");
  main_thread_ = threading.attr("current_thread")().is(threading.attr("main_thread")());
  const py::module_ signal = py::module_::import("signal");
  raises_ = signal.attr("getsignal")(SIGINT).is(signal.attr("default_int_handler"));
}

bool InterruptWatch::seen() const {
  return interrupts_seen.load(std::memory_order_relaxed) != start_;
}

bool InterruptWatch::raise_if_any() {
  if (exiting.load()) {
    PyErr_SetString(PyExc_SystemExit, "wmr: the run stopped because the interpreter exits");
    return true;
  }
  if (main_thread_) return PyErr_CheckSignals() != 0;
  if (!raises_ || !seen()) return false;
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  return true;
}

}  // namespace wmr
