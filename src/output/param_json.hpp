#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/params.hpp"
#include "core/types.hpp"

namespace wmr {

/// A number for JSON, which has no NaN or infinity: null when it is not finite.
inline nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

/// The parameter visitor that writes declared fields (core/params.hpp) into a JSON object:
/// numbers (null when not finite or absent), flags, texts, enum names, [x, y] and
/// [x, y, theta], nested objects, arrays of objects, and alternatives with their "type".
class JsonParams {
 public:
  explicit JsonParams(nlohmann::json& out) : out_(out) {}

  template <class T>
  void field(const T& value, const FieldInfo& info) {
    nlohmann::json& slot = out_[std::string(info.name)];
    if constexpr (std::is_same_v<T, double>) {
      slot = number(value);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      slot = value ? number(*value) : nlohmann::json(nullptr);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                         std::is_same_v<T, std::string>) {
      slot = value;
    } else if constexpr (std::is_enum_v<T>) {
      slot = std::string(enum_name(value));
    } else if constexpr (std::is_same_v<T, Vec2>) {
      slot = nlohmann::json::array({number(value.x()), number(value.y())});
    } else if constexpr (std::is_same_v<T, Pose2>) {
      slot = nlohmann::json::array({number(value.x), number(value.y), number(value.theta)});
    } else {
      static_assert(sizeof(T) == 0, "no JSON for this field type");
    }
  }

  template <class Body>
  void section(const FieldInfo& info, Body&& body) {
    nlohmann::json sub = nlohmann::json::object();
    JsonParams writer(sub);
    body(writer);
    out_[std::string(info.name)] = std::move(sub);
  }

  template <class T>
  void items(const std::vector<T>& items, const FieldInfo& info) {
    nlohmann::json list = nlohmann::json::array();
    for (const T& item : items) {
      nlohmann::json object = nlohmann::json::object();
      JsonParams writer(object);
      T::fields(item, writer);
      list.push_back(std::move(object));
    }
    out_[std::string(info.name)] = std::move(list);
  }

  template <class... A>
  void alternatives(const std::variant<A...>& value, const FieldInfo& info) {
    nlohmann::json object = nlohmann::json::object();
    std::visit(
        [&](const auto& alternative) {
          using Alternative = std::remove_cvref_t<decltype(alternative)>;
          object["type"] = std::string(Alternative::kType);
          JsonParams writer(object);
          Alternative::fields(alternative, writer);
        },
        value);
    out_[std::string(info.name)] = std::move(object);
  }

 private:
  static nlohmann::json number(double value) { return json_number(value); }

  nlohmann::json& out_;
};

}  // namespace wmr
