#include "output/output_dir.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>

#include "core/error.hpp"
#include "core/file_descriptor.hpp"
#include "core/read_file.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"
#include "output/folder_ops.hpp"
#include "output/manifest.hpp"

namespace fs = std::filesystem;

namespace wmr {

using folder_ops::content_hash;
using folder_ops::ContentHasher;
using folder_ops::hex;
using folder_ops::is_mount_point;
using folder_ops::kHashSeed;
using folder_ops::lock_folder;
using folder_ops::mix;
using folder_ops::open_directory;
using folder_ops::remember_written_hash;
using folder_ops::rename2;
using folder_ops::walk;
using folder_ops::write_new_file;
using folder_ops::written_hash;
using manifest::Manifest;
using manifest::manifest_text;
using manifest::ManifestState;
using manifest::mark_discarding;
using manifest::read_manifest;
using manifest::remove_with_manifest_last;
using manifest::replace_manifest;

namespace {

// The infix of staging folders: `DIR.wmr-tmp-<pid>-<n>`. "wmr" in it keeps a user's own
// folder (`results.tmp-2024-06`) from ever looking like one.
constexpr std::string_view kStagingInfix = ".wmr-tmp-";

// The longest `.wmr-tmp-<pid>-<n>`: a pid and a counter of up to ten digits each.
constexpr std::size_t kLongestStagingSuffix = kStagingInfix.size() + 10 + 1 + 10;

// Final names longer than this are shortened in their staging folders' names (staging_stem),
// so that the suffix always fits in NAME_MAX.
constexpr std::size_t kLongestWholeStem = 200;
static_assert(kLongestWholeStem + 1 + 16 + kLongestStagingSuffix <= NAME_MAX);

std::string refusal_of(const fs::path& dir, std::string_view shown_dir, const StopToken* stop) {
  std::error_code ec;
  const std::string name(shown_dir);
  const auto status = fs::symlink_status(dir, ec);
  if (!fs::exists(status)) return "";
  if (fs::is_symlink(status)) {
    return name + ": the output folder is a symbolic link; give the folder it points to";
  }
  if (!fs::is_directory(status)) return name + ": output path exists and is not a directory";
  if (is_mount_point(dir)) {
    return name +
           ": the output folder is a mount point, and wmr replaces its output folder whole, "
           "which cannot be done to a mount point; give a folder inside it as --out";
  }
  const bool empty = fs::is_empty(dir, ec);
  if (ec) return name + ": cannot read the output folder: " + ec.message();
  if (empty) return "";
  const std::optional<Manifest> manifest = read_manifest(dir, stop);
  const std::string refusing = name + ": refusing to replace the output folder: ";
  if (!manifest) {
    return refusing + "it is not empty and has no wmr manifest (" + std::string(kManifestName) +
           ") that can be read, so nothing proves it is a wmr output; choose another --out";
  }
  if (manifest->state != ManifestState::kComplete) {
    return refusing + "it is an unfinished wmr output";
  }
  return walk(dir, name, stop, [&](const std::string& relative, const fs::directory_entry& entry) {
    if (relative == kManifestName) return std::string();
    const auto listed = manifest->entries.find(relative);
    std::error_code e;
    const auto type = entry.symlink_status(e);
    if (listed == manifest->entries.end() || fs::is_symlink(type)) {
      return refusing + shown(relative) + " was not written by wmr";
    }
    if (listed->second.directory ? !fs::is_directory(type) : !fs::is_regular_file(type)) {
      return refusing + shown(relative) + " is not what wmr wrote there";
    }
    if (is_mount_point(entry.path())) {
      return refusing + shown(relative) + " is a mount point";
    }
    if (!listed->second.directory && (entry.file_size(e) != listed->second.size ||
                                      content_hash(entry.path(), stop) != listed->second.hash)) {
      return refusing + shown(relative) + " was changed after wmr wrote it";
    }
    return std::string();
  });
}

// The start of the names of the staging folders for the final name `final_name`: the name
// itself, or, when it is longer than kLongestWholeStem, its first 200 bytes or so, `~` and a
// hash of the whole name. A shortened stem is longer than kLongestWholeStem, so it is never the
// whole name of another output: each stem belongs to one final name (but for a collision of
// 64-bit hashes).
std::string staging_stem(const std::string& final_name) {
  if (final_name.size() <= kLongestWholeStem) return final_name;
  // Cut between characters, so that a UTF-8 name stays UTF-8: the manifests name staging
  // folders in JSON, which would replace a broken character and so no longer name the folder.
  std::size_t cut = kLongestWholeStem;
  const auto continues_a_character = [&](std::size_t i) {
    return (static_cast<unsigned char>(final_name[i]) & 0xC0) == 0x80;
  };
  for (int back = 0; back < 3 && continues_a_character(cut); ++back) --cut;
  std::uint64_t hash = kHashSeed;
  for (const unsigned char c : final_name) hash = mix(hash ^ c);
  return final_name.substr(0, cut) + "~" + hex(hash);
}

// Whether `name` is `<stem>.wmr-tmp-<pid>-<n>`, where `prefix` is `<stem>.wmr-tmp-`: the name of
// a staging folder for the final name whose staging_stem() that is.
bool is_staging_name(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return false;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i != dash && (rest[i] < '0' || rest[i] > '9')) return false;
  }
  return true;
}

