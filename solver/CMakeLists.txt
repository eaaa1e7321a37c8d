# solver/: hf_fem (structure), hf_bem (fluid), later hf_fsi (coupling). Each depends on hf_param.
foreach(module fem bem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
