# The plants a run can use (--plant), one line each. A plant is the folder src/plant/<name>/:
# its plant.cmake declares it (wmr_plant(), cmake/plant_set.cmake: its build option, whether it
# steps a physics engine, whether `--plant all` runs it, its colour, its sources) and its header
# <name>_plant.hpp declares register_<name>_plant. The order is the order runs use them and the
# files list them; the first, the ideal kinematic robot, is the reference the others are
# compared with and stays first.
set(WMR_PLANTS
  kinematic
  bullet
  mujoco
)

# `--plant both`: the ideal robot and the first physics one, as the paper's comparison runs them.
set(WMR_PLANT_BOTH kinematic bullet)
