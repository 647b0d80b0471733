#include "output/resolved_scenario.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "core/format.hpp"
#include "core/text.hpp"

namespace wmr {

std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : valid_utf8(text)) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

// Writes declared fields as YAML: block maps, one key a line, and the items of a sequence as
// flow maps (`- { type: arc, duration: 10, turn_rate: 0.3 }`).
class YamlText {
 public:
  // `commented`: the dotted keys written as comments, whose defaults a rerun derives again.
  YamlText(std::string& out, int indent, bool flow, const std::vector<std::string>* commented = {},
           std::string prefix = {})
      : out_(out),
        indent_(indent),
        flow_(flow),
        commented_(commented),
        prefix_(std::move(prefix)) {}

  template <class T>
  void field(const T& value, const FieldInfo& info) {
    if (!flow_ && commented_ &&
        std::find(commented_->begin(), commented_->end(), prefix_ + std::string(info.name)) !=
            commented_->end()) {
      out_.append(static_cast<std::size_t>(indent_), ' ');
      out_ += "# ";
      out_ += info.name;
      out_ += ": " + scalar(value) +
              "  # the default, left for a rerun to derive again (physics.step_refinement)\n";
      return;
    }
    key(info.name);
    out_ += scalar(value);
    end(info.unit);
  }

  template <class Body>
  void section(const FieldInfo& info, Body&& body) {
    heading(info.name);
    YamlText sub(out_, indent_ + 2, false, commented_, prefix_ + std::string(info.name) + ".");
    body(sub);
  }

  template <class T>
  void items(const std::vector<T>& items, const FieldInfo& info) {
    heading(info.name);
    for (const T& item : items) {
      out_.append(static_cast<std::size_t>(indent_) + 2, ' ');
      out_ += "- {";
      YamlText flow(out_, 0, true);
      T::fields(item, flow);
      out_ += " }\n";
    }
  }

  template <class... A>
  void alternatives(const std::variant<A...>& value, const FieldInfo& info) {
    heading(info.name);
    std::visit(
        [&](const auto& alternative) {
          using Alternative = std::remove_cvref_t<decltype(alternative)>;
          YamlText sub(out_, indent_ + 2, false);
          sub.key("type");
          sub.out_ += Alternative::kType;
          sub.end({});
          Alternative::fields(alternative, sub);
        },
        value);
  }

 private:
  // The key of a block that follows on the next lines.
  void heading(std::string_view name) {
    out_.append(static_cast<std::size_t>(indent_), ' ');
    out_ += name;
    out_ += ":\n";
  }
  void key(std::string_view name) {
    if (flow_) {
      out_ += first_ ? " " : ", ";
      first_ = false;
    } else {
      out_.append(static_cast<std::size_t>(indent_), ' ');
    }
    out_ += name;
    out_ += ": ";
  }
  void end(std::string_view unit) {
    if (flow_) return;
    if (!unit.empty()) {
      out_ += "  # [";
      out_ += unit;
      out_ += ']';
    }
    out_ += '\n';
  }

  template <class T>
  static std::string scalar(const T& value) {
    if constexpr (std::is_same_v<T, double>) {
      return format_number(value);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      return value ? format_number(*value) : "null";
    } else if constexpr (std::is_same_v<T, int>) {
      return std::to_string(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      return value ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return yaml_quoted(value);
    } else if constexpr (std::is_enum_v<T>) {
      return std::string(enum_name(value));
    } else if constexpr (std::is_same_v<T, Vec2>) {
      return "[" + format_number(value.x()) + ", " + format_number(value.y()) + "]";
    } else if constexpr (std::is_same_v<T, Pose2>) {
      return "[" + format_number(value.x) + ", " + format_number(value.y) + ", " +
             format_number(value.theta) + "]";
    } else {
      static_assert(sizeof(T) == 0, "no YAML for this field type");
    }
  }

  std::string& out_;
  int indent_;
  bool flow_;
  const std::vector<std::string>* commented_;
  std::string prefix_;  // the dotted path of this block's keys ("physics.")
  bool first_ = true;
};

}  // namespace

std::string resolved_scenario_yaml(const Scenario& scenario) {
  std::string out =
      "# The scenario as wmr ran it: every key, with the --set overrides applied and every\n"
      "# default spelled out (a physics step left to its default as a comment). `wmr run` on\n"
      "# this file makes the same run again.\n"
      "# Source: " +
      shown(scenario.source.string(), 200) + "\n";
  for (const Override& o : scenario.overrides) {
    out += "# " + o.origin + " " + shown(o.key, 120) + "=" + shown(o.value, 120) + "\n";
  }
  // A physics step left to its default stays so: spelled out, it would count as given and a
  // rerun would not refine it as this run did (physics_steps.hpp).
  YamlText writer(out, 0, false, &scenario.default_step_keys);
  Scenario::fields(scenario, writer);
  return out;
}

}  // namespace wmr
