#include <iostream>

#include "apps/cli.hpp"
#include "apps/signals.hpp"

int main(int argc, char** argv) {
  wmr::StopSource stop;
  wmr::install_signal_handlers(stop);
  return wmr::run_cli(argc, argv, std::cout, std::cerr, stop.token());
}
