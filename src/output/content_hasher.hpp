#pragma once

// The content hash of wmr's manifests (output/output_dir.hpp), over bytes in any pieces.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace wmr::folder_ops {

/// The mixing step of the hashes (multiply and xor-shift, as in splitmix64), their seed, and
/// a hash as 16 hex digits.
std::uint64_t mix(std::uint64_t x);
inline constexpr std::uint64_t kHashSeed = 0x9e3779b97f4a7c15ull;
std::string hex(std::uint64_t value);

/// content_hash's hash of bytes that come in pieces of any size: the same value as the file of
/// those bytes has.
class ContentHasher {
 public:
  void add(std::string_view bytes);
  std::string finish() const;

 private:
  std::uint64_t hash_ = kHashSeed;
  std::uint64_t length_ = 0;             // [bytes]
  std::array<unsigned char, 8> word_{};  // the bytes of a word not yet whole
  std::size_t pending_ = 0;
};

}  // namespace wmr::folder_ops
