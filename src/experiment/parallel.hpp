#pragma once

#include <cstddef>
#include <functional>

namespace wmr {

/// The cores this process may run on (its CPU affinity), at least 1.
unsigned available_cores();

/// The threads parallel_for uses for `count` values and `jobs` asked (0: one per core) on a
/// machine of `cores`: never more than the values, nor than the cores.
std::size_t worker_threads(std::size_t count, unsigned jobs, unsigned cores);

/// Calls `body(i)` once for every i in [0, count), on `jobs` threads (0: one per core; never
/// more than count or the available cores), the calling thread among them. A body that throws
/// Interrupted stops its thread taking more indices; the others finish what they hold. Returns the
/// signal of that Interrupted, or 0. Any other exception is rethrown, the first by index, once
/// every thread has stopped.
int parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& body);

}  // namespace wmr
