#pragma once

#include <cstdint>
#include <string_view>

namespace wmr {

/// The unsigned number that `bytes` (at most 8 of them) spell, most significant first: the
/// lengths and counts of MP4 boxes and PNG chunks.
inline std::uint64_t big_endian(std::string_view bytes) {
  std::uint64_t value = 0;
  for (const char c : bytes) value = value << 8 | static_cast<unsigned char>(c);
  return value;
}

}  // namespace wmr
