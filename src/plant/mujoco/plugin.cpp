// The MuJoCo plant's plugin entry point: wmr loads libwmr_plant_mujoco.so only when a run
// uses the MuJoCo plant (experiment/run.cpp), so that other runs never load MuJoCo.
#include "plant/mujoco/mujoco_plant.hpp"

extern "C" __attribute__((visibility("default"))) void wmr_plants_v1(wmr::PlantRegistry* registry) {
  wmr::register_mujoco_plant(*registry);
}
