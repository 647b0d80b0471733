#include "output/output_dir.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// A manifest lists at most kMaxOutputEntries entries of about 100 bytes each.
constexpr std::uintmax_t kMaxManifestBytes = 256u << 20;

constexpr int kManifestVersion = 1;

// The infix of staging folders: `DIR.wmr-tmp-<pid>-<n>`. "wmr" in it keeps a user's own
// folder (`results.tmp-2024-06`) from ever looking like one.
constexpr std::string_view kStagingInfix = ".wmr-tmp-";

enum class ManifestState { kStaging, kComplete, kDiscarding };

struct ListedEntry {
  bool directory = false;
  std::uintmax_t size = 0;  // [bytes], files only
  std::string hash;         // of the content, files only
};

struct Manifest {
  ManifestState state = ManifestState::kComplete;
  std::map<std::string, ListedEntry> entries;
  std::string command;
  // The names, beside the final folder, of the staging folder this output was built in and of
  // the one the output it replaced was moved to (they are one when the folders were swapped);
  // empty in manifests of wmr versions before they were recorded.
  std::string staging;
  std::string aside;
};

// Closes a file descriptor when it goes out of scope.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

// A directory opened without following a final symbolic link, for flock().
int open_directory(const fs::path& dir) {
  return ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
}

// The walks below stop for Ctrl-C through `stop`, a null pointer meaning never. After the
// folders have been swapped they must not: the swap is finished (or undone) first.

// A 64-bit hash of the file's bytes, in hex; empty if it cannot be read. It mixes eight bytes
// at a time (multiply and xor-shift, as in splitmix64), with the length, so a megabyte takes
// well under a millisecond. It guards against edits, not against forgery: a user who forges a
// manifest can have wmr delete their file.
std::string content_hash(const fs::path& file, const StopToken* stop) {
  const FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  if (fd.get() < 0) return "";
  const auto mix = [](std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  };
  std::uint64_t hash = 0x9e3779b97f4a7c15ull;
  std::uint64_t length = 0;
  // 16 KiB: the stack pages a larger buffer touches cost more page faults (tens of
  // microseconds each on a virtual machine) than the extra reads cost.
  std::array<unsigned char, 1 << 14> buffer{};
  std::size_t blocks = 0;
  while (true) {
    ssize_t got = 0;
    // Fill the buffer whole, so that words never straddle two reads.
    while (got < static_cast<ssize_t>(buffer.size())) {
      const ssize_t part = ::read(fd.get(), buffer.data() + got, buffer.size() - got);
      if (part < 0 && errno == EINTR) continue;
      if (part < 0) return "";
      if (part == 0) break;
      got += part;
    }
    if (got == 0) break;
    length += static_cast<std::uint64_t>(got);
    const auto bytes = static_cast<std::size_t>(got);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, buffer.data() + i, 8);
      hash = mix(hash ^ word);
    }
    if (i < bytes) {
      std::uint64_t word = 0;
      std::memcpy(&word, buffer.data() + i, bytes - i);
      hash = mix(hash ^ word);
    }
    if (got < static_cast<ssize_t>(buffer.size())) break;
    if (++blocks % 256 == 0 && stop) stop->throw_if_stopped();  // every 4 MiB
  }
  hash = mix(hash ^ length);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

// Every entry below `dir` (not following links), relative to it, with at most
// kMaxOutputEntries of them. Calls `visit(relative path, entry)` for each; stops at the first
// non-empty string `visit` returns and returns it.
template <class Visit>
std::string walk(const fs::path& dir, std::string_view shown_dir, const StopToken* stop,
                 Visit visit) {
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec);
  std::size_t count = 0;
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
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

