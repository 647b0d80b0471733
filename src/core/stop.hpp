#pragma once

#include <atomic>
#include <stdexcept>

namespace wmr {

// Long work (the simulation's steps, the physics sub-steps, metrics, CSV writing, a sweep's
// runs, a render's frames) checks a stop token at its next safe point and throws Interrupted;
// unwinding then removes every unfinished staged output. The token is passed in, not read from
// a global: the command line ties one StopSource to Ctrl-C and SIGTERM (apps/signals.hpp).

/// Thrown where work stops because a stop was requested.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// The side of a stop request that work reads. A default token never asks to stop.
class StopToken {
 public:
  StopToken() = default;

  bool stop_requested() const { return signal() != 0; }
  /// The signal that asked to stop (SIGINT, SIGTERM), or 0.
  int signal() const {
    const int own = flag_ ? flag_->load(std::memory_order_relaxed) : 0;
    return own != 0 || !parent_ ? own : parent_->signal();
  }
  /// Throws Interrupted if a stop was requested.
  void throw_if_stopped() const {
    if (stop_requested()) throw Interrupted(signal());
  }

 private:
  friend class StopSource;
  StopToken(const std::atomic<int>* flag, const StopToken* parent) : flag_(flag), parent_(parent) {}
  const std::atomic<int>* flag_ = nullptr;
  const StopToken* parent_ = nullptr;  // a linked source's parent, held by the source
};

/// The side that asks work to stop. request() is async-signal-safe.
class StopSource {
 public:
  StopSource() = default;
  /// A source whose tokens also ask to stop when `parent` does: a part of some work that may be
  /// stopped on its own (a render's video writer, when the render fails), and with the rest.
  explicit StopSource(const StopToken& parent) : parent_(parent) {}
  StopSource(const StopSource&) = delete;
  StopSource& operator=(const StopSource&) = delete;

  StopToken token() const { return {&flag_, &parent_}; }
  /// Asks every token of this source to stop, naming `signal`; returns false if a stop had
  /// been asked for already.
  bool request(int signal) {
    int none = 0;
    return flag_.compare_exchange_strong(none, signal);
  }
  void clear() { flag_.store(0); }

 private:
  std::atomic<int> flag_{0};
  StopToken parent_;  // never asks to stop for a source without one
  static_assert(std::atomic<int>::is_always_lock_free);
};

}  // namespace wmr
