#include "render/png.hpp"

#include <zlib.h>

#include <array>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "output/output_dir.hpp"

namespace wmr {

namespace {

void append_u32(std::string& out, std::uint32_t value) {
  for (const int shift : {24, 16, 8, 0}) out.push_back(static_cast<char>((value >> shift) & 0xFF));
}

// A PNG chunk: its length, type, data and the CRC of type and data.
void append_chunk(std::string& out, const char (&type)[5], const std::uint8_t* data,
                  std::size_t size) {
  append_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  const auto* checked = reinterpret_cast<const Bytef*>(out.data() + type_at);
  append_u32(out, static_cast<std::uint32_t>(crc32(0L, checked, static_cast<uInt>(4 + size))));
}

}  // namespace

std::string encode_png(const Image& image) {
  const std::size_t row_bytes = std::size_t{3} * image.width;
  const auto height = static_cast<std::size_t>(image.height);
  // Every row with PNG's "sub" filter (each byte minus the same channel of the pixel to its
  // left): the flat ground and lines become runs of zeros, which zlib's run-length strategy
  // finds at a fraction of the cost of a full LZ77 search.
  thread_local std::vector<std::uint8_t> filtered;
  filtered.resize((row_bytes + 1) * height);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint8_t* row = &image.rgb[y * row_bytes];
    std::uint8_t* out = &filtered[y * (row_bytes + 1)];
    out[0] = 1;  // sub
    for (std::size_t i = 0; i < row_bytes && i < 3; ++i) out[1 + i] = row[i];
    for (std::size_t i = 3; i < row_bytes; ++i) {
      out[1 + i] = static_cast<std::uint8_t>(row[i] - row[i - 3]);
    }
  }
  z_stream stream{};
  if (deflateInit2(&stream, 1, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) {
    throw std::runtime_error("zlib cannot start compressing a PNG");
  }
  thread_local std::vector<std::uint8_t> compressed;
  compressed.resize(deflateBound(&stream, static_cast<uLong>(filtered.size())));
  stream.next_in = filtered.data();
  stream.avail_in = static_cast<uInt>(filtered.size());
  stream.next_out = compressed.data();
  stream.avail_out = static_cast<uInt>(compressed.size());
  const int status = deflate(&stream, Z_FINISH);
  const std::size_t compressed_size = stream.total_out;
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("zlib could not compress a PNG");

  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(compressed_size + 64);
  std::array<std::uint8_t, 13> header{};
  for (int i = 0; i < 4; ++i) {
    header[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>((static_cast<std::uint32_t>(image.width) >> (24 - 8 * i)) & 0xFF);
    header[static_cast<std::size_t>(4 + i)] = static_cast<std::uint8_t>(
        (static_cast<std::uint32_t>(image.height) >> (24 - 8 * i)) & 0xFF);
  }
  header[8] = 8;  // bits per channel
  header[9] = 2;  // RGB
  // compression, filter method and interlace: 0, PNG's only ones and no interlace
  append_chunk(png, "IHDR", header.data(), header.size());
  append_chunk(png, "IDAT", compressed.data(), compressed_size);
  append_chunk(png, "IEND", nullptr, 0);
  return png;
}

void write_png(const std::filesystem::path& file, const std::string& png) {
  std::filesystem::path temporary = file;
  temporary += ".partial";
  write_file(temporary, png);
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(file.string() + ": cannot write the file");
  }
}

}  // namespace wmr
