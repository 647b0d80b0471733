#pragma once

#include <cstdint>
#include <vector>

namespace wmr {

/// An 8-bit RGB image, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  const std::uint8_t* pixel(int x, int y) const { return &rgb[(y * width + x) * 3]; }
};

}  // namespace wmr
