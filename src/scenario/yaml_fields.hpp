#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace wmr {

/// Where a value came from, for messages of the form `file:line:col: key: problem`.
class YamlSource {
 public:
  /// `file` names the source in messages; it is echoed escaped and bounded (core/text.hpp).
  explicit YamlSource(const std::string& file);

  /// Throws InputError located at `node`. Values set with --set have no position in the
  /// file; the message names the --set instead.
  [[noreturn]] void fail(const YAML::Node& node, std::string_view key,
                         std::string_view problem) const;
  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view key,
                         std::string_view problem) const;
  const std::string& file() const { return file_; }

  /// Records that the value at dotted `key` came from the command line (`origin`: "--set",
  /// "--values"), not from the file.
  void mark_overridden(std::string key, std::string origin) {
    overridden_.emplace_back(std::move(key), std::move(origin));
  }

 private:
  /// The origin of the override that set `key`, or nothing if the file did.
  const std::string* override_origin(std::string_view key) const;

  std::string file_;
  std::vector<std::pair<std::string, std::string>> overridden_;  // key, origin
};

/// A YAML map being validated: each getter consumes a key, checks its type and range, and
/// `finish()` rejects whatever was not consumed, suggesting the nearest known key.
class YamlFields {
 public:
  /// `path` is the dotted key of this map ("" for the top level).
  YamlFields(const YamlSource& source, const YAML::Node& node, std::string path);

  double number(std::string_view key, double fallback);
  double required_number(std::string_view key);
  /// A number that may be absent; null (blank, `~`, `null`) means absent too.
  std::optional<double> optional_number(std::string_view key);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string_view fallback);
  std::string required_text(std::string_view key);
  /// A string that must be one of `choices`.
  std::string choice(std::string_view key, std::string_view fallback,
                     const std::vector<std::string_view>& choices);
  /// A sequence of exactly `size` numbers.
  std::vector<double> numbers(std::string_view key, std::size_t size);
  Vec2 vec2(std::string_view key, const Vec2& fallback);
  /// A nested map; an absent key gives an empty map.
  YamlFields map(std::string_view key);
  /// A required sequence node, for callers that walk it themselves.
  YAML::Node sequence(std::string_view key);
  bool has(std::string_view key) const;
  /// Fails with "required key is missing" unless `key` is there (and counts it as known).
  void require(std::string_view key);
  /// `key` with this map's path in front: "controller.k_l".
  std::string qualified(std::string_view key) const;

  /// Fails on keys that no getter asked for. Call once every key has been read.
  void finish() const;

  /// Fails at `key` with `problem` (for range checks done by the caller).
  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;

  const std::string& path() const { return path_; }
  const YamlSource& source() const { return source_; }

 private:
  // Whether a null value is refused (the default) or means "unset" (an optional key).
  enum class Null { kRefused, kUnset };
  std::optional<YAML::Node> take(std::string_view key, Null null = Null::kRefused);

  const YamlSource& source_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::string> known_;  // every key asked for, for "did you mean"
};

/// Reads a scalar as a finite double, strictly: no quotes, no hex, no overflow, no NaN.
double yaml_number(const YamlSource& source, const YAML::Node& node, std::string_view key);

/// The known key closest to `unknown` by edit distance, if it is close enough to be a typo.
std::optional<std::string> nearest_key(std::string_view unknown,
                                       const std::vector<std::string>& known);

}  // namespace wmr
