#include "core/paths.hpp"

#include <system_error>

namespace wmr {

namespace {

std::filesystem::path& chosen_root() {
  static std::filesystem::path root;
  return root;
}

}  // namespace

void set_install_root(const std::filesystem::path& root) { chosen_root() = root; }

std::filesystem::path install_root() {
  if (!chosen_root().empty()) return chosen_root();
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
