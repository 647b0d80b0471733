#pragma once

#include <stdexcept>

namespace wmr {

// Ctrl-C (SIGINT) and SIGTERM do not kill a run mid-write: the handler only raises a flag,
// and long loops (the simulation's steps, a sweep's runs, a render's frames) check it at
// their next safe point and throw Interrupted. Unwinding then removes every unfinished
// staged output. A second signal kills at once.

/// Thrown where work stops because a signal asked it to.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT and SIGTERM handlers (the wmr binary does, at start).
void install_interrupt_handlers();

/// Whether a signal has asked the work to stop.
bool interrupt_requested();

/// Throws Interrupted if a signal has asked the work to stop.
void throw_if_interrupted();

/// Raises the flag as the handler would, for tests; clear_interrupt() lowers it.
void request_interrupt(int signal);
void clear_interrupt();

}  // namespace wmr
