# solver/: hf_fem (structure), later hf_bem (fluid) and hf_fsi (coupling). Depends on hf_param.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fem/CMakeLists.txt)
  add_subdirectory(fem)
endif()
