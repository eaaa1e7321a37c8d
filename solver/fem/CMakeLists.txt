# hf_fem: structural solver (solid elements, assembly, static, stress, modal, HHT-alpha): the
# structure of Young 2007, eq. 10 and sect. 2.4, 2.8 (docs/theory.md 5, 6, 8).
add_library(hf_fem
  assembler.cpp
  cholmod_llt.cpp
  element.cpp
  hht.cpp
  material.cpp
  modal.cpp
  rotation.cpp
  static_solver.cpp
  stress.cpp
)
add_library(hf::fem ALIAS hf_fem)
target_link_libraries(hf_fem PUBLIC hf_core hf_param CHOLMOD::CHOLMOD Spectra::Spectra OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
hf_set_warnings(hf_fem)
