#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "core/error.hpp"
#include "core/file_descriptor.hpp"
#include "core/stop.hpp"
#include "output/content_hasher.hpp"

namespace wmr {

/// The file that wmr writes into every output folder it commits: a JSON list of every entry
/// it wrote there (path, type, size and a hash of the content). A folder is replaced only when it
/// provably holds nothing else (see StagedDirectory).
inline constexpr std::string_view kManifestName = ".wmr-manifest.json";

/// The most entries an output folder may hold, for the manifest's check and listing.
inline constexpr std::size_t kMaxOutputEntries = 2'000'000;

/// The suffix of a file or folder being written inside an output (a sweep's run folder, a
/// frame) that is renamed without it once whole, and removed if its writing fails. Messages
/// name it without the suffix, as the user will look for it.
inline constexpr std::string_view kPartialSuffix = ".partial";

/// What StagedDirectory::commit() throws for a stop that came once the new output was in
/// place, while the output it replaced was checked or removed: that one is left beside it under
/// its staging name, for the next run into the same folder to remove. The message says so.
class InterruptedAfterCommit : public Interrupted {
 public:
  InterruptedAfterCommit(int signal, std::string message)
      : Interrupted(signal), message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

/// An output folder built under a temporary name beside its final place
/// (`DIR.wmr-tmp-<pid>-<n>`, where a name DIR longer than 200 bytes is cut to about 200 and a
/// hash of it) and moved there in one atomic step when complete, so that readers never see a
/// half-written result and a previous result is never lost to a failed or interrupted one.
///
/// The folder at `final_dir` is replaced only when it is absent, empty, or a previous wmr
/// output whose every entry is listed, with its type, size and content hash, in its manifest;
/// anything else (a file of the user's inside it, an edited CSV, a FIFO, a folder without a
/// manifest, a symbolic link, a mount point, the working folder) is refused with InputError and
/// left untouched. The check runs when the staging folder is made, so that a run fails before
/// its work, and again under a lock at commit(); it never blocks on what it opens, and a stop
/// asked for while it runs or waits for the lock throws Interrupted, whichever thread took the
/// signal. A folder
/// that is replaced keeps its owner and mode. A manifest is never written in place: a new one
/// is renamed over it, so that a hard link to it (a `cp -al` snapshot) keeps what it said.
///
/// While it lives, the staging folder is locked (flock). A staging folder left by a process
/// that died (SIGKILL) holds no lock; the next StagedDirectory for the same `final_dir`
/// removes it when its manifest shows it is a staging (or discarded) folder of wmr's, or when
/// the process its name holds is gone and it is a complete one that a commit left (its own
/// staging folder, or the output it replaced, named by the manifests) holding only what its
/// manifest lists. No removal enters a mount point: a folder with one inside is kept whole.
/// Parent folders made for the output are removed again when it is not committed.
class StagedDirectory {
 public:
  /// Throws InputError when `final_dir` may not be replaced, its parent cannot be written, or
  /// its path is longer than the system allows (a name past NAME_MAX, the whole past PATH_MAX).
  /// `command` is recorded in the manifest ("run", "sweep", ...). Its checks of large folders
  /// stop for `stop`.
  StagedDirectory(const std::filesystem::path& final_dir, std::string command, StopToken stop = {});
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& path() const { return staging_; }

  /// Whether commit() would replace a previous output (the final folder exists and is not
  /// empty), as seen now.
  bool would_replace() const;

  /// Throws InputError if `relative` (a file or folder to be written inside) would make a path
  /// longer than the system allows, here or in the final place: checked before the work.
  void check_room(std::string_view relative) const;

  /// Writes the manifest and puts the staged folder in place of the final one, atomically
  /// (renameat2 RENAME_EXCHANGE where the file system has it) and under a lock of the parent
  /// folder, so that concurrent commits into one folder each leave a whole output. Throws
  /// InputError if the final folder has meanwhile become something that may not be replaced,
  /// ExternalFailure if the system refuses to write the manifest (a full disk).
  /// Ctrl-C before the folders are swapped throws Interrupted, with nothing committed; after
  /// the swap it stops the check and removal of the output replaced, and throws
  /// InterruptedAfterCommit. It does not stop it at all when `after_interrupt` says that the
  /// signal has been taken already (an interrupted sweep keeping what finished).
  void commit(bool after_interrupt = false);

 private:
  void discard();
  void discard_previous(const std::filesystem::path& previous, const StopToken* stop);
  InterruptedAfterCommit left_for_the_next_run(int signal,
                                               const std::filesystem::path& previous) const;
  void keep_owner_and_mode() const;

  std::filesystem::path final_;           // absolute and normal
  std::string shown_final_;               // as the user wrote it, for messages
  std::filesystem::path staging_;         // beside final_
  std::filesystem::path created_parent_;  // the highest parent folder made here, if any
  std::string command_;
  StopToken stop_;
  FileDescriptor staging_lock_;  // holds the staging folder's flock
  bool committed_ = false;
};

/// Why the folder `dir` may not be replaced by a new output, or an empty string if it may:
/// it is absent, empty, or holds only what its manifest lists. `shown` names it in the reason.
std::string replacement_refusal(const std::filesystem::path& dir, std::string_view shown);

/// FileWriter's unit: it checks its stop token before each of them.
inline constexpr std::size_t kWriteChunkBytes = 1 << 20;

/// A file written from pieces, so that a large output (a million-row log is 321 MB of text)
/// need not be held whole: it is created (or truncated) when the writer is made, and written
/// kWriteChunkBytes at a time with a check of `stop` before each. Each call throws
/// ExternalFailure naming the file and the system's reason ("No space left on device") if the
/// system refuses (a write refused in the middle of a run is not bad input), or Interrupted,
/// leaving what was written (the caller's staging folder is then discarded whole). It never
/// blocks where a stop could not end the wait (a FIFO with no reader, or one not read). A file
/// in a StagedDirectory's staging folder is named as in the final folder (`out/kinematic.csv`),
/// where the user will look for it.
class FileWriter {
 public:
  FileWriter(const std::filesystem::path& file, const StopToken& stop);
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  void write(std::string_view bytes);
  /// Closes the file; a write the system deferred can fail only here.
  void close();

 private:
  ExternalFailure failure(int error) const;

  std::filesystem::path file_;
  StopToken stop_;
  FileDescriptor fd_;
  std::size_t written_ = 0;           // [bytes]
  folder_ops::ContentHasher hasher_;  // of what was written, for the manifest
};

/// `path`, inside a staging folder, as the user will find it once it is committed
/// (`out/kinematic.csv`, `out/000_x/kinematic.csv` for `out/000_x.partial/kinematic.csv`); any
/// other path as it is. Escaped and bounded for a message. The staging folders of this module's
/// StagedDirectory objects are known to it; one that another module made (the frames plugin
/// links its own copy of this code) is known by its name and its manifest, which records the
/// output's path as the user gave it.
std::string shown_output_path(const std::filesystem::path& path);

/// Makes the folder `dir` inside a staging folder. Throws ExternalFailure that names it as the
/// user will find it, with the system's reason (a full disk is bad luck, not bad input nor an
/// internal fault).
void make_output_folder(const std::filesystem::path& dir);

/// What the file system holding `path` lacks, when it is full, for a message about a file that
/// was not written whole: "the disk holding it has no room left" (or no inode left), else "".
std::string full_disk_note(const std::filesystem::path& path);

/// Writes `content` to `file` through a FileWriter.
void write_file(const std::filesystem::path& file, std::string_view content,
                const StopToken& stop = {});

}  // namespace wmr
