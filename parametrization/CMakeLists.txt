# hf_param: geometry and meshing, no physics. Depends on Eigen only (plus the foundation utilities
# in core/, which every layer uses).
add_library(hf_param
  core/append_file.cpp
  core/atomic_file.cpp
  core/exception_status.cpp
  core/finite_output.cpp
  core/output_folder.cpp
  core/process.cpp
  core/run_lock.cpp
  core/quadrature.cpp
  geometry/interpolation.cpp
  geometry/section.cpp
  geometry/radial_distribution.cpp
  geometry/blade_geometry.cpp
  geometry/design_vector.cpp
  meshing/mesh_options.cpp
  meshing/shape_functions.cpp
  meshing/panel_mesher.cpp
  meshing/deformed_mesh.cpp
  meshing/solid_mesher.cpp
  meshing/vtu_writer.cpp
  meshing/calculix_writer.cpp
)
add_library(hf::param ALIAS hf_param)
target_include_directories(hf_param PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(hf_param PUBLIC Eigen3::Eigen)
hf_set_warnings(hf_param)
