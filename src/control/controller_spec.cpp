#include "control/controller_spec.hpp"

#include <stdexcept>

#include "core/format.hpp"

namespace wmr {

const std::vector<ControllerType>& controller_types() {
  static const std::vector<ControllerType> kTypes = {
      ControllerType::kCarrotIol, ControllerType::kCarrotClassic, ControllerType::kPurePursuit,
      ControllerType::kPointOffsetIol, ControllerType::kKanayama};
  return kTypes;
}

const char* controller_type_name(ControllerType type) {
  switch (type) {
    case ControllerType::kCarrotIol:
      return "carrot_iol";
    case ControllerType::kCarrotClassic:
      return "carrot_classic";
    case ControllerType::kPurePursuit:
      return "pure_pursuit";
    case ControllerType::kPointOffsetIol:
      return "point_offset_iol";
    case ControllerType::kKanayama:
      return "kanayama";
  }
  throw std::logic_error("unhandled controller type");
}

std::optional<ControllerType> parse_controller_type(std::string_view name) {
  for (const ControllerType type : controller_types()) {
    if (name == controller_type_name(type)) return type;
  }
  return std::nullopt;
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            const DiffDriveGeometry& geometry,
                                            const Trajectory& trajectory) {
  switch (spec.type) {
    case ControllerType::kCarrotIol:
      return std::make_unique<CarrotIolController>(spec.carrot_iol, geometry);
    case ControllerType::kCarrotClassic:
      return std::make_unique<CarrotClassicController>(spec.carrot_classic, spec.shared(),
                                                       geometry);
    case ControllerType::kPurePursuit:
      return std::make_unique<PurePursuitController>(spec.pure_pursuit, spec.shared(), geometry,
                                                     trajectory);
    case ControllerType::kPointOffsetIol:
      return std::make_unique<PointOffsetIolController>(spec.point_offset_iol, spec.shared(),
                                                        geometry);
    case ControllerType::kKanayama:
      return std::make_unique<KanayamaController>(spec.kanayama, spec.shared(), geometry);
  }
  throw std::logic_error("unhandled controller type");
}

std::string describe_gains(const ControllerSpec& spec) {
  const auto n = [](double value) { return format_number(value); };
  switch (spec.type) {
    case ControllerType::kCarrotIol:
      return "K = diag(" + n(spec.carrot_iol.k_l) + ", " + n(spec.carrot_iol.k_theta) + ")";
    case ControllerType::kCarrotClassic: {
      const CarrotClassicParams& p = spec.carrot_classic;
      return "k_heading = " + n(p.k_heading) +
             (p.speed == CarrotSpeed::kReference ? ", reference speed"
                                                 : ", k_distance = " + n(p.k_distance));
    }
    case ControllerType::kPurePursuit:
      return "L = " + n(spec.pure_pursuit.lookahead) +
             " m, k_speed = " + n(spec.pure_pursuit.k_speed);
    case ControllerType::kPointOffsetIol: {
      const PointOffsetIolParams& p = spec.point_offset_iol;
      return "b_offset = " + n(p.b_offset) + " m, (k_x, k_y) = (" + n(p.k_x) + ", " + n(p.k_y) +
             ")";
    }
    case ControllerType::kKanayama: {
      const KanayamaParams& p = spec.kanayama;
      return "(k_x, k_y, k_theta) = (" + n(p.k_x) + ", " + n(p.k_y) + ", " + n(p.k_theta) + ")";
    }
  }
  throw std::logic_error("unhandled controller type");
}

std::string describe_controller(const ControllerSpec& spec) {
  if (spec.type == ControllerType::kCarrotIol) return describe_gains(spec);
  return std::string(controller_type_name(spec.type)) + ", " + describe_gains(spec);
}

}  // namespace wmr