std::string manifest_text(const std::string& command, const nlohmann::json& entries,
                          ManifestState state, const fs::path& staging = {},
                          const fs::path& aside = {}) {
  nlohmann::json manifest;
  manifest["wmr_output"] = kManifestVersion;
  manifest["command"] = command;
  manifest["state"] = state == ManifestState::kStaging      ? "staging"
                      : state == ManifestState::kDiscarding ? "discarding"
                                                            : "complete";
  if (!staging.empty()) manifest["staging"] = staging.filename().string();
  if (!aside.empty()) manifest["aside"] = aside.filename().string();
  manifest["entries"] = entries;
  return manifest.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// The manifest of `dir`, or nothing if it has none, or one that does not read as wmr's.
std::optional<Manifest> read_manifest(const fs::path& dir) {
  std::error_code ec;
  const fs::path file = dir / kManifestName;
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return std::nullopt;
  std::string text;
  try {
    text = read_text_file(file, kMaxManifestBytes);
  } catch (const InputError&) {
    return std::nullopt;
  }
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  // Every member is checked for its type before it is read: a malformed manifest is simply
  // not wmr's.
  const auto member = [&](const nlohmann::json& object, const char* key) -> const nlohmann::json* {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  };
  if (!json.is_object()) return std::nullopt;
  const nlohmann::json* version = member(json, "wmr_output");
  const nlohmann::json* state = member(json, "state");
  const nlohmann::json* entries = member(json, "entries");
  if (!version || !version->is_number_integer() || *version != kManifestVersion || !state ||
      !state->is_string() || !entries || !entries->is_array()) {
    return std::nullopt;
  }
  Manifest manifest;
  // Optional members: the folder names are read only when they are strings.
  for (const auto& [key, field] : {std::pair{"command", &manifest.command},
                                   {"staging", &manifest.staging},
                                   {"aside", &manifest.aside}}) {
    const nlohmann::json* value = member(json, key);
    if (value && value->is_string()) *field = value->get<std::string>();
  }
  const std::string& name = state->get_ref<const std::string&>();
  if (name == "staging") {
    manifest.state = ManifestState::kStaging;
  } else if (name == "discarding") {
    manifest.state = ManifestState::kDiscarding;
  } else if (name != "complete") {
    return std::nullopt;
  }
  for (const nlohmann::json& e : *entries) {
    if (!e.is_object()) return std::nullopt;
    const nlohmann::json* path = member(e, "path");
    const nlohmann::json* type = member(e, "type");
    if (!path || !path->is_string() || !type || !type->is_string()) return std::nullopt;
    ListedEntry listed;
    listed.directory = *type == "dir";
    if (!listed.directory) {
      const nlohmann::json* size = member(e, "size");
      const nlohmann::json* hash = member(e, "hash");
      if (*type != "file" || !size || !size->is_number_unsigned() || !hash || !hash->is_string()) {
        return std::nullopt;
      }
      listed.size = size->get<std::uintmax_t>();
      listed.hash = hash->get<std::string>();
    }
    manifest.entries[path->get<std::string>()] = std::move(listed);
  }
  return manifest;
}

std::string refusal_of(const fs::path& dir, std::string_view shown_dir, const StopToken* stop) {
  std::error_code ec;
  const std::string name(shown_dir);
  const auto status = fs::symlink_status(dir, ec);
  if (!fs::exists(status)) return "";
  if (fs::is_symlink(status)) {
    return name + ": the output folder is a symbolic link; give the folder it points to";
  }
  if (!fs::is_directory(status)) return name + ": output path exists and is not a directory";
  const bool empty = fs::is_empty(dir, ec);
  if (ec) return name + ": cannot read the output folder: " + ec.message();
  if (empty) return "";
  const std::optional<Manifest> manifest = read_manifest(dir);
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
    if (listed->second.directory != fs::is_directory(type)) {
      return refusing + shown(relative) + " is not what wmr wrote there";
    }
    if (!listed->second.directory && (entry.file_size(e) != listed->second.size ||
                                      content_hash(entry.path(), stop) != listed->second.hash)) {
      return refusing + shown(relative) + " was changed after wmr wrote it";
    }
    return std::string();
  });
}

// Marks the wmr folder `dir` as being discarded, so that a removal cut short is finished by
// the next run. The manifest is rewritten in place without following a symbolic link, which
// a hostile folder could have put there since it was read.
void mark_discarding(const fs::path& dir, const std::string& command) {
  const FileDescriptor fd(
      ::open((dir / kManifestName).c_str(), O_WRONLY | O_TRUNC | O_NOFOLLOW | O_CLOEXEC));
  if (fd.get() < 0) return;
  write_all(fd.get(), manifest_text(command, nlohmann::json::array(), ManifestState::kDiscarding));
}

