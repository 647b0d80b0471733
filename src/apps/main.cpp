#include <iostream>

#include "apps/cli.hpp"
#include "core/interrupt.hpp"

int main(int argc, char** argv) {
  wmr::install_interrupt_handlers();
  return wmr::run_cli(argc, argv, std::cout, std::cerr);
}
