#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace wmr {

/// The whole content of a regular file of at most `max_bytes`. Throws InputError naming the
/// file when it is missing, a directory, unreadable or too large.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

/// Writes all of `bytes` to the file descriptor `fd`, again where a signal cut a write short.
/// False if the system refused, with errno saying why.
bool write_all(int fd, std::string_view bytes);

}  // namespace wmr