// `relative`, a path inside an output, as "/a/b" named once it is whole: a name that ends in
// kPartialSuffix is shown without it, that being the name the file or folder gets once whole
// (it is removed when its writing fails).
std::string as_committed(const fs::path& relative) {
  std::string named;
  for (const fs::path& part : relative) {
    std::string name = part.string();
    if (name.size() > kPartialSuffix.size() && name.ends_with(kPartialSuffix)) {
      name.resize(name.size() - kPartialSuffix.size());
    }
    named += "/" + name;
  }
  return named;
}

// `given`, a path as the user gave it, without the slashes at its end.
std::string without_final_slashes(const fs::path& given) {
  std::string name = given.string();
  while (name.size() > 1 && name.back() == '/') name.pop_back();
  return name;
}

// The path of the output that `dir` is the staging folder of, if it is one (named
// `<stem>.wmr-tmp-<pid>-<n>`, with a manifest that says so): as the user gave it, which the
// manifest records, else the stem beside it (but for a shortened stem: see staging_stem).
std::optional<std::string> output_path_of_staging_folder(const fs::path& dir) {
  const std::string name = dir.filename().string();
  const std::size_t infix = name.rfind(kStagingInfix);
  if (infix == 0 || infix == std::string::npos) return std::nullopt;
  const std::string stem = name.substr(0, infix);
  if (!is_staging_name(name, stem + std::string(kStagingInfix))) return std::nullopt;
  const std::optional<Manifest> manifest = read_manifest(dir, nullptr);
  if (!manifest || manifest->state != ManifestState::kStaging) return std::nullopt;
  if (staging_stem(fs::path(manifest->output).filename().string()) == stem) {
    return manifest->output;
  }
  if (stem.size() > kLongestWholeStem) return std::nullopt;
  return (dir.parent_path() / stem).string();
}

