# The Bullet multibody robot: the only code that includes Bullet (its float64 build), loaded as
# the plugin libwmr_plant_bullet.so when a run uses it.
option(WMR_WITH_BULLET "Build the Bullet physics plant (needs Bullet's float64 build)" ON)
if(WMR_WITH_BULLET)
  pkg_check_modules(bullet REQUIRED IMPORTED_TARGET bullet-float64)
endif()
wmr_plant(
  DOC "the robot as a Bullet multibody (float64): velocity motors, contacts, a passive caster"
  OPTION WMR_WITH_BULLET
  PHYSICS
  COLOUR 0.10 0.25 0.95
  ENGINE_SOURCES bullet_plant.cpp wheel_contact_solver.cpp wheel_servo.cpp
  ENGINE_LIBRARIES PkgConfig::bullet
)
