#include "io/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <system_error>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "io/read_file.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// A manifest lists at most kMaxOutputEntries entries of about 60 bytes each.
constexpr std::uintmax_t kMaxManifestBytes = 256u << 20;

constexpr int kManifestVersion = 1;

struct ListedEntry {
  bool directory = false;
  std::uintmax_t size = 0;  // [bytes], files only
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

// Every entry below `dir` (not following links), relative to it, with at most
// kMaxOutputEntries of them. Calls `visit(relative path, entry)` for each; stops at the first
// non-empty string `visit` returns and returns it.
template <class Visit>
std::string walk(const fs::path& dir, std::string_view shown_dir, Visit visit) {
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec);
  std::size_t count = 0;
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (++count > kMaxOutputEntries) {
      return std::string(shown_dir) + ": holds more than " + std::to_string(kMaxOutputEntries) +
             " entries";
    }
    if (count % 4096 == 0) throw_if_interrupted();
    const std::string relative = it->path().lexically_relative(dir).generic_string();
    std::string problem = visit(relative, *it);
    if (!problem.empty()) return problem;
  }
  if (ec) return std::string(shown_dir) + ": cannot list it: " + ec.message();
  return "";
}

std::string manifest_text(const std::string& command, const nlohmann::json& entries,
                          bool staging) {
  nlohmann::json manifest;
  manifest["wmr_output"] = kManifestVersion;
  manifest["command"] = command;
  manifest["state"] = staging ? "staging" : "complete";
  manifest["entries"] = entries;
  return manifest.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// The manifest of `dir`: nothing if it has none that parses, else its state and entries.
struct Manifest {
  bool staging = false;
  std::map<std::string, ListedEntry> entries;
};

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
  if (json.is_discarded() || !json.is_object() || json.value("wmr_output", 0) != kManifestVersion) {
    return std::nullopt;
  }
  Manifest manifest;
  manifest.staging = json.value("state", "") == "staging";
  const auto entries = json.find("entries");
  if (entries == json.end() || !entries->is_array()) return std::nullopt;
  for (const nlohmann::json& e : *entries) {
    if (!e.is_object() || !e.contains("path") || !e["path"].is_string()) return std::nullopt;
    ListedEntry listed;
    listed.directory = e.value("type", "") == "dir";
    listed.size = e.value("size", std::uintmax_t{0});
    manifest.entries[e["path"].get<std::string>()] = listed;
  }
  return manifest;
}

// Whether `name` is `<final>.tmp-<pid>-<n>`: the name of a staging folder for `final_name`.
bool is_staging_name(const std::string& name, const std::string& final_name) {
  const std::string prefix = final_name + ".tmp-";
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return false;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i != dash && (rest[i] < '0' || rest[i] > '9')) return false;
  }
  return true;
}

// Removes the staging folders of `final_dir` whose process is gone: no lock held on them, and
// a manifest that shows they are wmr's (a staging folder, or an old output moved aside by a
// commit that died before removing it, with nothing in it but what its manifest lists).
void remove_stale_staging(const fs::path& final_dir) {
  std::error_code ec;
  const std::string final_name = final_dir.filename().string();
  fs::directory_iterator it(final_dir.parent_path(), ec);
  std::size_t seen = 0;
  for (; !ec && it != fs::directory_iterator() && ++seen <= kMaxOutputEntries;
       it.increment(ec)) {
    const fs::path candidate = it->path();
    if (!is_staging_name(candidate.filename().string(), final_name)) continue;
    const FileDescriptor lock(open_directory(candidate));
    if (lock.get() < 0 || ::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) continue;
    const std::optional<Manifest> manifest = read_manifest(candidate);
    if (!manifest) continue;
    if (manifest->staging || replacement_refusal(candidate, candidate.string()).empty()) {
      std::error_code ignored;
      fs::remove_all(candidate, ignored);
    }
  }
}

// Unique within the process and across processes, so concurrent runs never share a folder.
fs::path staging_path_for(const fs::path& final_dir) {
  static std::atomic<unsigned> counter{0};
  fs::path staging = final_dir;
  staging += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return staging;
}

bool rename2(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0;
}

}  // namespace

std::string replacement_refusal(const fs::path& dir, std::string_view shown_dir) {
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
           "), so nothing proves it is a wmr output; choose another --out";
  }
  if (manifest->staging) return refusing + "it is an unfinished wmr output";
  return walk(dir, name, [&](const std::string& relative, const fs::directory_entry& entry) {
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
    if (!listed->second.directory && entry.file_size(e) != listed->second.size) {
      return refusing + shown(relative) + " was changed after wmr wrote it";
    }
    return std::string();
  });
}

