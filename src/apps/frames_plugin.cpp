#include "apps/frames_plugin.hpp"

#include <dlfcn.h>

#include <exception>
#include <string>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/text.hpp"
#include "wmr_features.hpp"

namespace wmr {

namespace {

using RenderEntry = void (*)(const FrameJob*, std::exception_ptr*);

// Loads the plugin once; the library stays loaded for the life of the process.
RenderEntry load_entry() {
  static const RenderEntry entry = []() -> RenderEntry {
    const std::string path = (plugin_dir() / "libwmr_frames.so").string();
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) {
      const char* why = ::dlerror();
      throw InputError("frames: cannot load the renderer " + shown(path, 200) + ": " +
                       shown(why ? why : "unknown error", 200));
    }
    auto* symbol = reinterpret_cast<RenderEntry>(::dlsym(library, "wmr_render_frames_v1"));
    if (!symbol) throw InputError("frames: " + shown(path, 200) + " is not wmr's renderer");
    return symbol;
  }();
  return entry;
}

}  // namespace

void require_frames() {
#if WMR_WITH_FRAMES
  load_entry();
#else
  (void)load_entry;
  throw InputError("frames are not built into this wmr (it was configured with "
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
