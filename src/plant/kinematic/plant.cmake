# The ideal kinematic unicycle of the paper's eq. (3): exact, always built, no engine.
wmr_plant(
  DOC "the ideal kinematic unicycle (the paper's eq. 3), optionally with a first-order wheel lag"
  COLOUR 0.60 0.30 0.80
  CORE_SOURCES kinematic_plant.cpp
)
