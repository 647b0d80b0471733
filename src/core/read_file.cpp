#include "core/read_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wmr {

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  const std::string name = shown(file.string(), 200);
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(name + ": no such file");
  if (std::filesystem::is_directory(status)) {
    throw InputError(name + ": is a directory, expected a file");
  }
  if (!std::filesystem::is_regular_file(status)) throw InputError(name + ": not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name + ": cannot read: " + ec.message());
  if (size > max_bytes) {
    throw InputError(name + ": file is too large (" + std::to_string(size) +
                     " bytes; the limit is " + std::to_string(max_bytes) + ")");
  }
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(name + ": cannot open for reading: " + std::strerror(errno));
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
    const ssize_t got = ::read(fd, content.data() + length, content.size() - length);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(name + ": cannot read: " + std::strerror(error));
    }
    if (got == 0) break;
    length += static_cast<std::size_t>(got);
  }
  ::close(fd);
  if (length > max_bytes) {
    throw InputError(name + ": file is too large (more than the limit of " +
                     std::to_string(max_bytes) + " bytes)");
  }
  content.resize(length);
  return content;
}

bool write_all(int fd, std::string_view bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    done += static_cast<std::size_t>(wrote);
  }
  return true;
}

}  // namespace wmr
