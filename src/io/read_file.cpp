#include "io/read_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.hpp"

namespace wmr {

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  const std::string name = file.string();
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open for reading");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError(name + ": read error");
  return std::move(content).str();
}

}  // namespace wmr
