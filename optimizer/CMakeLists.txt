# hf_opt: the optimisation layer (docs/theory.md 9-10): Problem / EvaluationCache, the reduced and
# scaled problem the drivers see, NLopt (C++ API) and Ipopt 3.11 (TNLP) drivers with hydroflex's own
# status mapping and feasibility check; the propeller design problem on the coupled solver (design
# evaluation, frequency windows with MAC tracking, parallel finite-difference and semi-analytic
# wet-frequency gradients) and the run history that makes a run resumable.
add_library(hf_opt
  problem.cpp
  reduced_problem.cpp
  evaluation_session.cpp
  driver.cpp
  nlopt_driver.cpp
  ipopt_driver.cpp
  optimize.cpp
  propeller_design.cpp
  frequency_windows.cpp
  propeller_problem.cpp
  replay_problem.cpp
)
add_library(hf::opt ALIAS hf_opt)
target_link_libraries(hf_opt PUBLIC hf_param hf_coupling OpenMP::OpenMP_CXX PRIVATE NLopt::nlopt PkgConfig::IPOPT)
hf_set_warnings(hf_opt)
