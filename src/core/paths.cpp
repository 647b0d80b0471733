#include "core/paths.hpp"

#include <system_error>

namespace wmr {

std::filesystem::path install_root() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || program.empty()) return {};
  return program.parent_path().parent_path();
}

std::filesystem::path data_dir() {
  const std::filesystem::path root = install_root();
  return root.empty() ? root : root / "share" / "wmr";
}

std::filesystem::path plugin_dir() {
  const std::filesystem::path root = install_root();
  return root.empty() ? root : root / "lib" / "wmr";
}

}  // namespace wmr
