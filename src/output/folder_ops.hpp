#pragma once

// The file-system primitives of the output folders (output_dir.cpp): directories opened
// without following links, flock with a stop, mount points, content hashes, bounded walks,
// exclusive writes and interruptible removals. They know nothing of manifests.
//
// The walks stop for Ctrl-C through `stop`, a null pointer meaning never. After the folders
// have been swapped they must not: the swap is finished (or undone) first.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/stop.hpp"
#include "output/content_hasher.hpp"
#include "output/output_dir.hpp"

namespace wmr::folder_ops {

/// A directory opened without following a final symbolic link, for flock() and for the *at()
/// calls that write its manifest; -1 when it cannot be opened.
int open_directory(const std::filesystem::path& dir);

/// Takes the flock `operation` on the folder open at `fd`, waiting while another process holds
/// it, and stopping for `stop` meanwhile, or waiting on where it may not stop (null). The wait
/// polls rather than block in flock(): a signal interrupts a blocked call only in the thread
/// that takes it, and with other threads alive (a render's, a sweep's workers) that may be any
/// of them. Without a descriptor, or where the file system has no flock, it goes on unlocked.
void lock_folder(int fd, int operation, const StopToken* stop);

/// Whether `path`, a folder or a file, is the root of a mount (another file system, or a bind
/// mount of the same one). It cannot be renamed or removed, so an output cannot be swapped in
/// its place or removed whole; and removing what is in it would empty a file system that is
/// not wmr's.
bool is_mount_point(const std::filesystem::path& path);

/// The hashes of the files this process wrote (FileWriter), so that a manifest lists them
/// without reading them again: kept by device and inode (a rename keeps them), and taken only
/// while the file's size, modification and change times are still those it had when closed.
/// Anything else is hashed from its bytes. At most kMaxOutputEntries are kept.
void remember_written_hash(int fd, const std::string& hash);
std::optional<std::string> written_hash(const std::filesystem::path& file);

/// A 64-bit hash of the file's bytes, in hex; nothing if it is not a regular file or cannot be
/// read. It mixes eight bytes at a time, with the length, so a megabyte takes well under a
/// millisecond. It guards against edits, not against forgery: a user who forges a manifest can
/// have wmr delete their file.
std::optional<std::string> content_hash(const std::filesystem::path& file, const StopToken* stop);

/// Every entry below `dir` (not following links), relative to it, with at most
/// kMaxOutputEntries of them. Calls `visit(relative path, entry)` for each; stops at the first
/// non-empty string `visit` returns and returns it.
template <class Visit>
std::string walk(const std::filesystem::path& dir, std::string_view shown_dir,
                 const StopToken* stop, Visit visit) {
  std::error_code ec;
  std::filesystem::recursive_directory_iterator it(dir, std::filesystem::directory_options::none,
                                                   ec);
  std::size_t count = 0;
  for (; !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (++count > kMaxOutputEntries) {
      return std::string(shown_dir) + ": holds more than " + std::to_string(kMaxOutputEntries) +
             " entries";
    }
    if (count % 4096 == 0 && stop) stop->throw_if_stopped();
    const std::string relative = it->path().lexically_relative(dir).generic_string();
    std::string problem = visit(relative, *it);
    if (!problem.empty()) return problem;
  }
  if (ec) return std::string(shown_dir) + ": cannot list it: " + ec.message();
  return "";
}

/// Writes `text` into a new file `name` in the folder open at `dir_fd`: never into a file that
/// exists (O_EXCL), nor through a symbolic link. False if the system refused, with errno saying
/// why; what was begun is removed again.
bool write_new_file(int dir_fd, const char* name, std::string_view text);

/// Whether `dir` or anything below it (a folder or a file) is a mount point, or the walk cannot
/// tell (a folder it cannot list, or a stop asked for before it was done).
bool may_hold_a_mount_point(const std::filesystem::path& dir, const StopToken* stop);

/// Removes `path`, with all below it when it is a folder (never following a link); false, with
/// the rest left, once `stop` asks to stop. fs::remove_all would not look at it. `removed`
/// counts the entries removed.
bool remove_tree(const std::filesystem::path& path, const StopToken* stop, std::size_t& removed);

/// renameat2(2) of `from` to `to` with `flags` (RENAME_NOREPLACE, RENAME_EXCHANGE).
bool rename2(const std::filesystem::path& from, const std::filesystem::path& to, unsigned flags);

}  // namespace wmr::folder_ops
