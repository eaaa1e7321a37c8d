# Build options of hydroflex (all HF_*).
option(HF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HF_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HF_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HF_NATIVE "Compile for the host CPU (-march=native)" ON)

if(HF_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HF_NATIVE AND NOT HF_ENABLE_SANITIZERS)
  add_compile_options(-march=native)
endif()
