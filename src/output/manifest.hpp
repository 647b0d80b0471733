#pragma once

// The manifest of an output folder (.wmr-manifest.json): what wmr wrote there, entry by entry
// with sizes and content hashes, the command, and the state (staging, complete, discarding).
// It is what lets wmr replace or remove a folder it provably wrote and nothing else.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/stop.hpp"

namespace wmr::manifest {

/// Where a folder's life is: being written, whole, or being removed.
enum class ManifestState { kStaging, kComplete, kDiscarding };

/// One entry a manifest lists.
struct ListedEntry {
  bool directory = false;
  std::uintmax_t size = 0;  // [bytes], files only
  std::string hash;         // of the content, files only
};

/// A manifest as read back.
struct Manifest {
  ManifestState state = ManifestState::kComplete;
  std::map<std::string, ListedEntry> entries;
  std::string command;
  // The names, beside the final folder, of the staging folder this output was built in and of
  // the one the output it replaced was moved to (they are one when the folders were swapped);
  // empty in manifests of wmr versions before they were recorded.
  std::string staging;
  std::string aside;
  // In a staging folder's manifest, the output's path as the user gave it, for messages that
  // another module's code writes (see output_path_of_staging_folder).
  std::string output;
};

/// The manifest's text: `entries` as list_entries gives them (a JSON array), with the names of
/// the staging folder and the folder set aside, and the output's path as the user gave it.
std::string manifest_text(const std::string& command, const nlohmann::json& entries,
                          ManifestState state, const std::filesystem::path& staging = {},
                          const std::filesystem::path& aside = {}, const std::string& output = {});

/// The manifest of `dir`, or nothing if it has none, or one that does not read as wmr's (a
/// symbolic link, a FIFO, malformed JSON).
std::optional<Manifest> read_manifest(const std::filesystem::path& dir, const StopToken* stop);

/// Replaces the manifest of the folder open at `dir_fd` with `text`: written as a new file and
/// renamed over the old name, never into the old file, whose inode a hard link (a `cp -al`
/// snapshot of the output) may share and must keep as it was. rename() replaces a symbolic
/// link at the name, and follows none. False if the system refused, with errno saying why.
bool replace_manifest(int dir_fd, std::string_view text);

/// Marks the wmr folder `dir` as being discarded, so that a removal cut short is finished by
/// the next run.
void mark_discarding(const std::filesystem::path& dir, const std::string& command);

/// Removes a folder of wmr's with its manifest last, so that a removal cut short (by SIGKILL,
/// or by `stop`) still leaves the manifest that lets the next run finish it. A folder with a
/// mount point inside (one made in a stale staging folder) is kept whole: a removal would go
/// into it and empty a file system that is not wmr's. False if the folder was kept, or not all
/// removed.
bool remove_with_manifest_last(const std::filesystem::path& dir, const StopToken* stop = nullptr);

}  // namespace wmr::manifest
