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
#include <map>
#include <mutex>
#include <thread>
#include <utility>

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

void ContentHasher::add(std::string_view bytes) {
  length_ += bytes.size();
  std::size_t i = 0;
  // A word begun by the last piece first.
  while (pending_ > 0 && pending_ < 8 && i < bytes.size()) {
    word_[pending_++] = static_cast<unsigned char>(bytes[i++]);
  }
  if (pending_ == 8) {
    std::uint64_t word;
    std::memcpy(&word, word_.data(), 8);
    hash_ = mix(hash_ ^ word);
    pending_ = 0;
  }
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes.data() + i, 8);
    hash_ = mix(hash_ ^ word);
  }
  for (; i < bytes.size(); ++i) word_[pending_++] = static_cast<unsigned char>(bytes[i]);
}

std::string ContentHasher::finish() const {
  std::uint64_t hash = hash_;
  if (pending_ > 0) {
    // The last bytes as the low bytes of a word of zeros.
    std::uint64_t word = 0;
    std::memcpy(&word, word_.data(), pending_);
    hash = mix(hash ^ word);
  }
  return hex(mix(hash ^ length_));
}

namespace {

// What a file was when FileWriter closed it, and the hash of what it wrote.
struct WrittenFile {
  off_t size = 0;
  timespec modified{};
  timespec changed{};
  std::string hash;
};

bool same_time(const timespec& a, const timespec& b) {
  return a.tv_sec == b.tv_sec && a.tv_nsec == b.tv_nsec;
}

struct WrittenHashes {
  std::mutex mutex;
  std::map<std::pair<dev_t, ino_t>, WrittenFile> files;
};

WrittenHashes& written_hashes() {
  // Never destroyed: a writer on another thread may still record at exit.
  static WrittenHashes& hashes = *new WrittenHashes;
  return hashes;
}

}  // namespace

void remember_written_hash(int fd, const std::string& hash) {
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return;
  WrittenHashes& hashes = written_hashes();
  const std::lock_guard lock(hashes.mutex);
  // Bounded: past the cap the hashes are read again from the files, as before.
  if (hashes.files.size() >= kMaxOutputEntries) hashes.files.clear();
  hashes.files[{info.st_dev, info.st_ino}] = {info.st_size, info.st_mtim, info.st_ctim, hash};
}

std::optional<std::string> written_hash(const fs::path& file) {
  struct stat info {};
  if (::lstat(file.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return std::nullopt;
  WrittenHashes& hashes = written_hashes();
  const std::lock_guard lock(hashes.mutex);
  const auto found = hashes.files.find({info.st_dev, info.st_ino});
  if (found == hashes.files.end()) return std::nullopt;
  const WrittenFile& was = found->second;
  const bool unchanged = was.size == info.st_size && same_time(was.modified, info.st_mtim) &&
                         same_time(was.changed, info.st_ctim);
  std::optional<std::string> hash;
  if (unchanged) hash = was.hash;
  hashes.files.erase(found);
  return hash;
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
  ContentHasher hasher;
  // 16 KiB: the stack pages a larger buffer touches cost more page faults (tens of
  // microseconds each on a virtual machine) than the extra reads cost.
  std::array<char, 1 << 14> buffer{};
  for (std::size_t blocks = 1;; ++blocks) {
    const ssize_t got = ::read(fd.get(), buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return std::nullopt;
    if (got == 0) break;
    hasher.add({buffer.data(), static_cast<std::size_t>(got)});
    if (blocks % 256 == 0 && stop) stop->throw_if_stopped();  // every 4 MiB
  }
  return hasher.finish();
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