StagedDirectory::StagedDirectory(fs::path final_dir, std::string command)
    : shown_final_(shown(final_dir.string(), 200)), command_(std::move(command)) {
  std::error_code ec;
  final_ = fs::absolute(final_dir, ec).lexically_normal();
  if (ec) throw InputError(shown_final_ + ": cannot resolve the output path: " + ec.message());
  if (!final_.has_filename()) final_ = final_.parent_path();
  if (final_ == final_.root_path()) {
    throw InputError(shown_final_ + ": the root folder cannot be an output folder");
  }
  {
    // Shared: a concurrent commit must not swap the folder while it is being checked.
    const FileDescriptor parent_lock(open_directory(final_.parent_path()));
    if (parent_lock.get() >= 0) ::flock(parent_lock.get(), LOCK_SH);
    if (const std::string refusal = replacement_refusal(final_, shown_final_); !refusal.empty()) {
      throw InputError(refusal);
    }
  }
  fs::create_directories(final_.parent_path(), ec);
  if (ec) {
    throw InputError(shown_final_ + ": cannot create the output directory: " + ec.message());
  }
  remove_stale_staging(final_);
  staging_ = staging_path_for(final_);
  if (!fs::create_directory(staging_, ec) || ec) {
    throw InputError(shown_final_ + ": cannot create the output directory: " +
                     (ec ? ec.message() : std::string("it exists")));
  }
  // Lock before the manifest exists, so that no other process can see it as stale.
  staging_lock_ = open_directory(staging_);
  if (staging_lock_ >= 0) ::flock(staging_lock_, LOCK_EX | LOCK_NB);
  write_file(staging_ / kManifestName, manifest_text(command_, nlohmann::json::array(), true));
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  if (staging_lock_ >= 0) ::close(staging_lock_);
}

bool StagedDirectory::would_replace() const {
  std::error_code ec;
  return fs::exists(fs::symlink_status(final_, ec)) && !fs::is_empty(final_, ec);
}

void StagedDirectory::commit() {
  if (committed_) throw std::logic_error("StagedDirectory committed twice");
  nlohmann::json entries = nlohmann::json::array();
  const std::string problem =
      walk(staging_, shown_final_, [&](const std::string& relative, const fs::directory_entry& e) {
        if (relative == kManifestName) return std::string();
        std::error_code ec;
        nlohmann::json entry{{"path", relative}};
        if (e.is_directory(ec)) {
          entry["type"] = "dir";
        } else {
          entry["type"] = "file";
          entry["size"] = e.file_size(ec);
        }
        entries.push_back(std::move(entry));
        return std::string();
      });
  if (!problem.empty()) throw InputError(problem);
  write_file(staging_ / kManifestName, manifest_text(command_, entries, false));

  // Concurrent commits into one folder take turns; the lock goes with the descriptor.
  const FileDescriptor parent_lock(open_directory(final_.parent_path()));
  if (parent_lock.get() >= 0) ::flock(parent_lock.get(), LOCK_EX);
  for (int attempt = 0;; ++attempt) {
    if (const std::string refusal = replacement_refusal(final_, shown_final_); !refusal.empty()) {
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
        // The previous output now sits at the staging path. Check it once more before
        // removing it, and put it back if something not wmr's appeared in it meanwhile.
        const std::string late = replacement_refusal(staging_, shown_final_);
        if (!late.empty()) {
          rename2(staging_, final_, RENAME_EXCHANGE);
          throw InputError(late);
        }
        fs::remove_all(staging_, ec);
        break;
      }
      error = errno;
      if (error == EINVAL || error == ENOSYS) {
        // No atomic exchange here: move the old output aside (under a staging name, so that a
        // crash leaves it for the stale-folder cleanup), then the new one in.
        const fs::path aside = staging_path_for(final_);
        if (::rename(final_.c_str(), aside.c_str()) == 0) {
          if (::rename(staging_.c_str(), final_.c_str()) == 0) {
            fs::remove_all(aside, ec);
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
    throw InputError(shown_final_ + ": cannot move the output into place: " +
                     std::strerror(error));
  }
  committed_ = true;
}

void write_file(const fs::path& file, std::string_view content) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw InputError(shown(file.string(), 200) + ": cannot write the file");
}

}  // namespace wmr
