#pragma once

#include <array>
#include <span>
#include <string_view>
#include <type_traits>

// The parameter declaration idiom. Every parameter struct declares its fields once, in a
// static template
//
//   template <class S, class V> static void fields(S& self, V& visit) {
//     visit.field(self.lookahead, {"lookahead", "m", "distance to the goal point", positive()});
//     ...
//   }
//
// where S is the struct or the const struct and V a visitor. Every reader and writer of
// parameters is such a visitor (the YAML reader and its range check, the resolved scenario,
// the JSON summary, the printed gains, `wmr keys` and docs/scenario-keys.md), so a field added
// to a declaration reaches all of them. A visitor has these members:
//
//   field(value, info)           a number, flag, text, enum, Vec2, Pose2 or std::optional<double>
//   section(info, body)          a nested map: body(sub_visitor) declares its fields
//   items(vector, info)          a sequence of maps (each item a struct with fields())
//   alternatives(variant, info)  a map whose `type` key chooses one of the variant's structs,
//                                each naming itself with `static constexpr kType`
//
// nested(visit, member, info) is the usual section: a struct with its own fields().

namespace wmr {

/// Which values a field accepts. Gains are ranges too: their converging sign is required
/// unless the scenario sets controller.allow_unstable_gains.
struct Range {
  enum class Kind {
    kAny,
    kPositive,
    kNonNegative,
    kNegativeGain,      // < 0 for de/dt = K e to converge
    kPositiveGain,      // > 0 for the classic controllers to converge
    kNonNegativeGain,   // >= 0
    kOpenInterval,      // (low, high)
    kLeftOpenInterval,  // (low, high]
    kWhole,             // a whole number in [low, high]
  };
  Kind kind = Kind::kAny;
  double low = 0.0;
  double high = 0.0;
};

inline constexpr Range any() { return {}; }
inline constexpr Range positive() { return {Range::Kind::kPositive}; }
inline constexpr Range non_negative() { return {Range::Kind::kNonNegative}; }
inline constexpr Range negative_gain() { return {Range::Kind::kNegativeGain}; }
inline constexpr Range positive_gain() { return {Range::Kind::kPositiveGain}; }
inline constexpr Range non_negative_gain() { return {Range::Kind::kNonNegativeGain}; }
inline constexpr Range open_interval(double low, double high) {
  return {Range::Kind::kOpenInterval, low, high};
}
inline constexpr Range left_open_interval(double low, double high) {
  return {Range::Kind::kLeftOpenInterval, low, high};
}
inline constexpr Range whole(double low, double high) { return {Range::Kind::kWhole, low, high}; }

/// A field as its declaration describes it.
struct FieldInfo {
  std::string_view name = {};  // the scenario key
  std::string_view unit = {};  // "m", "rad/s", "1/s", ... or "" for a pure number, flag or text
  std::string_view doc = {};   // one sentence
  Range range = {};
  bool required = false;  // no default: the scenario must give it
  bool gain = false;      // part of the controller's gains, as printed in titles and tables
  std::span<const std::string_view> choices = {};  // a text that must be one of these
  std::string_view default_text = {};              // how the default reads where no value shows it
};

/// A name for each value of an enum, for scenarios and outputs. Each enum of a parameter
/// struct provides `constexpr auto enum_names(E)` returning a std::array of these (found by
/// argument-dependent lookup).
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// A struct with its own fields() as a nested section.
template <class V, class T>
void nested(V& visit, T& member, const FieldInfo& info) {
  visit.section(info, [&](auto& sub) { std::remove_const_t<T>::fields(member, sub); });
}

/// The name of an enum value; empty if it has none.
template <class E>
constexpr std::string_view enum_name(E value) {
  for (const auto& entry : enum_names(value)) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

}  // namespace wmr
