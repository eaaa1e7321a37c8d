# hf_bem: potential-based (Morino) panel method: influence kernels, dense influence matrices,
# closed-body solver, steady and unsteady key-blade solvers (docs/theory.md sections 1-3; Young
# 2007 eqs. 1, 8, 11, 13-16, 20-21, 25-26); the linearised 2-D sheet-cavity reference (4.1).
add_library(hf_bem
  cavity_detachment.cpp
  cavity_planform.cpp
  cavity_sides.cpp
  cavity_solver.cpp
  closed_body.cpp
  dense_lu.cpp
  foil2d.cpp
  foil2d_wake.cpp
  forces.cpp
  influence.cpp
  kernels.cpp
  linear_cavity_2d.cpp
  morino_operator.cpp
  pressure_kutta.cpp
  propeller_influence.cpp
  shaft_speed.cpp
  steady_cavity.cpp
  steady_cavity_wake.cpp
  steady_solver.cpp
  supercavity_2d.cpp
  surface_velocity.cpp
  unsteady_solver.cpp
  velocity_influence.cpp
)
add_library(hf::bem ALIAS hf_bem)
target_link_libraries(hf_bem PUBLIC hf_core hf_param Eigen3::Eigen OpenMP::OpenMP_CXX)
hf_set_warnings(hf_bem)
# The influence loops call sqrt/log/atan2 only on valid arguments; without errno they vectorise
# (the far-field loop of propeller_influence.cpp: "statement clobbers memory: sqrt" otherwise).
set_source_files_properties(propeller_influence.cpp kernels.cpp influence.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
