#include "output/folder_ops.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "core/file_descriptor.hpp"
#include "core/read_file.hpp"

namespace fs = std::filesystem;

namespace wmr::folder_ops {

namespace {

// How many entries a removal walks between two looks at its stop.
constexpr std::size_t kEntriesBetweenStopChecks = 256;

}  // namespace

int open_directory(const fs::path& dir) {
  return ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
}

void lock_folder(int fd, int operation, const StopToken* stop) {
  if (fd < 0) return;
  // Short sleeps first, so that commits taking turns lose little time, then kStopPollMs.
  for (int sleep_ms = 1;; sleep_ms = std::min(2 * sleep_ms, kStopPollMs)) {
    if (stop) stop->throw_if_stopped();
    if (::flock(fd, operation | LOCK_NB) == 0 || (errno != EWOULDBLOCK && errno != EINTR)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
  }
}

bool is_mount_point(const fs::path& path) {
  struct statx here {};
  if (::statx(AT_FDCWD, path.c_str(), AT_SYMLINK_NOFOLLOW | AT_NO_AUTOMOUNT, STATX_TYPE, &here) ==
          0 &&
      (here.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0) {
    return (here.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
  }
  // A kernel that does not say (before Linux 5.8): another file system shows in the device
  // number, a bind mount of the same one cannot be seen.
  struct stat self {};
  struct stat parent {};
  return ::lstat(path.c_str(), &self) == 0 && ::stat(path.parent_path().c_str(), &parent) == 0 &&
         self.st_dev != parent.st_dev;
}

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::optional<std::string> content_hash(const fs::path& file, const StopToken* stop) {
  // Never a FIFO (whose open waits for a writer, for good if none comes) or a device, even one
  // put in the file's place since it was listed.
  FileDescriptor fd;
  try {
    fd = open_regular_file(file, FinalLink::refuse);
  } catch (const InputError&) {
    return std::nullopt;
  }
  std::uint64_t hash = kHashSeed;
  std::uint64_t length = 0;
  // 16 KiB: the stack pages a larger buffer touches cost more page faults (tens of
  // microseconds each on a virtual machine) than the extra reads cost.
  std::array<unsigned char, 1 << 14> buffer{};
  std::size_t blocks = 0;
  while (true) {
    ssize_t got = 0;
    // Fill the buffer whole, so that words never straddle two reads.
    while (got < static_cast<ssize_t>(buffer.size())) {
      const ssize_t part = ::read(fd.get(), buffer.data() + got, buffer.size() - got);
      if (part < 0 && errno == EINTR) continue;
      if (part < 0) return std::nullopt;
      if (part == 0) break;
      got += part;
    }
    if (got == 0) break;
    length += static_cast<std::uint64_t>(got);
    const auto bytes = static_cast<std::size_t>(got);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, buffer.data() + i, 8);
      hash = mix(hash ^ word);
    }
    if (i < bytes) {
      std::uint64_t word = 0;
      std::memcpy(&word, buffer.data() + i, bytes - i);
      hash = mix(hash ^ word);
    }
    if (got < static_cast<ssize_t>(buffer.size())) break;
    if (++blocks % 256 == 0 && stop) stop->throw_if_stopped();  // every 4 MiB
  }
  return hex(mix(hash ^ length));
}

bool write_new_file(int dir_fd, const char* name, std::string_view text) {
  const int fd = ::openat(dir_fd, name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  bool written = write_all(fd, text);
  int error = errno;
  if (::close(fd) != 0 && written) {
    written = false;
    error = errno;
  }
  if (!written) {
    ::unlinkat(dir_fd, name, 0);
    errno = error;
  }
  return written;
}

bool may_hold_a_mount_point(const fs::path& dir, const StopToken* stop) {
  if (is_mount_point(dir)) return true;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, ec);
  for (std::size_t seen = 1; !ec && it != fs::recursive_directory_iterator();
       it.increment(ec), ++seen) {
    if (stop && seen % kEntriesBetweenStopChecks == 0 && stop->stop_requested()) return true;
    if (is_mount_point(it->path())) return true;
  }
  return static_cast<bool>(ec);
}

bool remove_tree(const fs::path& path, const StopToken* stop, std::size_t& removed) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec))) {
    for (fs::directory_iterator it(path, ec); !ec && it != fs::directory_iterator();
         it.increment(ec)) {
      if (!remove_tree(it->path(), stop, removed)) return false;
    }
  }
  if (stop && ++removed % kEntriesBetweenStopChecks == 0 && stop->stop_requested()) return false;
  fs::remove(path, ec);
  return true;
}

bool rename2(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0;
}

}  // namespace wmr::folder_ops
