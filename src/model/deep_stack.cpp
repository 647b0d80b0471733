#include "model/deep_stack.hpp"

#include <pthread.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <exception>
#include <string>

namespace wmr {

namespace {

// Room for glibc's thread descriptor and static TLS, which it places at the top of a stack
// that it is given, besides any work.
constexpr std::size_t kMinStack = std::size_t{256} << 10;

// Stack the calling thread must keep beyond what `work` needs before `work` may run on it:
// signal handlers, lazy symbol binding (which saves the vector registers) and the frames
// between run_with_stack and `work` all take some of it.
constexpr std::size_t kCallerMargin = std::size_t{256} << 10;

// The most that work may use of the calling thread's stack. A main thread's stack keeps the
// pages it once touched, where a stack of its own is unmapped after the work; and under
// `ulimit -s unlimited` its room is the address space's, with nothing to say no up front.
constexpr std::size_t kMaxOnCallersStack = std::size_t{64} << 20;

struct Job {
  const std::function<void()>* work = nullptr;
  std::exception_ptr thrown;
};

void* run_job(void* job_pointer) {
  Job& job = *static_cast<Job*>(job_pointer);
  try {
    (*job.work)();
  } catch (...) {
    job.thrown = std::current_exception();
  }
  return nullptr;
}

// A stack and its guard page below it, unmapped when it goes.
class StackMapping {
 public:
  explicit StackMapping(std::size_t stack_bytes) {
    const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    stack_ = (std::max(stack_bytes, kMinStack) + page - 1) / page * page;
    guard_ = page;
    base_ = ::mmap(nullptr, guard_ + stack_, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK, -1, 0);
    if (base_ == MAP_FAILED) {
      throw StackUnavailable(errno, std::generic_category(),
                             "cannot reserve a stack of " + std::to_string(stack_) + " bytes");
    }
    if (::mprotect(base_, guard_, PROT_NONE) != 0) {
      const int error = errno;
      ::munmap(base_, guard_ + stack_);
      throw StackUnavailable(error, std::generic_category(), "cannot guard a stack");
    }
  }
  ~StackMapping() { ::munmap(base_, guard_ + stack_); }
  StackMapping(const StackMapping&) = delete;
  StackMapping& operator=(const StackMapping&) = delete;

  void* stack() const { return static_cast<char*>(base_) + guard_; }
  std::size_t size() const { return stack_; }

 private:
  void* base_ = nullptr;
  std::size_t guard_ = 0;
  std::size_t stack_ = 0;
};

}  // namespace

std::optional<std::size_t> stack_room() {
  pthread_attr_t attributes;
  if (::pthread_getattr_np(::pthread_self(), &attributes) != 0) return std::nullopt;
  void* lowest = nullptr;
  std::size_t size = 0;
  const int error = ::pthread_attr_getstack(&attributes, &lowest, &size);
  ::pthread_attr_destroy(&attributes);
  if (error != 0) return std::nullopt;
  // The stack grows down, from lowest + size to lowest.
  const auto bottom = reinterpret_cast<std::uintptr_t>(lowest);
  const auto here = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
  if (here <= bottom || here - bottom > size) return std::nullopt;
  return here - bottom;
}

namespace {

bool fits_on_this_thread(std::size_t stack_bytes) {
  if (stack_bytes > kMaxOnCallersStack) return false;
  const auto room = stack_room();
  return room && stack_bytes <= *room && *room - stack_bytes >= kCallerMargin;
}

}  // namespace

void run_with_stack(std::size_t stack_bytes, const std::function<void()>& work) {
  if (fits_on_this_thread(stack_bytes)) {
    work();
    return;
  }
  const StackMapping mapping(stack_bytes);
  pthread_attr_t attributes;
  ::pthread_attr_init(&attributes);
  int error = ::pthread_attr_setstack(&attributes, mapping.stack(), mapping.size());
  Job job;
  job.work = &work;
  pthread_t thread;
  if (error == 0) error = ::pthread_create(&thread, &attributes, run_job, &job);
  ::pthread_attr_destroy(&attributes);
  if (error != 0) throw StackUnavailable(error, std::generic_category(), "cannot start a thread");
  ::pthread_join(thread, nullptr);
  if (job.thrown) std::rethrow_exception(job.thrown);
}

}  // namespace wmr
