// The frames plugin's entry point. The renderer (OSMesa and its LLVM, tens of megabytes) is
// built into libwmr_frames.so, which wmr loads only when frames are asked for; see
// experiment/frames_plugin.hpp. Failures come back as an exception_ptr rather than unwinding across
// the library's boundary.
#include <exception>

#include "render/frames.hpp"

extern "C" __attribute__((visibility("default"))) void wmr_render_frames_v3(
    const wmr::FrameJob* job, std::exception_ptr* failure) {
  try {
    wmr::render_frames(*job);
  } catch (...) {
    *failure = std::current_exception();
  }
}
