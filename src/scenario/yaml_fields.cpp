#include "scenario/yaml_fields.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

// Keys longer than this get no "did you mean": the edit distance costs their length squared.
constexpr std::size_t kMaxSuggestedKey = 64;

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  return '"' + shown(node.Scalar()) + '"';
}

// yaml-cpp marks an untagged plain node "?" and a quoted scalar (or `!`) "!"; anything else
// is an explicit tag such as `!!str 10`, which would change how a value reads.
void refuse_tags(const YamlSource& source, const YAML::Node& node, std::string_view key) {
  const std::string& tag = node.Tag();
  if (tag.empty() || tag == "?" || tag == "!") return;
  constexpr std::string_view kCore = "tag:yaml.org,2002:";
  const std::string written = tag.rfind(kCore, 0) == 0 ? "!!" + tag.substr(kCore.size()) : tag;
  source.fail(node, key, "YAML tags are not allowed (got " + shown(written) + ")");
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool names_non_finite(std::string_view text) {
  std::string word = lower(text);
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
  if (!word.empty() && word[0] == '.') word.erase(0, 1);
  return word == "inf" || word == "infinity" || word == "nan";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

YamlSource::YamlSource(const std::string& file) : file_(shown(file, 200)) {}

const std::string* YamlSource::override_origin(std::string_view key) const {
  for (const auto& [path, origin] : overridden_) {
    if (key == path) return &origin;
    if (key.size() > path.size() && key.starts_with(path) &&
        (key[path.size()] == '.' || key[path.size()] == '[')) {
      return &origin;
    }
  }
  return nullptr;
}

void YamlSource::fail(const YAML::Mark& mark, std::string_view key,
                      std::string_view problem) const {
  std::ostringstream out;
  out << file_;
  const std::string* origin = key.empty() ? nullptr : override_origin(key);
  if (!mark.is_null() && !origin) out << ':' << mark.line + 1 << ':' << mark.column + 1;
  out << ": ";
  if (origin) out << *origin << ' ';
  if (!key.empty()) out << shown(key) << ": ";
  out << problem;
  throw InputError(out.str());
}

void YamlSource::fail(const YAML::Node& node, std::string_view key,
                      std::string_view problem) const {
  fail(node.IsDefined() ? node.Mark() : YAML::Mark::null_mark(), key, problem);
}

double yaml_number(const YamlSource& source, const YAML::Node& node, std::string_view key) {
  refuse_tags(source, node, key);
  if (!node.IsScalar()) source.fail(node, key, "expected a number, got " + describe(node));
  if (node.Tag() == "!") {
    source.fail(node, key, "expected a number, got the quoted string " + describe(node));
  }
  std::string_view text = node.Scalar();
  if (names_non_finite(text)) {
    source.fail(node, key, "expected a finite number, got " + describe(node));
  }
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    source.fail(node, key, "number out of range: " + describe(node));
  }
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    source.fail(node, key, "expected a number, got " + describe(node));
  }
  return value;
}

std::optional<std::string> nearest_key(std::string_view unknown,
                                       const std::vector<std::string>& known) {
  constexpr std::size_t kMaxTypo = 2;
  std::optional<std::string> best;
  std::size_t best_distance = kMaxTypo + 1;
  for (const std::string& candidate : known) {
    const std::size_t d = edit_distance(lower(unknown), lower(candidate));
    if (d < best_distance && d < candidate.size()) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

YamlFields::YamlFields(const YamlSource& source, const YAML::Node& node, std::string path)
    : source_(source), node_(node), path_(std::move(path)) {
  if (!node_.IsDefined() || node_.IsNull()) {
    node_ = YAML::Node(YAML::NodeType::Map);
    return;
  }
  refuse_tags(source_, node_, path_.empty() ? "scenario" : path_);
  if (!node_.IsMap()) {
    source_.fail(node_, path_.empty() ? "scenario" : path_,
                 "expected a map of keys, got " + describe(node_));
  }
  std::vector<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) source_.fail(entry.first, path_, "keys must be plain words");
    refuse_tags(source_, entry.first, qualified(entry.first.Scalar()));
    const std::string& key = entry.first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      source_.fail(entry.first, qualified(key), "duplicate key");
    }
    seen.push_back(key);
  }
}

std::string YamlFields::qualified(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool YamlFields::has(std::string_view key) const {
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) return true;
  }
  return false;
}

void YamlFields::require(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  if (!has(key)) source_.fail(node_, qualified(key), "required key is missing");
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key && entry.second.IsNull()) {
      source_.fail(entry.first, qualified(key),
                   "is empty (null); give it a value (the key is required)");
    }
  }
}

