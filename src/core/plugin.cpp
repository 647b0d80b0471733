#include "core/plugin.hpp"

#include <dlfcn.h>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/text.hpp"

namespace wmr {

void* plugin_symbol(const std::string& library, const std::string& symbol) {
  const std::string path = (plugin_dir() / library).string();
  // dlopen counts its handles: opening a loaded library again finds it, no second copy.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw InputError("cannot load " + shown(path, 200) + ": " +
                     shown(why ? why : "unknown error", 200));
  }
  void* address = ::dlsym(handle, symbol.c_str());
  if (!address) throw InputError(shown(path, 200) + " is not a plugin of this wmr");
  return address;
}

}  // namespace wmr
