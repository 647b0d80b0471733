#include "io/output_dir.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

bool is_previous_output(const fs::path& dir, const std::vector<std::string>& markers) {
  for (const std::string& marker : markers) {
    if (fs::exists(dir / marker)) return true;
  }
  return false;
}

// Unique within the process and across processes, so concurrent runs never share a folder.
std::string unique_suffix(std::string_view tag) {
  static std::atomic<unsigned> counter{0};
  std::string suffix(".");
  suffix.append(tag);
  suffix.append("-").append(std::to_string(::getpid()));
  suffix.append("-").append(std::to_string(counter++));
  return suffix;
}

}  // namespace

StagedDirectory::StagedDirectory(fs::path final_dir, std::vector<std::string> markers)
    : final_(std::move(final_dir)) {
  std::error_code ec;
  if (final_.filename().empty()) final_ = final_.parent_path();
  const auto status = fs::status(final_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) {
      throw InputError(final_.string() + ": output path exists and is not a directory");
    }
    if (!fs::is_empty(final_, ec) && !is_previous_output(final_, markers)) {
      throw InputError(final_.string() +
                       ": output directory is not empty and holds no previous wmr output; "
                       "refusing to replace it");
    }
  }
  staging_ = final_;
  staging_ += unique_suffix("tmp");
  fs::create_directories(staging_, ec);
  if (ec) {
    throw InputError(final_.string() + ": cannot create the output directory: " + ec.message());
  }
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::commit() {
  std::error_code ec;
  fs::path previous;
  if (fs::exists(final_, ec)) {
    previous = final_;
    previous += unique_suffix("old");
    fs::rename(final_, previous, ec);
    if (ec) throw InputError(final_.string() + ": cannot replace the old output: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    if (!previous.empty()) fs::rename(previous, final_);
    throw InputError(final_.string() + ": cannot move the output into place: " + ec.message());
  }
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

void write_file(const fs::path& file, std::string_view content) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw InputError(file.string() + ": cannot write the file");
}

}  // namespace wmr