std::optional<YAML::Node> YamlFields::take(std::string_view key, Null null) {
  known_.emplace_back(key);
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) {
      refuse_tags(source_, entry.second, qualified(key));
      if (!entry.second.IsNull()) return entry.second;
      // A blank, `~` or `null` (Python's None) would otherwise read as an absent key and
      // take its default silently: only a key declared optional means "unset" by it.
      if (null == Null::kUnset) return std::nullopt;
      // At the key: a blank value has no place of its own (yaml-cpp marks the next line).
      source_.fail(entry.first, qualified(key),
                   "is empty (null); give it a value, or leave the key out for its default");
    }
  }
  return std::nullopt;
}

void YamlFields::fail(std::string_view key, std::string_view problem) const {
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) source_.fail(entry.second, qualified(key), problem);
  }
  source_.fail(node_, qualified(key), problem);
}

double YamlFields::number(std::string_view key, double fallback) {
  const auto node = take(key);
  return node ? yaml_number(source_, *node, qualified(key)) : fallback;
}

std::optional<double> YamlFields::optional_number(std::string_view key) {
  const auto node = take(key, Null::kUnset);
  if (!node) return std::nullopt;
  return yaml_number(source_, *node, qualified(key));
}

double YamlFields::required_number(std::string_view key) {
  const auto node = take(key);
  if (!node) source_.fail(node_, qualified(key), "required key is missing");
  return yaml_number(source_, *node, qualified(key));
}

bool YamlFields::boolean(std::string_view key, bool fallback) {
  const auto node = take(key);
  if (!node) return fallback;
  if (node->IsScalar() && node->Tag() != "!") {
    if (node->Scalar() == "true") return true;
    if (node->Scalar() == "false") return false;
  }
  source_.fail(*node, qualified(key), "expected true or false, got " + describe(*node));
}

std::string YamlFields::text(std::string_view key, std::string_view fallback) {
  const auto node = take(key);
  if (!node) return std::string(fallback);
  if (!node->IsScalar()) {
    source_.fail(*node, qualified(key), "expected a string, got " + describe(*node));
  }
  return node->Scalar();
}

std::string YamlFields::required_text(std::string_view key) {
  if (!has(key)) {
    known_.emplace_back(key);
    source_.fail(node_, qualified(key), "required key is missing");
  }
  return text(key, "");
}

std::string YamlFields::choice(std::string_view key, std::string_view fallback,
                               const std::vector<std::string_view>& choices) {
  std::string value = text(key, fallback);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string problem = "expected one of";
  for (std::size_t i = 0; i < choices.size(); ++i) {
    problem += (i ? ", " : " ") + std::string(choices[i]);
  }
  fail(key, problem + "; got \"" + shown(value) + "\"");
}

std::vector<double> YamlFields::numbers(std::string_view key, std::size_t size) {
  const auto node = take(key);
  if (!node) source_.fail(node_, qualified(key), "required key is missing");
  if (!node->IsSequence() || node->size() != size) {
    source_.fail(
        *node, qualified(key),
        "expected a sequence of " + std::to_string(size) + " numbers, got " +
            (node->IsSequence() ? std::to_string(node->size()) + " items" : describe(*node)));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) {
    values.push_back(
        yaml_number(source_, (*node)[i], qualified(key) + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Vec2 YamlFields::vec2(std::string_view key, const Vec2& fallback) {
  if (!has(key)) {
    known_.emplace_back(key);
    return fallback;
  }
  const std::vector<double> v = numbers(key, 2);
  return {v[0], v[1]};
}

YamlFields YamlFields::map(std::string_view key) {
  const auto node = take(key);
  return YamlFields(source_, node ? *node : YAML::Node(), qualified(key));
}

YAML::Node YamlFields::sequence(std::string_view key) {
  const auto node = take(key);
  if (!node) source_.fail(node_, qualified(key), "required key is missing");
  if (!node->IsSequence() || node->size() == 0) {
    source_.fail(*node, qualified(key), "expected a non-empty sequence, got " + describe(*node));
  }
  return *node;
}

void YamlFields::finish() const {
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string problem = "unknown key";
    if (const auto suggestion =
            key.size() <= kMaxSuggestedKey ? nearest_key(key, known_) : std::nullopt) {
      problem += "; did you mean \"" + *suggestion + "\"?";
    }
    source_.fail(entry.first, qualified(key), problem);
  }
}

}  // namespace wmr
