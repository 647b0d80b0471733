#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// An output folder built under a temporary name beside its final place and moved there in
/// one rename when complete, so that readers never see a half-written result. Destroying it
/// uncommitted removes the temporary folder.
class StagedDirectory {
 public:
  /// Throws InputError if `final_dir` exists and is neither empty nor a previous output (one
  /// holding one of `markers`: by default a run's summary.json or a sweep's sweep.csv), or if
  /// its parent cannot be written.
  explicit StagedDirectory(std::filesystem::path final_dir,
                           std::vector<std::string> markers = {"summary.json", "sweep.csv"});
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& path() const { return staging_; }

  /// Replaces `final_dir` (and any previous output there) with the staged folder.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes `content` to `file`; throws InputError naming the file if that fails.
void write_file(const std::filesystem::path& file, std::string_view content);

}  // namespace wmr
