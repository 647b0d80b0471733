# The controllers a scenario can run (`controller.type`), one line each. A controller is the
# header src/control/controllers/<name>.hpp, which declares <Name>Params (kName "<name>", kDoc,
# fields()) and make_controller(const <Name>Params&, const ControllerContext&); a source of the
# same name is compiled when there is one. The order is the order of the keys page, of the
# resolved scenario and of `wmr compare --controllers all`; the first, the paper's controller,
# is the default and stays first (a static_assert in control/controller_spec.hpp).
set(WMR_CONTROLLERS
  carrot_iol
  carrot_classic
  pure_pursuit
  point_offset_iol
  kanayama
)
