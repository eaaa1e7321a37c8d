# hydroflex: hydroelastic analysis and design optimisation of marine propellers.
# Layers (each a library target; links enforce the direction):
#   parametrization (hf_param) <- solver (hf_bem, hf_fem, hf_fsi) <- optimizer (hf_opt) <- studies (hf_config, hydroflex)
cmake_minimum_required(VERSION 3.25)
project(hydroflex VERSION 0.1.0 LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HfOptions)
include(HfWarnings)
include(HfDependencies)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

configure_file(cmake/hf_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/hf/config.hpp @ONLY)

add_subdirectory(parametrization)
add_subdirectory(solver)
add_subdirectory(optimizer)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)
endif()

if(HF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
