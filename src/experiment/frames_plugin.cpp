#include "experiment/frames_plugin.hpp"

#include <exception>
#include <string>

#include "core/error.hpp"
#include "core/plugin.hpp"
#include "wmr_features.hpp"

namespace wmr {

namespace {

using RenderEntry = void (*)(const FrameJob*, std::exception_ptr*);

RenderEntry load_entry() {
  static const RenderEntry entry = [] {
    try {
      return reinterpret_cast<RenderEntry>(
          plugin_symbol("libwmr_frames.so", "wmr_render_frames_v3"));
    } catch (const InputError& e) {
      throw InputError(std::string("frames: ") + e.what());
    }
  }();
  return entry;
}

}  // namespace

void require_frames() {
#if WMR_WITH_FRAMES
  load_entry();
#else
  (void)load_entry;
  throw InputError(
      "frames are not built into this wmr (it was configured with "
      "WMR_WITH_FRAMES=OFF)");
#endif
}

void render_frames_with_plugin(const FrameJob& job) {
  require_frames();
  std::exception_ptr failure;
  load_entry()(&job, &failure);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace wmr
