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

  bool stop_requested() const { return flag_ && flag_->load(std::memory_order_relaxed) != 0; }
  /// The signal that asked to stop (SIGINT, SIGTERM), or 0.
  int signal() const { return flag_ ? flag_->load(std::memory_order_relaxed) : 0; }
  /// Throws Interrupted if a stop was requested.
  void throw_if_stopped() const {
    if (stop_requested()) throw Interrupted(signal());
  }

 private:
  friend class StopSource;
  explicit StopToken(const std::atomic<int>* flag) : flag_(flag) {}
  const std::atomic<int>* flag_ = nullptr;
};

/// The side that asks work to stop. request() is async-signal-safe.
class StopSource {
 public:
  StopSource() = default;
  StopSource(const StopSource&) = delete;
  StopSource& operator=(const StopSource&) = delete;

  StopToken token() const { return StopToken(&flag_); }
  /// Asks every token of this source to stop, naming `signal`; returns false if a stop had
  /// been asked for already.
  bool request(int signal) {
    int none = 0;
    return flag_.compare_exchange_strong(none, signal);
  }
  void clear() { flag_.store(0); }

 private:
  std::atomic<int> flag_{0};
  static_assert(std::atomic<int>::is_always_lock_free);
};

}  // namespace wmr
