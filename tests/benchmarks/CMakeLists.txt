# Google Benchmark programs (not tests): run in Release, e.g.
#   build/tests/benchmarks/bench_mesh --benchmark_min_time=0.5
find_package(benchmark REQUIRED)
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE hf_test_support hf_param benchmark::benchmark)
hf_set_warnings(bench_mesh)
# bench_fem*.cpp link hf_fem, bench_bem*.cpp hf_bem, bench_coupling*.cpp hf_coupling, bench_opt*.cpp hf_opt
# (one executable per file).
foreach(module fem bem coupling opt)
  if(TARGET hf_${module})
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_${module}*.cpp)
    foreach(src ${srcs})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE hf_test_support hf_${module} benchmark::benchmark)
      hf_set_warnings(${name})
    endforeach()
  endif()
endforeach()