// Removes a folder of wmr's with its manifest last, so that a removal cut short by SIGKILL
// still leaves the manifest that lets the next run finish it.
void remove_with_manifest_last(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    if (it->path().filename() != kManifestName) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
  fs::remove_all(dir, ec);
}

// Whether `name` is `<final>.wmr-tmp-<pid>-<n>`: the name of a staging folder for `final_name`.
bool is_staging_name(const std::string& name, const std::string& final_name) {
  const std::string prefix = final_name + std::string(kStagingInfix);
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return false;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i != dash && (rest[i] < '0' || rest[i] > '9')) return false;
  }
  return true;
}

// Whether the process whose pid a staging folder's name holds (`<final>.wmr-tmp-<pid>-<n>`)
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
    const std::optional<Manifest> replacing = read_manifest(final_dir);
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
  if (parent_lock.get() >= 0) ::flock(parent_lock.get(), LOCK_EX);
  std::error_code ec;
  const std::string final_name = final_dir.filename().string();
  fs::directory_iterator it(final_dir.parent_path(), ec);
  std::size_t seen = 0;
  for (; !ec && it != fs::directory_iterator() && ++seen <= kMaxOutputEntries; it.increment(ec)) {
    const fs::path candidate = it->path();
    if (!is_staging_name(candidate.filename().string(), final_name)) continue;
    const FileDescriptor lock(open_directory(candidate));
    if (lock.get() < 0 || ::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) continue;
    const std::optional<Manifest> manifest = read_manifest(candidate);
    if (manifest && manifest->state != ManifestState::kComplete) {
      remove_with_manifest_last(candidate);
    } else if (!manifest) {
      remove_if_killed_before_its_manifest(candidate);
    } else if (left_by_a_killed_commit(candidate, *manifest, final_dir, stop)) {
      // Marked first, so that a removal cut short is finished by the next run even once the
      // final folder no longer names this one.
      mark_discarding(candidate, manifest->command);
      remove_with_manifest_last(candidate);
    }
  }
}

// Unique within the process and across processes, so concurrent runs never share a folder.
fs::path staging_path_for(const fs::path& final_dir) {
  static std::atomic<unsigned> counter{0};
  fs::path staging = final_dir;
  staging +=
      std::string(kStagingInfix) + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return staging;
}

bool rename2(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0;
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

}  // namespace

std::string replacement_refusal(const fs::path& dir, std::string_view shown_dir) {
  return refusal_of(dir, shown_dir, nullptr);
}

StagedDirectory::StagedDirectory(const fs::path& final_dir, std::string command, StopToken stop)
    : shown_final_(shown(final_dir.string(), 200)), command_(std::move(command)), stop_(stop) {
  std::error_code ec;
  final_ = output_path(final_dir, ec);
  if (ec) throw InputError(shown_final_ + ": cannot resolve the output path: " + ec.message());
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
    if (parent_lock.get() >= 0) ::flock(parent_lock.get(), LOCK_SH);
    if (const std::string refusal = refusal_of(final_, shown_final_, &stop_); !refusal.empty()) {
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
    if (!fs::create_directory(staging_, ec) || ec) {
      throw InputError(shown_final_ + ": cannot create the output directory: " +
                       (ec ? ec.message() : std::string("it exists")));
    }
    // Lock before the manifest exists, so that no other process can see it as stale.
    staging_lock_ = open_directory(staging_);
    if (staging_lock_ >= 0) ::flock(staging_lock_, LOCK_EX | LOCK_NB);
    keep_owner_and_mode();
    write_file(staging_ / kManifestName,
               manifest_text(command_, nlohmann::json::array(), ManifestState::kStaging));
  } catch (...) {
    discard();
    if (staging_lock_ >= 0) ::close(staging_lock_);
    throw;
  }
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) discard();
  if (staging_lock_ >= 0) ::close(staging_lock_);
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
  if (staging_.string().size() + 1 + relative.size() >= PATH_MAX ||
      final_.string().size() + 1 + relative.size() >= PATH_MAX) {
    throw InputError(shown_final_ + ": the output path is too long for " + shown(relative) +
                     " (the limit is " + std::to_string(PATH_MAX - 1) + " bytes)");
  }
}

