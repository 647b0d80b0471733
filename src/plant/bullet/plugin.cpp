// The Bullet plant's plugin entry point: wmr loads libwmr_plant_bullet.so only when a run
// uses the Bullet plant (experiment/run.cpp), so that a kinematic run never loads Bullet.
#include "plant/bullet/bullet_plant.hpp"

extern "C" __attribute__((visibility("default"))) void wmr_plants_v1(wmr::PlantRegistry* registry) {
  wmr::register_bullet_plant(*registry);
}
