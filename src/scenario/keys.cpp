#include "scenario/keys.hpp"

#include <algorithm>
#include <sstream>
#include <type_traits>
#include <variant>

#include "core/format.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

namespace {

std::string range_text(const Range& range) {
  switch (range.kind) {
    case Range::Kind::kAny:
      return "";
    case Range::Kind::kPositive:
      return "> 0";
    case Range::Kind::kNonNegative:
      return ">= 0";
    case Range::Kind::kNegativeGain:
      return "< 0 (a gain: see allow_unstable_gains)";
    case Range::Kind::kPositiveGain:
      return "> 0 (a gain: see allow_unstable_gains)";
    case Range::Kind::kNonNegativeGain:
      return ">= 0 (a gain: see allow_unstable_gains)";
    case Range::Kind::kOpenInterval:
      return "(" + format_number(range.low) + ", " + format_number(range.high) + ")";
    case Range::Kind::kLeftOpenInterval:
      return "(" + format_number(range.low) + ", " + format_number(range.high) + "]";
    case Range::Kind::kWhole:
      return format_number(range.low) + " to " + format_number(range.high);
  }
  return "";
}

template <class E>
std::string choices_of(E value) {
  std::string text = "one of";
  bool first = true;
  for (const auto& entry : enum_names(value)) {
    text += (first ? " " : ", ") + std::string(entry.name);
    first = false;
  }
  return text;
}

// Walks a declaration and writes one row per field.
class KeyLister {
 public:
  KeyLister(std::vector<KeyRow>& rows, std::string prefix, std::string when)
      : rows_(rows), prefix_(std::move(prefix)), when_(std::move(when)) {}

  template <class T>
  void field(const T& value, const FieldInfo& info) {
    KeyRow row = row_of(info);
    if constexpr (std::is_same_v<T, double>) {
      row.type = "number";
      row.default_value = format_number(value);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      row.type = "number";
      row.default_value = value ? format_number(*value) : "none";
    } else if constexpr (std::is_same_v<T, int>) {
      row.type = "whole number";
      row.default_value = std::to_string(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      row.type = "true or false";
      row.default_value = value ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      row.type = "text";
      if (!info.choices.empty()) {
        row.type = "one of";
        for (std::size_t i = 0; i < info.choices.size(); ++i) {
          row.type += (i ? ", " : " ") + std::string(info.choices[i]);
        }
      }
      row.default_value = value;
    } else if constexpr (std::is_enum_v<T>) {
      row.type = choices_of(value);
      row.default_value = enum_name(value);
    } else if constexpr (std::is_same_v<T, Vec2>) {
      row.type = "[x, y]";
      row.default_value = "[" + format_number(value.x()) + ", " + format_number(value.y()) + "]";
    } else if constexpr (std::is_same_v<T, Pose2>) {
      row.type = "[x, y, theta]";
      row.default_value = "[" + format_number(value.x) + ", " + format_number(value.y) + ", " +
                          format_number(value.theta) + "]";
    }
    finish(row, info);
  }

  template <class Body>
  void section(const FieldInfo& info, Body&& body) {
    KeyRow row = row_of(info);
    row.type = "map";
    rows_.push_back(row);
    KeyLister sub(rows_, prefix_ + std::string(info.name) + ".", when_);
    body(sub);
  }

  template <class T>
  void items(const std::vector<T>&, const FieldInfo& info) {
    KeyRow row = row_of(info);
    row.type = "list of maps";
    finish(row, info);
    // An item's fields follow its `type`: list each type's, and each key once with the types
    // that have it.
    std::vector<KeyRow> merged;
    const std::string item_prefix = prefix_ + std::string(info.name) + "[].";
    for (const auto& entry : enum_names(decltype(T{}.kind){})) {
      T item;
      item.kind = entry.value;
      std::vector<KeyRow> kind_rows;
      KeyLister lister(kind_rows, item_prefix, "");
      T::fields(item, lister);
      for (KeyRow& r : kind_rows) {
        const auto same = std::find_if(merged.begin(), merged.end(),
                                       [&](const KeyRow& m) { return m.key == r.key; });
        const bool everywhere = r.key == item_prefix + "type";
        if (same == merged.end()) {
          if (!everywhere) r.when = entry.name;
          merged.push_back(r);
        } else if (!everywhere) {
          same->when += ", " + std::string(entry.name);
        }
      }
    }
    rows_.insert(rows_.end(), merged.begin(), merged.end());
  }

  template <class... A>
  void alternatives(const std::variant<A...>&, const FieldInfo& info) {
    KeyRow row = row_of(info);
    row.type = "map";
    finish(row, info);
    KeyRow type;
    type.key = prefix_ + std::string(info.name) + ".type";
    type.type = "one of";
    bool first = true;
    for (const std::string_view name : {A::kType...}) {
      type.type += (first ? " " : ", ") + std::string(name);
      first = false;
    }
    type.default_value = "required";
    type.doc = "which reference the carrot follows; the keys below depend on it";
    rows_.push_back(type);
    (list_alternative<A>(info), ...);
  }

 private:
  template <class A>
  void list_alternative(const FieldInfo& info) {
    KeyLister lister(rows_, prefix_ + std::string(info.name) + ".", std::string(A::kType));
    const A alternative{};
    A::fields(alternative, lister);
  }

  KeyRow row_of(const FieldInfo& info) const {
    KeyRow row;
    row.key = prefix_ + std::string(info.name);
    row.when = when_;
    row.unit = std::string(info.unit);
    row.range = range_text(info.range);
    row.doc = std::string(info.doc);
    return row;
  }
  void finish(KeyRow& row, const FieldInfo& info) {
    if (!info.default_text.empty()) row.default_value = std::string(info.default_text);
    if (info.required) row.default_value = "required";
    rows_.push_back(row);
  }

  std::vector<KeyRow>& rows_;
  std::string prefix_;
  std::string when_;
};

}  // namespace

std::vector<KeyRow> scenario_keys() {
  std::vector<KeyRow> rows;
  KeyLister lister(rows, "", "");
  const Scenario defaults{};
  Scenario::fields(defaults, lister);
  return rows;
}

std::string keys_text(const std::vector<KeyRow>& rows) {
  std::ostringstream out;
  for (const KeyRow& r : rows) {
    out << r.key;
    if (!r.when.empty()) out << " (" << r.when << ")";
    out << ": " << r.type;
    if (!r.unit.empty()) out << " [" << r.unit << "]";
    if (r.default_value == "required") {
      out << ", required";
    } else if (!r.default_value.empty()) {
      out << ", default " << r.default_value;
    }
    if (!r.range.empty()) out << ", " << r.range;
    out << "\n";
    if (!r.doc.empty()) out << "    " << r.doc << "\n";
  }
  return out.str();
}

std::string keys_markdown(const std::vector<KeyRow>& rows) {
  std::ostringstream md;
  md << "# Scenario keys\n\n"
     << "Every key a scenario file may hold, from the parameter declarations in the code. "
        "`wmr keys --markdown` writes this page, and a test fails when it and the code differ. "
        "A key of a map may be given as `--set KEY=VALUE` too.\n\n"
     << "| key | for | type | unit | default | range | meaning |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  for (const KeyRow& r : rows) {
    md << "| `" << r.key << "` | " << cell(r.when) << " | " << cell(r.type) << " | " << cell(r.unit)
       << " | " << cell(r.default_value) << " | " << cell(r.range) << " | " << cell(r.doc)
       << " |\n";
  }
  return md.str();
}

}  // namespace wmr
