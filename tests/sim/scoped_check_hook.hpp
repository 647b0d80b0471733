#pragma once

#include "sim/metrics.hpp"

namespace wmr::test {

// Sets the cross-track check hook for one scope, so that a failed assertion or an exception
// cannot leave it pointing at a stop source that is gone.
struct ScopedCheckHook {
  explicit ScopedCheckHook(CrossTrackCheckHook hook) { set_cross_track_check_hook(hook); }
  ~ScopedCheckHook() { set_cross_track_check_hook(nullptr); }
  ScopedCheckHook(const ScopedCheckHook&) = delete;
  ScopedCheckHook& operator=(const ScopedCheckHook&) = delete;
};

}  // namespace wmr::test
