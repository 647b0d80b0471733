#pragma once

#include "core/stop.hpp"

namespace wmr {

/// Ties Ctrl-C (SIGINT), SIGTERM and SIGHUP (the terminal closed) to `source`: the first asks
/// its tokens to stop, a second kills the process the default way at once. A signal that was
/// ignored when the program started (nohup, a shell's background job) stays ignored. `source`
/// must outlive the process's handling of signals; call once, from main().
void install_signal_handlers(StopSource& source);

}  // namespace wmr
