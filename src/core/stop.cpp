#include "core/stop.hpp"

#include <csignal>
#include <string>

namespace wmr {

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") +
                         (signal == SIGINT ? "SIGINT (Ctrl-C)" : "SIGTERM")),
      signal_(signal) {}

}  // namespace wmr
