# hf_core: the foundation every target links (errors, status, atomic and append-only files, output
# folder and run lock, child processes, finite output, timing, formatting, basic types, quadrature
# and the reference-element shape functions the geometry, the mesher and the FE share).
# Depends on Eigen only.
add_library(hf_core
  core/append_file.cpp
  core/atomic_file.cpp
  core/exception_status.cpp
  core/finite_output.cpp
  core/format.cpp
  core/output_folder.cpp
  core/process.cpp
  core/run_lock.cpp
  core/quadrature.cpp
  core/shape_functions.cpp
)
add_library(hf::core ALIAS hf_core)
target_include_directories(hf_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(hf_core PUBLIC Eigen3::Eigen)
hf_set_warnings(hf_core)

# hf_param: the designer's inputs as objects, no physics: blade geometry and design variables,
# BEM panel and FEM solid meshes (and their VTU output), the effective wake of the inflow.
add_library(hf_param
  geometry/interpolation.cpp
  geometry/section.cpp
  geometry/radial_distribution.cpp
  geometry/blade_geometry.cpp
  geometry/blade_variable.cpp
  flow/wake_field.cpp
  meshing/mesh_options.cpp
  meshing/panel_mesher.cpp
  meshing/deformed_mesh.cpp
  meshing/solid_mesher.cpp
  meshing/vtu_writer.cpp
)
add_library(hf::param ALIAS hf_param)
target_link_libraries(hf_param PUBLIC hf_core)
hf_set_warnings(hf_param)
