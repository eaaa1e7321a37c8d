# studies/: the top layer. hf_config reads and validates YAML case files (schema, file:line errors);
# the hydroflex executable runs them (run | check | schema).
find_package(nlohmann_json REQUIRED)

file(GLOB hf_config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp)
add_library(hf_config ${hf_config_sources})
add_library(hf::config ALIAS hf_config)
target_include_directories(hf_config PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(hf_config PUBLIC hf_core hf_param yaml-cpp nlohmann_json::nlohmann_json)
target_compile_features(hf_config PUBLIC cxx_std_20)
hf_set_warnings(hf_config)
# Lets studies_tests run the executable (exit codes, nothing written on error).
target_compile_definitions(hf_config INTERFACE HF_HYDROFLEX_EXE="$<TARGET_FILE:hydroflex>")

file(GLOB hydroflex_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(hydroflex ${hydroflex_sources})
target_link_libraries(hydroflex PRIVATE hf_config hf_fem hf_bem hf_coupling hf_opt CLI11::CLI11)
set_target_properties(hydroflex PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
hf_set_warnings(hydroflex)

# tests/ is added after this folder: once it is, make studies_tests depend on the executable it runs.
function(_hf_studies_tests_need_hydroflex)
  if(TARGET studies_tests)
    add_dependencies(studies_tests hydroflex)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _hf_studies_tests_need_hydroflex)
