# A rigid unicycle with mass and yaw inertia, driven through two velocity-servo wheels that
# push it with a bounded force; a test fixture (tests/plant_fixture/README.md).
wmr_plant(
  DOC "a unicycle with mass and yaw inertia, pushed by two velocity-servo wheels"
  NOT_IN_ALL
  COLOUR 0.10 0.55 0.35
  CORE_SOURCES dynamic_unicycle_plant.cpp
)
