#pragma once

#include <cxxabi.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <exception>
#include <optional>
#include <type_traits>

namespace wmr {

/// Ctrl-C for a run on any Python thread. Python runs its signal handlers in the main thread
/// only, so a run on another thread would never hear of a Ctrl-C: its KeyboardInterrupt would
/// reach the main thread alone, which then waits for (or abandons) the run. So the module puts a
/// C handler for SIGINT in front of Python's, which counts each SIGINT and passes it on; a run
/// notes the count when it starts and stops when it changes.
///
/// Made with the GIL held, at the start of a run, on the thread that runs it.
class InterruptWatch {
 public:
  /// Watches for a Ctrl-C from now on, or from `since` (an interrupt_mark(): a sweep's runs
  /// all count from the sweep's start, so that one started after a Ctrl-C stops at once).
  explicit InterruptWatch(std::optional<std::uint64_t> since = std::nullopt);

  /// Whether a Ctrl-C has come since the watch was made. Needs no GIL (a worker's watcher
  /// polls it). On the main thread Python's own handler decides instead: see raise_if_any.
  bool seen() const;

  /// With the GIL held: true, with the Python exception set, when the run must stop for a
  /// Ctrl-C. On the main thread that is Python's handler having raised (PyErr_CheckSignals,
  /// so that a handler of the user's is honoured); on another, a SIGINT counted since the
  /// start while SIGINT raises KeyboardInterrupt (Python's default handler). At exit
  /// (stop_for_exit) it is SystemExit, on any thread.
  bool raise_if_any();

 private:
  std::uint64_t start_ = 0;
  bool main_thread_ = false;
  bool raises_ = false;  // SIGINT is handled by signal.default_int_handler
};

/// A native call of the module in progress (a run, a comparison, a sweep's validation), counted
/// for the wait at exit: made and destroyed with the GIL held.
class ActiveCall {
 public:
  ActiveCall();
  ~ActiveCall();
  ActiveCall(const ActiveCall&) = delete;
  ActiveCall& operator=(const ActiveCall&) = delete;
};

/// At exit (atexit, which runs after the interpreter has joined its non-daemon threads and
/// while daemon threads still run): asks every call in progress to stop (InterruptWatch raises
/// SystemExit in it, which ends a thread quietly) and waits, with the GIL released, at most
/// `limit_s` for them to end. A thread still in a run when the interpreter then shuts down is
/// ended by a forced unwind, which frames of Python objects may not survive.
void stop_for_exit(double limit_s);

/// How many SIGINTs the module has counted so far, its handler put in place first. With the
/// GIL held.
std::uint64_t interrupt_mark();

/// A Python error raised inside a run (a Python controller's exception, or its Ctrl-C), carried
/// out of the run with no Python object in it: the error waits in the thread's own error
/// indicator (pybind11's error_already_set::restore), so that unwinding the run needs no GIL,
/// which a thread cannot have once the interpreter shuts down. without_gil() raises it again
/// when the GIL is back.
class PythonErrorPending : public std::exception {
 public:
  const char* what() const noexcept override { return "a Python error is pending"; }
};

/// Calls `work()` with the GIL released and returns what it returns, with the GIL held again.
/// pybind11's gil_scoped_release takes the GIL back in a destructor, which cannot throw; but a
/// thread that asks for the GIL while the interpreter shuts down is ended by pthread_exit, a
/// forced unwind, and one through a non-throwing destructor aborts the process ("terminate
/// called without an active exception"). Here the GIL is taken back outside any destructor, and
/// a forced unwind out of `work` (a Python controller asking for the GIL) leaves it released.
/// A PythonErrorPending out of `work` becomes the Python error it stands for.
template <class Work>
auto without_gil(Work&& work) -> decltype(work()) {
  PyThreadState* state = PyEval_SaveThread();
  bool held = false;
  try {
    if constexpr (std::is_void_v<decltype(work())>) {
      work();
      PyEval_RestoreThread(state);
      held = true;
    } else {
      auto result = work();
      PyEval_RestoreThread(state);
      held = true;
      return result;
    }
  } catch (abi::__forced_unwind&) {
    throw;  // the thread is ending: it must not take the GIL again
  } catch (const PythonErrorPending&) {
    if (!held) PyEval_RestoreThread(state);
    throw pybind11::error_already_set();
  } catch (...) {
    if (!held) PyEval_RestoreThread(state);
    throw;
  }
}

}  // namespace wmr
