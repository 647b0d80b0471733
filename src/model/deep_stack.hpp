#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <system_error>

namespace wmr {

/// run_with_stack could not reserve the stack or start the thread.
class StackUnavailable : public std::system_error {
 public:
  using std::system_error::system_error;
};

/// The stack left below the caller's frame on this thread [bytes], from the bounds the system
/// gives the thread's stack (for a main thread, its resource limit); nullopt if it cannot say.
std::optional<std::size_t> stack_room();

/// Runs `work` where `stack_bytes` of stack are sure to be there, and rethrows whatever it
/// threw. For recursive code whose depth its input decides: std::thread cannot choose its
/// stack, and the caller's (8 MiB on a main thread, often less on others) is the system's
/// choice, not the input's.
///
/// When `stack_bytes` is at most 64 MiB and stack_room() holds it and 256 KiB more, `work` runs
/// on the calling thread: a thread of its own was measured at about 200 us a call against 33
/// us for reading the main thread's stack bounds. Otherwise it runs on a thread of its own,
/// waited for, whose stack is reserved without being committed (MAP_NORESERVE), so a large one
/// costs address space, and memory only for the pages `work` touches; a guard page below it
/// turns an overflow into a fault rather than a write into other memory. Throws
/// StackUnavailable if that stack or thread cannot be had.
void run_with_stack(std::size_t stack_bytes, const std::function<void()>& work);

}  // namespace wmr
