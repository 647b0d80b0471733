#include "experiment/parallel.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

unsigned available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) {
    return std::max(1, CPU_COUNT(&set));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

std::size_t worker_threads(std::size_t count, unsigned jobs, unsigned cores) {
  // The work is compute-bound: more threads than cores only cost memory (a sweep once asked
  // for 10,000 of them), and more than the values sit idle.
  return std::min<std::size_t>({count, jobs ? jobs : cores, cores});
}

int parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& body) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::atomic<int> signal{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (const Interrupted& e) {
        signal = e.signal();
        return;
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads = worker_threads(count, jobs, available_cores());
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return signal;
}

}  // namespace wmr
