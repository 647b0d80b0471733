#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/format.hpp"
#include "core/params.hpp"
#include "core/types.hpp"
#include "scenario/yaml_fields.hpp"

namespace wmr {

/// What a range check needs besides the value.
struct ReadContext {
  bool allow_unstable_gains = false;  // controller.allow_unstable_gains
};

/// Why `value` is outside `range`, or an empty string.
std::string range_problem(const Range& range, double value, const ReadContext& context);

/// The parameter visitor that reads a YAML map into declared fields (core/params.hpp): each
/// field is read with its type checked, then its range; keys nobody declared are refused by
/// finish(), with a "did you mean" for near misses. Messages are `file:line:col: key: problem`.
class YamlReader {
 public:
  YamlReader(YamlFields& fields, const ReadContext& context) : fields_(fields), context_(context) {}

  template <class T>
  void field(T& value, const FieldInfo& info) {
    if (info.required) fields_.require(info.name);
    if constexpr (std::is_same_v<T, double>) {
      value = fields_.number(info.name, value);
      check(info, value);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (const auto read = fields_.optional_number(info.name)) {
        check(info, *read);
        value = read;
      }
    } else if constexpr (std::is_same_v<T, int>) {
      const double read = fields_.number(info.name, value);
      check(info, read);
      value = static_cast<int>(read);
    } else if constexpr (std::is_same_v<T, bool>) {
      value = fields_.boolean(info.name, value);
    } else if constexpr (std::is_same_v<T, std::string>) {
      value = info.choices.empty() ? fields_.text(info.name, value)
                                   : fields_.choice(info.name, value,
                                                    std::vector<std::string_view>(
                                                        info.choices.begin(), info.choices.end()));
    } else if constexpr (std::is_enum_v<T>) {
      std::vector<std::string_view> names;
      for (const auto& entry : enum_names(value)) names.push_back(entry.name);
      const std::string chosen = fields_.choice(info.name, enum_name(value), names);
      for (const auto& entry : enum_names(value)) {
        if (entry.name == chosen) value = entry.value;
      }
    } else if constexpr (std::is_same_v<T, Vec2>) {
      value = fields_.vec2(info.name, value);
    } else if constexpr (std::is_same_v<T, Pose2>) {
      if (fields_.has(info.name)) {
        const std::vector<double> read = fields_.numbers(info.name, 3);
        value = {read[0], read[1], read[2]};
      }
    } else {
      static_assert(sizeof(T) == 0, "no YAML reading for this field type");
    }
  }

  template <class Body>
  void section(const FieldInfo& info, Body&& body) {
    YamlFields sub = fields_.map(info.name);
    YamlReader reader(sub, context_);
    body(reader);
    sub.finish();
  }

  template <class T>
  void items(std::vector<T>& items, const FieldInfo& info) {
    const YAML::Node list = fields_.sequence(info.name);
    const std::string path = fields_.qualified(info.name);
    items.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      // A blank or `~` item would read as an empty map, every key of it missing.
      if (list[i].IsNull())
        fields_.source().fail(list[i], item_path, "is empty (null); give it a value");
      YamlFields item_fields(fields_.source(), list[i], item_path);
      YamlReader reader(item_fields, context_);
      T item;
      T::fields(item, reader);
      item_fields.finish();
      items.push_back(std::move(item));
    }
  }

  template <class... A>
  void alternatives(std::variant<A...>& value, const FieldInfo& info) {
    if (info.required) fields_.require(info.name);
    if (!fields_.has(info.name)) return;
    YamlFields sub = fields_.map(info.name);
    sub.require("type");
    const std::string type = sub.choice("type", "", {A::kType...});
    YamlReader reader(sub, context_);
    (read_alternative<A>(type, value, reader), ...);
    sub.finish();
  }

 private:
  template <class A, class Variant>
  static void read_alternative(const std::string& type, Variant& value, YamlReader& reader) {
    if (type != A::kType) return;
    A alternative;
    A::fields(alternative, reader);
    value = std::move(alternative);
  }

  void check(const FieldInfo& info, double value) const {
    const std::string problem = range_problem(info.range, value, context_);
    if (!problem.empty()) fields_.fail(info.name, problem);
  }

  YamlFields& fields_;
  const ReadContext& context_;
};

}  // namespace wmr
