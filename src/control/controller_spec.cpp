#include "control/controller_spec.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "core/format.hpp"

namespace wmr {

namespace {

// Collects the gain fields of one parameter struct as (name, value text).
class GainsText {
 public:
  template <class T>
  void field(const T& value, const FieldInfo& info) {
    if (!info.gain) return;
    if constexpr (std::is_enum_v<T>) {
      gains_.emplace_back(info.name, std::string(enum_name(value)));
    } else if constexpr (std::is_same_v<T, double>) {
      gains_.emplace_back(info.name, format_number(value));
    }
  }
  template <class F>
  void section(const FieldInfo&, F&&) {}

  const std::vector<std::pair<std::string_view, std::string>>& gains() const { return gains_; }

  std::string text(std::string_view format) const {
    if (format.empty()) {
      std::string out;
      for (const auto& [name, value] : gains_) {
        out += (out.empty() ? "" : ", ") + std::string(name) + " = " + value;
      }
      return out;
    }
    std::string out(format);
    for (const auto& [name, value] : gains_) {
      const std::string placeholder = "{" + std::string(name) + "}";
      for (std::size_t at = out.find(placeholder); at != std::string::npos;
           at = out.find(placeholder, at + value.size())) {
        out.replace(at, placeholder.size(), value);
      }
    }
    return out;
  }

 private:
  std::vector<std::pair<std::string_view, std::string>> gains_;
};

template <class P>
std::string gains_of(const P& params) {
  GainsText text;
  P::fields(params, text);
  if constexpr (requires { P::kGainsFormat; }) {
    return text.text(P::kGainsFormat);
  } else {
    return text.text({});
  }
}

// Calls `act(params)` on the parameters of the controller `spec.type` names.
template <class Act>
auto with_active(const ControllerSpec& spec, Act act) {
  using Result = decltype(act(std::get<0>(spec.params)));
  std::optional<Result> result;
  std::apply(
      [&](const auto&... each) {
        ((!result && each.kName == spec.type ? (void)(result = act(each)) : void()), ...);
      },
      spec.params);
  if (!result) throw std::logic_error("no controller called " + spec.type);
  return std::move(*result);
}

// Collects the names of a struct's declared fields.
class FieldNames {
 public:
  template <class T>
  void field(const T&, const FieldInfo& info) {
    names.emplace_back(info.name);
  }
  template <class F>
  void section(const FieldInfo& info, F&&) {
    names.emplace_back(info.name);
  }
  std::vector<std::string_view> names;
};

}  // namespace

std::string controller_key(std::string_view controller, std::string_view field) {
  std::string key;
  std::apply(
      [&](const auto&... each) {
        const auto find = [&](const auto& params) {
          using Params = std::remove_cvref_t<decltype(params)>;
          if (Params::kName != controller) return;
          FieldNames names;
          Params::fields(params, names);
          if (std::find(names.names.begin(), names.names.end(), field) == names.names.end()) {
            return;
          }
          key = "controller.";
          if constexpr (!requires { Params::kSection; }) key += std::string(Params::kName) + ".";
          key += field;
        };
        (find(each), ...);
      },
      ControllerParamsSet{});
  if (key.empty()) {
    throw std::logic_error("no field " + std::string(field) + " in controller " +
                           std::string(controller));
  }
  return key;
}

bool is_controller_name(std::string_view name) {
  return std::find(kControllerNames.begin(), kControllerNames.end(), name) !=
         kControllerNames.end();
}

std::vector<TuningAxis> tuning_window(std::string_view name) {
  std::vector<TuningAxis> window;
  bool found = false;
  std::apply(
      [&](const auto&... each) {
        const auto look = [&](const auto& params) {
          using Params = std::decay_t<decltype(params)>;
          if (Params::kName != name) return;
          window.assign(Params::kTuningWindow.begin(), Params::kTuningWindow.end());
          found = true;
        };
        (look(each), ...);
      },
      ControllerParamsSet{});
  if (!found) throw std::logic_error("no controller called " + std::string(name));
  return window;
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            const DiffDriveGeometry& geometry,
                                            const Trajectory& trajectory) {
  const ControllerContext context{spec.get<CarrotIolParams>().rho, geometry, &trajectory};
  return with_active(spec, [&](const auto& params) { return make_controller(params, context); });
}

std::vector<GainLimit> held_step_limits(const ControllerSpec& spec, double dt, double speed) {
  return with_active(spec, [&](const auto& params) {
    using Params = std::remove_cvref_t<decltype(params)>;
    if constexpr (requires { Params::held_step_limits(params, dt, speed); }) {
      return Params::held_step_limits(params, dt, speed);
    } else {
      return std::vector<GainLimit>{};
    }
  });
}

std::vector<TimeConstant> time_constants(const ControllerSpec& spec) {
  return with_active(spec, [&](const auto& params) {
    using Params = std::remove_cvref_t<decltype(params)>;
    if constexpr (requires { Params::time_constants(params); }) {
      return Params::time_constants(params);
    } else {
      return std::vector<TimeConstant>{};
    }
  });
}

std::string describe_gains(const ControllerSpec& spec) {
  return with_active(spec, [](const auto& params) { return gains_of(params); });
}

std::vector<std::pair<std::string, std::string>> gain_values(const ControllerSpec& spec) {
  return with_active(spec, [](const auto& params) {
    GainsText collected;
    std::remove_cvref_t<decltype(params)>::fields(params, collected);
    std::vector<std::pair<std::string, std::string>> gains;
    for (const auto& [name, value] : collected.gains()) gains.emplace_back(name, value);
    return gains;
  });
}

std::string describe_controller(const ControllerSpec& spec) {
  if (spec.type == kControllerNames.front()) return describe_gains(spec);
  return spec.type + ", " + describe_gains(spec);
}

}  // namespace wmr