// The staging folders of this process's StagedDirectory objects, each with its output's path as
// the user gave it, so that an error in a file written there names the file as the user will
// find it (`out/kinematic.csv`): the staging folder is gone by the time they read the message.
class StagingFolders {
 public:
  void add(const fs::path& staging, const fs::path& given) {
    const std::lock_guard lock(mutex_);
    given_[staging.string()] = without_final_slashes(given);
  }
  void remove(const fs::path& staging) {
    const std::lock_guard lock(mutex_);
    given_.erase(staging.string());
  }
  // `file`, shown as inside the output it is written for when it is inside a staging folder.
  std::string shown_file(const fs::path& file) const {
    const std::string path = file.string();
    {
      const std::lock_guard lock(mutex_);
      for (const auto& [staging, given] : given_) {
        if (path.size() > staging.size() && path.compare(0, staging.size(), staging) == 0 &&
            path[staging.size()] == '/') {
          return shown(given + as_committed(path.substr(staging.size() + 1)), 200);
        }
      }
    }
    // A module that links its own copy of this registry (the frames plugin) has none of the
    // program's staging folders in it: a staging folder is then known by its name and manifest.
    fs::path folder;
    for (const fs::path& part : file) {
      folder /= part;
      if (folder == file) break;
      if (const std::optional<std::string> output = output_path_of_staging_folder(folder)) {
        return shown(*output + as_committed(file.lexically_relative(folder)), 200);
      }
    }
    return shown(path, 200);
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> given_;
};

StagingFolders& staging_folders() {
  static StagingFolders folders;
  return folders;
}

// Why the system refused to write `file` (`No space left on device`), naming the file as the
// user will find it.
std::string write_refusal(const fs::path& file, int error) {
  return staging_folders().shown_file(file) + ": cannot write the file: " + std::strerror(error);
}

// A write refused in the middle of the work, into a folder that could be written at the start
// (a full disk, a quota, an I/O error): not bad input, and not a fault of wmr's.
ExternalFailure write_failure(const fs::path& file, int error) {
  return ExternalFailure(write_refusal(file, error));
}

// Whether the process whose pid a staging folder's name holds (`<stem>.wmr-tmp-<pid>-<n>`)
// still runs. It may be between creating that folder and locking it.
bool staging_owner_runs(const std::string& name) {
  const std::size_t start = name.rfind(kStagingInfix);
  if (start == std::string::npos) return true;
  const std::string rest = name.substr(start + kStagingInfix.size());
  const long pid = std::strtol(rest.c_str(), nullptr, 10);
  if (pid <= 0 || pid > INT_MAX) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// A run killed between creating its staging folder and writing the manifest's bytes leaves
// the folder empty, or holding an empty manifest. Removing that loses nothing; a folder with
// anything else in it, or whose process still runs (it may not have locked it yet), is left
// alone.
void remove_if_killed_before_its_manifest(const fs::path& dir) {
  if (staging_owner_runs(dir.filename().string())) return;
  std::error_code ec;
  const fs::path manifest = dir / kManifestName;
  if (fs::is_regular_file(fs::symlink_status(manifest, ec)) && fs::file_size(manifest, ec) == 0 &&
      !ec) {
    fs::directory_iterator it(dir, ec);
    if (ec || std::next(it) != fs::directory_iterator()) return;
    fs::remove(manifest, ec);
  }
  fs::remove(dir, ec);  // only if empty
}

// Whether `dir`, a staging-named folder beside `final_dir` whose manifest says `complete`, was
// left there by a wmr run killed (SIGKILL) in the middle of its commit, and holds only what wmr
// wrote: its process is gone; it is either the run's own staging folder, waiting for the lock
// of the parent folder (its manifest names it as the folder it was built in), or the output
// that the run's commit replaced, moved aside and being checked before it is deleted (the
// manifest now in `final_dir` names it); and every entry in it is listed in its manifest, with
// its size and content hash. A folder of the user's that merely has such a name, or with a file
// of theirs inside, or whose process still runs (it may be checking it right now), stays.
bool left_by_a_killed_commit(const fs::path& dir, const Manifest& manifest,
                             const fs::path& final_dir, const StopToken& stop) {
  const std::string name = dir.filename().string();
  if (staging_owner_runs(name)) return false;
  std::error_code ec;
  // A commit without an atomic exchange, killed between its two renames, leaves no final
  // folder, the new output here and the old one at the name it was moved to: both stay, for
  // the user to choose from.
  if (!manifest.aside.empty() && !fs::exists(fs::symlink_status(final_dir, ec)) &&
      fs::exists(fs::symlink_status(dir.parent_path() / manifest.aside, ec))) {
    return false;
  }
  bool ours = manifest.staging == name;
  if (!ours) {
    const std::optional<Manifest> replacing = read_manifest(final_dir, &stop);
    ours = replacing && replacing->state == ManifestState::kComplete &&
           (replacing->staging == name || replacing->aside == name);
  }
  return ours && refusal_of(dir, name, &stop).empty();
}

// Removes the staging folders of `final_dir` whose process is gone: no lock held on them, and
// a manifest that marks them as staged or being discarded by wmr, or nothing in them at all,
// or a complete one left by a commit that was killed (left_by_a_killed_commit).
void remove_stale_staging(const fs::path& final_dir, const StopToken& stop) {
  // Exclusive, as a commit holds it from its swap until the output it replaced is removed:
  // that output is unlocked meanwhile, and its owner may run where kill() cannot see it (in
  // another pid namespace, or on another host sharing the folder).
  const FileDescriptor parent_lock(open_directory(final_dir.parent_path()));
  lock_folder(parent_lock.get(), LOCK_EX, &stop);
  std::error_code ec;
  const std::string prefix =
      staging_stem(final_dir.filename().string()) + std::string(kStagingInfix);
  fs::directory_iterator it(final_dir.parent_path(), ec);
  std::size_t seen = 0;
  for (; !ec && it != fs::directory_iterator() && ++seen <= kMaxOutputEntries; it.increment(ec)) {
    const fs::path candidate = it->path();
    // wmr never mounts anything: a mount point is not its staging folder, whatever its name.
    if (!is_staging_name(candidate.filename().string(), prefix) || is_mount_point(candidate)) {
      continue;
    }
    const FileDescriptor lock(open_directory(candidate));
    if (lock.get() < 0 || ::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) continue;
    const std::optional<Manifest> manifest = read_manifest(candidate, &stop);
    if (manifest && manifest->state != ManifestState::kComplete) {
      remove_with_manifest_last(candidate, &stop);
    } else if (!manifest) {
      remove_if_killed_before_its_manifest(candidate);
    } else if (left_by_a_killed_commit(candidate, *manifest, final_dir, stop)) {
      // Marked first, so that a removal cut short is finished by the next run even once the
      // final folder no longer names this one.
      mark_discarding(candidate, manifest->command);
      remove_with_manifest_last(candidate, &stop);
    }
    // What a stop cut short keeps its manifest, for the run after to finish.
    stop.throw_if_stopped();
  }
}

// Unique within the process and across processes, so concurrent runs never share a folder.
fs::path staging_path_for(const fs::path& final_dir) {
  static std::atomic<unsigned> counter{0};
  return final_dir.parent_path() /
         (staging_stem(final_dir.filename().string()) + std::string(kStagingInfix) +
          std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

// The absolute path of `given`, with `..` resolved through the file system as the kernel would
// (so `link/../x` is beside what `link` points to), and its last component kept as written.
fs::path output_path(const fs::path& given, std::error_code& ec) {
  fs::path path = fs::absolute(given, ec);
  if (ec) return {};
  path = path.lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  const fs::path name = path.filename();
  if (name.empty() || name == "." || name == "..") return fs::weakly_canonical(path, ec);
  return fs::weakly_canonical(path.parent_path(), ec) / name;
}

// The manifest's entries for the staging folder `dir`: every folder, and every file with its
// size and content hash. Anything else (a link, a FIFO) wmr does not write, and cannot list:
// it throws InputError.
nlohmann::json list_entries(const fs::path& dir, std::string_view shown_dir,
                            const StopToken* stop) {
  nlohmann::json entries = nlohmann::json::array();
  const std::string problem =
      walk(dir, shown_dir, stop, [&](const std::string& relative, const fs::directory_entry& e) {
        if (relative == kManifestName) return std::string();
        std::error_code ec;
        const fs::file_status type = e.symlink_status(ec);
        nlohmann::json entry{{"path", relative}};
        if (fs::is_directory(type)) {
          entry["type"] = "dir";
        } else {
          std::optional<std::string> hash;
          if (fs::is_regular_file(type)) {
            hash = written_hash(e.path());
            if (!hash) hash = content_hash(e.path(), stop);
          }
          if (!hash) {
            return staging_folders().shown_file(e.path()) +
                   ": cannot be listed in the output's manifest: it is not a regular file that "
                   "can be read";
          }
          entry["type"] = "file";
          entry["size"] = e.file_size(ec);
          entry["hash"] = *hash;
        }
        entries.push_back(std::move(entry));
        return std::string();
      });
  if (!problem.empty()) throw InputError(problem);
  return entries;
}

}  // namespace

std::string replacement_refusal(const fs::path& dir, std::string_view shown_dir) {
  return refusal_of(dir, shown_dir, nullptr);
}

StagedDirectory::StagedDirectory(const fs::path& final_dir, std::string command, StopToken stop)
    : shown_final_(shown(final_dir.string(), 200)), command_(std::move(command)), stop_(stop) {
  // Checked before any work: the commit's rename would fail only after the whole run.
  for (const fs::path& part : final_dir) {
    if (part.string().size() > NAME_MAX) {
      throw InputError(shown_final_ + ": the output path holds a name of " +
                       std::to_string(part.string().size()) + " bytes (\"" + shown(part.string()) +
                       "\"); the limit is " + std::to_string(NAME_MAX));
    }
  }
  std::error_code ec;
  final_ = output_path(final_dir, ec);
  if (ec) throw InputError(shown_final_ + ": cannot resolve the output path: " + ec.message());
  check_room("");
  if (final_ == final_.root_path()) {
    throw InputError(shown_final_ + ": the root folder cannot be an output folder");
  }
  // Replacing the working folder (or one that holds it) would pull it from under the shell.
  const fs::path working = fs::weakly_canonical(fs::current_path(ec), ec);
  if (!ec && !working.lexically_relative(final_).empty() &&
      *working.lexically_relative(final_).begin() != "..") {
    throw InputError(shown_final_ +
                     ": the output folder is the working folder or holds it; choose another "
                     "--out, or run wmr from elsewhere");
  }
  {
    // Shared: a concurrent commit must not swap the folder while it is being checked.
    const FileDescriptor parent_lock(open_directory(final_.parent_path()));
    lock_folder(parent_lock.get(), LOCK_SH, &stop_);
    if (const std::string refusal = refusal_of(final_, shown_final_, &stop_); !refusal.empty()) {
      // A check that a signal cut short is no refusal: the signal is what the user asked for.
      stop_.throw_if_stopped();
      throw InputError(refusal);
    }
  }
  // Parent folders made here are removed again if the output is never committed.
  for (fs::path p = final_.parent_path(); !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    created_parent_ = p;
  }
  try {
    fs::create_directories(final_.parent_path(), ec);
    if (ec) {
      throw InputError(shown_final_ + ": cannot create the output directory: " + ec.message());
    }
    remove_stale_staging(final_, stop_);
    staging_ = staging_path_for(final_);
    staging_folders().add(staging_, final_dir);
    if (!fs::create_directory(staging_, ec) || ec) {
      throw InputError(shown_final_ + ": cannot create the output directory: " +
                       (ec ? ec.message() : std::string("it exists")));
    }
    // Lock before the manifest exists, so that no other process can see it as stale.
    staging_lock_ = FileDescriptor(open_directory(staging_));
    if (!staging_lock_.valid()) {
      const int error = errno;
      throw InputError(shown_final_ +
                       ": cannot open the output directory: " + std::strerror(error));
    }
    ::flock(staging_lock_.get(), LOCK_EX | LOCK_NB);
    keep_owner_and_mode();
    const std::string manifest(kManifestName);
    // Before any work, a folder that cannot be written is still about the --out given.
    if (!write_new_file(staging_lock_.get(), manifest.c_str(),
                        manifest_text(command_, nlohmann::json::array(), ManifestState::kStaging,
                                      {}, {}, without_final_slashes(final_dir)))) {
      const int error = errno;
      throw InputError(write_refusal(staging_ / manifest, error));
    }
  } catch (...) {
    discard();
    staging_lock_.reset();
    staging_folders().remove(staging_);
    throw;
  }
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) discard();
  staging_lock_.reset();
  staging_folders().remove(staging_);
}

void StagedDirectory::discard() {
  if (!staging_.empty()) remove_with_manifest_last(staging_);
  // The parents made for this output, deepest first, as long as they are empty.
  std::error_code ec;
  if (created_parent_.empty()) return;
  for (fs::path p = final_.parent_path(); p.string().size() >= created_parent_.string().size();
       p = p.parent_path()) {
    if (!fs::remove(p, ec)) break;
  }
}

void StagedDirectory::keep_owner_and_mode() const {
  // A folder the user made (private, setgid, another owner) keeps what they gave it when its
  // content is replaced; the new files inherit its group as they would have.
  struct stat old {};
  if (::lstat(final_.c_str(), &old) != 0 || !S_ISDIR(old.st_mode)) return;
  if (::geteuid() == 0) {
    (void)::chown(staging_.c_str(), old.st_uid, old.st_gid);
  } else if (old.st_gid != ::getegid()) {
    (void)::chown(staging_.c_str(), static_cast<uid_t>(-1), old.st_gid);
  }
  ::chmod(staging_.c_str(), old.st_mode & 07777);
}

bool StagedDirectory::would_replace() const {
  std::error_code ec;
  return fs::exists(fs::symlink_status(final_, ec)) && !fs::is_empty(final_, ec);
}

void StagedDirectory::check_room(std::string_view relative) const {
  // Before the staging folder is named, the longest name it may get.
  const std::size_t staging =
      staging_.empty() ? final_.parent_path().string().size() + 1 +
                             staging_stem(final_.filename().string()).size() + kLongestStagingSuffix
                       : staging_.string().size();
  if (staging + 1 + relative.size() >= PATH_MAX ||
      final_.string().size() + 1 + relative.size() >= PATH_MAX) {
    throw InputError(shown_final_ + ": the output path is too long" +
                     (relative.empty() ? "" : " for " + shown(relative)) + " (the limit is " +
                     std::to_string(PATH_MAX - 1) + " bytes)");
  }
}

void StagedDirectory::commit(bool after_interrupt) {
  if (committed_) throw std::logic_error("StagedDirectory committed twice");
  const StopToken* stop = after_interrupt ? nullptr : &stop_;
  const nlohmann::json entries = list_entries(staging_, shown_final_, stop);
  // Where the previous output goes without an atomic exchange; named now, so that the manifest
  // can name it, with the staging folder, for a run that finds either left by a SIGKILL.
  const fs::path aside = staging_path_for(final_);
  if (!replace_manifest(
          staging_lock_.get(),
          manifest_text(command_, entries, ManifestState::kComplete, staging_, aside))) {
    const int error = errno;
    throw write_failure(staging_ / kManifestName, error);
  }

  // Concurrent commits into one folder take turns; the lock goes with the descriptor.
  const FileDescriptor parent_lock(open_directory(final_.parent_path()));
  lock_folder(parent_lock.get(), LOCK_EX, stop);
  for (int attempt = 0;; ++attempt) {
    if (const std::string refusal = refusal_of(final_, shown_final_, stop); !refusal.empty()) {
      if (stop) stop->throw_if_stopped();
      throw InputError(refusal);
    }
    std::error_code ec;
    int error = 0;
    if (!fs::exists(fs::symlink_status(final_, ec))) {
      if (rename2(staging_, final_, RENAME_NOREPLACE)) break;
      error = errno;
      // No RENAME_NOREPLACE on this file system: under the lock, a plain rename does it.
      if (error == EINVAL) {
        if (::rename(staging_.c_str(), final_.c_str()) == 0) break;
        error = errno;
      }
    } else {
      if (rename2(staging_, final_, RENAME_EXCHANGE)) {
        discard_previous(staging_, stop);
        break;
      }
      error = errno;
      if (error == EINVAL || error == ENOSYS) {
        // No atomic exchange here: move the old output aside (under a staging name, so that a
        // crash leaves it for the stale-folder cleanup), then the new one in.
        if (::rename(final_.c_str(), aside.c_str()) == 0) {
          if (::rename(staging_.c_str(), final_.c_str()) == 0) {
            discard_previous(aside, stop);
            break;
          }
          error = errno;
          ::rename(aside.c_str(), final_.c_str());
        } else {
          error = errno;
        }
      }
    }
    // Another process put a folder there between the check and the rename: check again.
    if ((error == EEXIST || error == ENOTEMPTY || error == ENOENT) && attempt < 3) continue;
    throw InputError(shown_final_ + ": cannot move the output into place: " + std::strerror(error));
  }
  committed_ = true;
}

void StagedDirectory::discard_previous(const fs::path& previous, const StopToken* stop) {
  // The previous output now sits at `previous`. It is checked once more, and put back if
  // something not wmr's appeared in it since the check under the lock; otherwise it is marked
  // as being discarded, then removed. The new output stands once swapped in, so a stop (which
  // a large previous output would otherwise keep waiting for seconds) ends the check or the
  // removal and leaves the folder to the next run's cleanup; left unmarked by a check cut
  // short, it is checked whole before it is removed, as the output a killed commit replaced is.
  std::string late;
  try {
    late = refusal_of(previous, shown_final_, stop);
  } catch (const Interrupted& e) {
    committed_ = true;
    throw left_for_the_next_run(e.signal(), previous);
  }
  if (!late.empty()) {
    // The old output goes back in place, and the new one to its staging name to be discarded;
    // where that cannot be done, both are kept rather than lose what appeared.
    const bool put_back = rename2(previous, final_, RENAME_EXCHANGE) ||
                          (::rename(final_.c_str(), staging_.c_str()) == 0 &&
                           ::rename(previous.c_str(), final_.c_str()) == 0);
    committed_ = !put_back;
    throw InputError(late);
  }
  committed_ = true;
  mark_discarding(previous, command_);
  if (!remove_with_manifest_last(previous, stop) && stop && stop->stop_requested()) {
    throw left_for_the_next_run(stop->signal(), previous);
  }
}

InterruptedAfterCommit StagedDirectory::left_for_the_next_run(int signal,
                                                              const fs::path& previous) const {
  return InterruptedAfterCommit(
      signal, std::string(Interrupted(signal).what()) + " once the new output was in place: " +
                  shown_final_ + " holds it, and the output it replaced, left beside it as " +
                  shown(previous.filename().string()) + ", will be removed by the next run into " +
                  shown_final_);
}

FileWriter::FileWriter(const fs::path& file, const StopToken& stop) : file_(file), stop_(stop) {
  // Non-blocking, so that the open of a FIFO without a reader fails (ENXIO) instead of waiting
  // in a call that only a signal taken by this very thread would end: it is retried, with a
  // look at the stop, every kStopPollMs. Writes wait for room in the same way (write_all).
  for (;;) {
    stop_.throw_if_stopped();
    fd_ = FileDescriptor(
        ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0666));
    if (fd_.valid()) return;
    const int error = errno;
    struct stat named {};
    const bool fifo_without_reader =
        error == ENXIO && ::stat(file.c_str(), &named) == 0 && S_ISFIFO(named.st_mode);
    if (!fifo_without_reader && error != EINTR) throw failure(error);
    std::this_thread::sleep_for(std::chrono::milliseconds(kStopPollMs));
  }
}

ExternalFailure FileWriter::failure(int error) const { return write_failure(file_, error); }

std::string shown_output_path(const fs::path& path) { return staging_folders().shown_file(path); }

void make_output_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::create_directory(dir, ec) || ec) {
    throw ExternalFailure(shown_output_path(dir) + ": cannot create the folder: " +
                          (ec ? ec.message() : std::string("it exists already")));
  }
}

