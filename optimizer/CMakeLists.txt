# hf_opt: the optimisation layer (docs/theory.md 9-10). core/ holds the generic machinery, propeller/
# the propeller application. core/: Problem / EvaluationCache, the reduced and
# scaled problem the drivers see, NLopt (C++ API) and Ipopt 3.11 (TNLP) drivers with hydroflex's own
# status mapping and feasibility check, and the replay of a recorded run; propeller/: the propeller design problem on the coupled solver (design
# evaluation, frequency windows with MAC tracking, parallel finite-difference and semi-analytic
# wet-frequency gradients) and the run history that makes a run resumable.
add_library(hf_opt
  core/problem.cpp
  core/reduced_problem.cpp
  core/evaluation_session.cpp
  core/driver.cpp
  core/nlopt_driver.cpp
  core/ipopt_driver.cpp
  core/optimize.cpp
  propeller/propeller_design.cpp
  propeller/frequency_windows.cpp
  propeller/propeller_problem.cpp
  core/replay_problem.cpp
)
add_library(hf::opt ALIAS hf_opt)
target_link_libraries(hf_opt PUBLIC hf_core hf_param hf_coupling OpenMP::OpenMP_CXX PRIVATE NLopt::nlopt PkgConfig::IPOPT)
hf_set_warnings(hf_opt)
