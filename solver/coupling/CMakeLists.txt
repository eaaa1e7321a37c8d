# hf_coupling: fluid-structure coupling (Young 2007 sect. 2.6-2.9, docs/theory.md 7): the
# panel <-> structural-node transformation T, added mass and hydrodynamic damping from the BEM
# influence matrices, wet modes, and the one propeller evaluation (steady and unsteady BEM, static response, deformed-blade
# iteration, modes, time-domain response) that every propeller analysis and the optimiser call. Depends on hf_fem and hf_bem.
add_library(hf_coupling
  added_mass.cpp
  hydro_matrices.cpp
  load_transfer.cpp
  propeller_evaluation.cpp
  time_domain.cpp
  wet_modes.cpp
  wetted_surface.cpp
)
add_library(hf::coupling ALIAS hf_coupling)
target_link_libraries(hf_coupling PUBLIC hf_core hf_fem hf_bem)
hf_set_warnings(hf_coupling)
