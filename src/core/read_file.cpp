#include "core/read_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

// read_text_file's unit: it checks its stop token before each.
constexpr std::size_t kReadChunkBytes = 1 << 20;

}  // namespace

FileDescriptor open_regular_file(const std::filesystem::path& file, FinalLink link) {
  const auto fail = [&](const std::string& why) {
    return InputError(shown(file.string(), 200) + why);
  };
  struct stat named {};
  const int found =
      link == FinalLink::follow ? ::stat(file.c_str(), &named) : ::lstat(file.c_str(), &named);
  if (found != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw fail(": no such file");
    throw fail(std::string(": cannot read: ") + std::strerror(errno));
  }
  if (S_ISDIR(named.st_mode)) throw fail(": is a directory, expected a file");
  if (S_ISLNK(named.st_mode)) throw fail(": is a symbolic link, expected a file");
  if (!S_ISREG(named.st_mode)) throw fail(": not a regular file");
  FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC |
                                             (link == FinalLink::refuse ? O_NOFOLLOW : 0)));
  if (!fd.valid()) throw fail(std::string(": cannot open for reading: ") + std::strerror(errno));
  struct stat opened {};
  if (::fstat(fd.get(), &opened) != 0 || !S_ISREG(opened.st_mode) ||
      opened.st_dev != named.st_dev || opened.st_ino != named.st_ino) {
    throw fail(": was replaced as it was opened");
  }
  return fd;
}

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           FinalLink link, const StopToken& stop) {
  const std::string name = shown(file.string(), 200);
  stop.throw_if_stopped();
  const FileDescriptor fd = open_regular_file(file, link);
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) {
    throw InputError(name + ": cannot read: " + std::strerror(errno));
  }
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes) {
    throw InputError(name + ": file is too large (" + std::to_string(size) +
                     " bytes; the limit is " + std::to_string(max_bytes) + ")");
  }
  // The size can lie (files under /proc say 0), so the read itself is bounded: at most one
  // byte past the limit, which proves the file too large.
  std::string content(static_cast<std::size_t>(std::min<std::uintmax_t>(size, max_bytes)) + 1,
                      '\0');
  std::size_t length = 0;
  while (true) {
    if (length == content.size()) {
      if (length > max_bytes) break;
      content.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(2 * length, max_bytes + 1)));
    }
    stop.throw_if_stopped();
    const std::size_t want = std::min(content.size() - length, kReadChunkBytes);
    const ssize_t got = ::read(fd.get(), content.data() + length, want);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(name + ": cannot read: " + std::strerror(errno));
    if (got == 0) break;
    length += static_cast<std::size_t>(got);
  }
  if (length > max_bytes) {
    throw InputError(name + ": file is too large (more than the limit of " +
                     std::to_string(max_bytes) + " bytes)");
  }
  content.resize(length);
  return content;
}

bool write_all(int fd, std::string_view bytes, const StopToken& stop) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote > 0) {
      done += static_cast<std::size_t>(wrote);
      continue;
    }
    const int error = errno;
    if (wrote == 0 || (error != EINTR && error != EAGAIN)) return false;
    // A write that may never finish (into a FIFO nobody reads) ends on a stop, whichever
    // thread took the signal that raised it: a full non-blocking descriptor is waited on for
    // at most kStopPollMs at a time.
    stop.throw_if_stopped();
    if (error == EAGAIN) {
      pollfd room{fd, POLLOUT, 0};
      ::poll(&room, 1, kStopPollMs);
    }
  }
  return true;
}

}  // namespace wmr
