#pragma once

#include <cstddef>
#include <functional>
#include <system_error>

namespace wmr {

/// run_with_stack could not reserve the stack or start the thread.
class StackUnavailable : public std::system_error {
 public:
  using std::system_error::system_error;
};

/// Runs `work` on a thread of its own whose stack holds `stack_bytes`, waits for it, and
/// rethrows here whatever `work` threw. For recursive code whose depth its input decides:
/// std::thread cannot choose its stack, and the caller's (8 MiB on a main thread, often less on
/// others) is the system's choice, not the input's.
///
/// The stack is reserved without being committed (MAP_NORESERVE), so a large one costs
/// address space, and memory only for the pages `work` touches; a guard page below it turns an
/// overflow into a fault rather than a write into other memory. Throws StackUnavailable if the
/// stack or the thread cannot be had.
void run_with_stack(std::size_t stack_bytes, const std::function<void()>& work);

}  // namespace wmr