std::string full_disk_note(const fs::path& path) {
  // The file itself may be gone (removed for being cut short): its nearest folder that is there.
  for (fs::path at = path; !at.empty(); at = at.parent_path()) {
    struct statvfs room {};
    if (::statvfs(at.c_str(), &room) == 0) {
      if (room.f_bavail == 0) return "the disk holding it has no room left";
      if (room.f_files != 0 && room.f_favail == 0) {
        return "the disk holding it has no room left for another file (no free inodes)";
      }
      return "";
    }
    if (at == at.parent_path()) break;
  }
  return "";
}

void FileWriter::write(std::string_view bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    if (written_ % kWriteChunkBytes == 0 && written_ > 0) stop_.throw_if_stopped();
    const std::size_t chunk =
        std::min(kWriteChunkBytes - written_ % kWriteChunkBytes, bytes.size() - done);
    if (!write_all(fd_.get(), bytes.substr(done, chunk), stop_)) throw failure(errno);
    hasher_.add(bytes.substr(done, chunk));
    done += chunk;
    written_ += chunk;
  }
}

void FileWriter::close() {
  // Recorded for the manifest before the close: a close that fails leaves a file that the
  // record no longer matches (its times change when it is removed or rewritten).
  remember_written_hash(fd_.get(), hasher_.finish());
  if (::close(fd_.release()) != 0) throw failure(errno);
}

void write_file(const fs::path& file, std::string_view content, const StopToken& stop) {
  FileWriter out(file, stop);
  out.write(content);
  out.close();
}

}  // namespace wmr
