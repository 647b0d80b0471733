#pragma once

#include <sys/mount.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "wmr_features.hpp"

// Tests of an optional part skip, saying so, in a build without it.
#define WMR_NEEDS_BULLET() \
  if (!WMR_WITH_BULLET) GTEST_SKIP() << "the Bullet plant is not built in (WMR_WITH_BULLET=OFF)"
#define WMR_NEEDS_MUJOCO() \
  if (!WMR_WITH_MUJOCO) GTEST_SKIP() << "the MuJoCo plant is not built in (WMR_WITH_MUJOCO=OFF)"
#define WMR_NEEDS_FRAMES() \
  if (!WMR_WITH_FRAMES) GTEST_SKIP() << "frames are not built in (WMR_WITH_FRAMES=OFF)"

namespace wmr::test {

/// The wheel geometry of the shipped robot (models/diff_drive.urdf), which most tests drive.
inline constexpr DiffDriveGeometry kShippedGeometry{0.1, 0.3};  // r [m], b [m]

/// The repository root, for shipped scenarios.
inline std::filesystem::path source_dir() { return WMR_SOURCE_DIR; }

/// A fresh, empty directory removed when the test ends.
class TempDir {
 public:
  TempDir() {
    static std::mt19937_64 names(std::random_device{}());
    path_ = std::filesystem::temp_directory_path() / ("wmr_test_" + std::to_string(names()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A file system mounted at `target` for the test's life (mount(2), which needs root):
/// mounted() says whether it is, error() why not. Unmounted, lazily, when it goes.
class ScopedMount {
 public:
  ScopedMount(const char* source, const std::filesystem::path& target, const char* type,
              unsigned long flags, const char* options = nullptr) {
    std::filesystem::create_directories(target);
    if (::mount(source, target.c_str(), type, flags, options) == 0) {
      target_ = target;
    } else {
      error_ = std::strerror(errno);
    }
  }
  ~ScopedMount() {
    if (mounted()) ::umount2(target_.c_str(), MNT_DETACH);
  }
  ScopedMount(const ScopedMount&) = delete;
  ScopedMount& operator=(const ScopedMount&) = delete;
  bool mounted() const { return !target_.empty(); }
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path target_;
  std::string error_;
};

// `source`, a file, bind-mounted over the file `target` (ScopedMount makes its target a
// folder). When it goes, every mount below `scope` is unmounted, wherever a rename moved it.
class FileBindMount {
 public:
  FileBindMount(const std::filesystem::path& source, const std::filesystem::path& target,
                std::filesystem::path scope)
      : scope_(std::move(scope)) {
    mounted_ = ::mount(source.c_str(), target.c_str(), nullptr, MS_BIND, nullptr) == 0;
    if (!mounted_) error_ = std::strerror(errno);
  }
  ~FileBindMount() {
    if (!mounted_) return;
    std::ifstream mounts("/proc/self/mounts");
    std::vector<std::string> below;
    for (std::string device, point, rest;
         mounts >> device >> point && std::getline(mounts, rest);) {
      if (point.rfind(scope_.string() + "/", 0) == 0) below.push_back(point);
    }
    for (auto it = below.rbegin(); it != below.rend(); ++it) ::umount2(it->c_str(), MNT_DETACH);
  }
  FileBindMount(const FileBindMount&) = delete;
  FileBindMount& operator=(const FileBindMount&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path scope_;
  bool mounted_ = false;
  std::string error_;
};

/// A tmpfs of `size` ("16k", "1m") in a fresh temporary folder, to fill up: a full disk.
class SmallFileSystem {
 public:
  explicit SmallFileSystem(const std::string& size)
      : mount_("tmpfs", dir_ / "mnt", "tmpfs", 0, ("size=" + size).c_str()) {}
  bool mounted() const { return mount_.mounted(); }
  std::string why() const { return "cannot mount a tmpfs: " + mount_.error(); }
  std::filesystem::path path() const { return dir_ / "mnt"; }

 private:
  TempDir dir_;  // made before the mount, removed after it
  ScopedMount mount_;
};

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// A PNG's width and height [px], from its IHDR chunk (right after the 8-byte signature and the
/// chunk's length and type); zeros for a file too short to hold one.
inline std::pair<unsigned, unsigned> png_size(const std::filesystem::path& file) {
  const std::string png = read_file(file);
  const auto word = [&](std::size_t at) {
    unsigned value = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      value = value << 8 | static_cast<unsigned char>(png[at + i]);
    }
    return value;
  };
  return png.size() < 24 ? std::pair{0u, 0u} : std::pair{word(16), word(20)};
}

/// Lines of a text, without their newlines.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Comma-separated cells of one CSV line.
inline std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

/// [m], the RMS distance between the (x, y) columns (the second and third) of two plant logs of
/// one scenario, over their common rows after the header.
inline double rms_position_gap(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::vector<std::string> rows_a = lines_of(read_file(a));
  const std::vector<std::string> rows_b = lines_of(read_file(b));
  double sum_squares = 0.0;
  std::size_t rows = 0;
  for (std::size_t i = 1; i < rows_a.size() && i < rows_b.size(); ++i) {
    const std::vector<std::string> ca = cells_of(rows_a[i]);
    const std::vector<std::string> cb = cells_of(rows_b[i]);
    const double dx = std::stod(ca.at(1)) - std::stod(cb.at(1));
    const double dy = std::stod(ca.at(2)) - std::stod(cb.at(2));
    sum_squares += dx * dx + dy * dy;
    ++rows;
  }
  return rows == 0 ? std::nan("") : std::sqrt(sum_squares / static_cast<double>(rows));
}

}  // namespace wmr::test
