// Runs the paper's controller on the ideal plant along a circle and prints the final errors:
// the smallest program built on wmr's core. Usage: track_a_circle [SCENARIO]
#include <iostream>

#include "core/paths.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "scenario/load.hpp"
#include "sim/simulation.hpp"

int main(int argc, char** argv) {
  try {
    const wmr::Scenario s = wmr::load_scenario(argc > 1 ? argv[1] : "scenarios/circle.yaml", {});
    const auto trajectory = wmr::make_trajectory(s.trajectory);
    const auto controller = wmr::make_controller(s.controller, s.controller_geometry, *trajectory);
    wmr::KinematicPlant plant(s.robot, s.model.get());
    const wmr::RunLog log = wmr::simulate(*trajectory, *controller,
                                          s.controller.command_settings(s.controller_geometry),
                                          plant, s.initial_pose, s.timing);
    const wmr::LogRow& last = log.rows.back();
    std::cout << "rows " << log.rows.size() << " e_l " << last.command.errors.e_l << " e_theta "
              << last.command.errors.e_theta << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "track_a_circle: " << e.what() << "\n";
    return 1;
  }
}
