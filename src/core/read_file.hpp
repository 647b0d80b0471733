#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/file_descriptor.hpp"
#include "core/stop.hpp"

namespace wmr {

/// Whether a file's own name may be a symbolic link to follow.
enum class FinalLink { follow, refuse };

/// How often [ms] a wait that no signal may interrupt looks at its stop token: the thread that
/// takes a signal need not be the one that waits.
inline constexpr int kStopPollMs = 100;

/// The regular file at `file`, opened for reading. It is looked at before it is opened (opening
/// a FIFO waits for a writer, opening a device can do anything), opened without blocking all
/// the same, and must be the very file looked at once open, so that nothing put in its place
/// meanwhile is read. Throws InputError naming the file when it is missing, a directory, a
/// symbolic link (with FinalLink::refuse), not a regular file or unreadable.
FileDescriptor open_regular_file(const std::filesystem::path& file,
                                 FinalLink link = FinalLink::follow);

/// The whole content of a regular file of at most `max_bytes`, opened by open_regular_file.
/// Throws InputError naming the file as that does, or when it is too large. It reads a chunk at
/// a time with a check of `stop` before each.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           FinalLink link = FinalLink::follow, const StopToken& stop = {});

/// Writes all of `bytes` to the file descriptor `fd`, again where a signal cut a write short
/// or a non-blocking `fd` has no room yet (a FIFO whose reader is behind), unless `stop` asks
/// to stop (it then throws Interrupted; it is looked at every kStopPollMs while there is no
/// room). False if the system refused, with errno saying why.
bool write_all(int fd, std::string_view bytes, const StopToken& stop = {});

}  // namespace wmr