void StagedDirectory::commit(bool after_interrupt) {
  if (committed_) throw std::logic_error("StagedDirectory committed twice");
  const StopToken* stop = after_interrupt ? nullptr : &stop_;
  nlohmann::json entries = nlohmann::json::array();
  const std::string problem = walk(staging_, shown_final_, stop,
                                   [&](const std::string& relative, const fs::directory_entry& e) {
                                     if (relative == kManifestName) return std::string();
                                     std::error_code ec;
                                     nlohmann::json entry{{"path", relative}};
                                     if (e.is_directory(ec)) {
                                       entry["type"] = "dir";
                                     } else {
                                       entry["type"] = "file";
                                       entry["size"] = e.file_size(ec);
                                       entry["hash"] = content_hash(e.path(), stop);
                                     }
                                     entries.push_back(std::move(entry));
                                     return std::string();
                                   });
  if (!problem.empty()) throw InputError(problem);
  // Where the previous output goes without an atomic exchange; named now, so that the manifest
  // can name it, with the staging folder, for a run that finds either left by a SIGKILL.
  const fs::path aside = staging_path_for(final_);
  write_file(staging_ / kManifestName,
             manifest_text(command_, entries, ManifestState::kComplete, staging_, aside));

  // Concurrent commits into one folder take turns; the lock goes with the descriptor.
  const FileDescriptor parent_lock(open_directory(final_.parent_path()));
  if (parent_lock.get() >= 0) ::flock(parent_lock.get(), LOCK_EX);
  for (int attempt = 0;; ++attempt) {
    if (const std::string refusal = refusal_of(final_, shown_final_, stop); !refusal.empty()) {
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
        discard_previous();
        break;
      }
      error = errno;
      if (error == EINVAL || error == ENOSYS) {
        // No atomic exchange here: move the old output aside (under a staging name, so that a
        // crash leaves it for the stale-folder cleanup), then the new one in.
        if (::rename(final_.c_str(), aside.c_str()) == 0) {
          if (::rename(staging_.c_str(), final_.c_str()) == 0) {
            staging_ = aside;
            discard_previous();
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

void StagedDirectory::discard_previous() {
  // The previous output now sits at the staging path. It is checked once more, without
  // stopping for Ctrl-C (the swap is done), and put back if something not wmr's appeared in it
  // since the check under the lock; otherwise it is marked as being discarded, then removed.
  const std::string late = refusal_of(staging_, shown_final_, nullptr);
  if (!late.empty()) {
    rename2(staging_, final_, RENAME_EXCHANGE);
    throw InputError(late);
  }
  committed_ = true;
  mark_discarding(staging_, command_);
  remove_with_manifest_last(staging_);
}

FileWriter::FileWriter(const fs::path& file, const StopToken& stop) : file_(file), stop_(stop) {
  stop_.throw_if_stopped();
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw failure();
}

FileWriter::~FileWriter() {
  if (fd_ >= 0) ::close(fd_);
}

InputError FileWriter::failure() const {
  return InputError(shown(file_.string(), 200) + ": cannot write the file");
}

void FileWriter::write(std::string_view bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    if (written_ % kWriteChunkBytes == 0 && written_ > 0) stop_.throw_if_stopped();
    const std::size_t chunk =
        std::min(kWriteChunkBytes - written_ % kWriteChunkBytes, bytes.size() - done);
    if (!write_all(fd_, bytes.substr(done, chunk))) throw failure();
    done += chunk;
    written_ += chunk;
  }
}

void FileWriter::close() {
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) throw failure();
}

void write_file(const fs::path& file, std::string_view content, const StopToken& stop) {
  FileWriter out(file, stop);
  out.write(content);
  out.close();
}

}  // namespace wmr
