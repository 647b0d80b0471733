#include "render/png.hpp"

// zlib's input pointer is then const: it only reads the image.
#define ZLIB_CONST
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
  // No row filter and zlib's level 1: measured on a frame of the mixed run, as small as the
  // "up" or "sub" filters or level 2 (22-25 KB), and the fastest (1.4 ms of CPU); zlib's
  // run-length strategy was no faster and twice the size. The rows are fed to zlib in place,
  // each after its filter byte.
  z_stream stream{};
  if (deflateInit2(&stream, 1, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("zlib cannot start compressing a PNG");
  }
  thread_local std::vector<std::uint8_t> compressed;
  compressed.resize(deflateBound(&stream, static_cast<uLong>((row_bytes + 1) * height)));
  stream.next_out = compressed.data();
  stream.avail_out = static_cast<uInt>(compressed.size());
  const std::uint8_t no_filter = 0;
  int status = Z_OK;
  for (std::size_t y = 0; y < height && status == Z_OK; ++y) {
    stream.next_in = &no_filter;
    stream.avail_in = 1;
    status = deflate(&stream, Z_NO_FLUSH);
    stream.next_in = &image.rgb[y * row_bytes];
    stream.avail_in = static_cast<uInt>(row_bytes);
    if (status == Z_OK) status = deflate(&stream, y + 1 == height ? Z_FINISH : Z_NO_FLUSH);
  }
  if (height == 0) status = deflate(&stream, Z_FINISH);
  const std::size_t compressed_size = stream.total_out;
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("zlib could not compress a PNG");

  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(compressed_size + 64);
  std::array<std::uint8_t, 13> header{};
  for (std::size_t byte = 0; byte < 4; ++byte) {
    const auto shift = static_cast<unsigned>(24 - 8 * byte);
    header[byte] =
        static_cast<std::uint8_t>((static_cast<std::uint32_t>(image.width) >> shift) & 0xFF);
    header[4 + byte] =
        static_cast<std::uint8_t>((static_cast<std::uint32_t>(image.height) >> shift) & 0xFF);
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
    const std::string why = ec.message();
    std::filesystem::remove(temporary, ec);
    throw ExternalFailure(shown_output_path(file) + ": cannot write the file: " + why);
  }
}

}  // namespace wmr
