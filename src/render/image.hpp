#pragma once

#include <cstdint>
#include <vector>

namespace wmr {

/// An 8-bit RGB image, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

}  // namespace wmr
