#include "output/manifest.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "core/file_descriptor.hpp"
#include "core/read_file.hpp"
#include "output/folder_ops.hpp"
#include "output/output_dir.hpp"

namespace fs = std::filesystem;

namespace wmr::manifest {

namespace {

// A manifest lists at most kMaxOutputEntries entries of about 100 bytes each.
constexpr std::uintmax_t kMaxManifestBytes = 256u << 20;

constexpr int kManifestVersion = 1;

// Where a new manifest is written before it is renamed over the old one.
constexpr const char* kManifestDraftName = ".wmr-manifest.json.new";

}  // namespace

using folder_ops::may_hold_a_mount_point;
using folder_ops::open_directory;
using folder_ops::remove_tree;
using folder_ops::write_new_file;

std::string manifest_text(const std::string& command, const nlohmann::json& entries,
                          ManifestState state, const fs::path& staging, const fs::path& aside,
                          const std::string& output) {
  nlohmann::json manifest;
  manifest["wmr_output"] = kManifestVersion;
  manifest["command"] = command;
  manifest["state"] = state == ManifestState::kStaging      ? "staging"
                      : state == ManifestState::kDiscarding ? "discarding"
                                                            : "complete";
  if (!staging.empty()) manifest["staging"] = staging.filename().string();
  if (!aside.empty()) manifest["aside"] = aside.filename().string();
  if (!output.empty()) manifest["output"] = output;
  manifest["entries"] = entries;
  return manifest.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::optional<Manifest> read_manifest(const fs::path& dir, const StopToken* stop) {
  std::string text;
  try {
    text = read_text_file(dir / kManifestName, kMaxManifestBytes, FinalLink::refuse,
                          stop ? *stop : StopToken{});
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
                                   {"aside", &manifest.aside},
                                   {"output", &manifest.output}}) {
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

bool replace_manifest(int dir_fd, std::string_view text) {
  if (!write_new_file(dir_fd, kManifestDraftName, text)) return false;
  const std::string name(kManifestName);
  if (::renameat(dir_fd, kManifestDraftName, dir_fd, name.c_str()) == 0) return true;
  const int error = errno;
  ::unlinkat(dir_fd, kManifestDraftName, 0);
  errno = error;
  return false;
}

void mark_discarding(const fs::path& dir, const std::string& command) {
  const FileDescriptor folder(open_directory(dir));
  if (folder.get() < 0) return;
  replace_manifest(folder.get(),
                   manifest_text(command, nlohmann::json::array(), ManifestState::kDiscarding));
}

bool remove_with_manifest_last(const fs::path& dir, const StopToken* stop) {
  if (may_hold_a_mount_point(dir, stop)) return false;
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    if (it->path().filename() != kManifestName && !remove_tree(it->path(), stop, removed)) {
      return false;
    }
  }
  fs::remove_all(dir, ec);
  return !fs::exists(fs::symlink_status(dir, ec));
}

}  // namespace wmr::manifest
