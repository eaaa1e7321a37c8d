# hf_set_warnings(<target>): the project's warning set (-Wall -Wextra and friends).
function(hf_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  # GCC 12 reports a false -Wrestrict inside std::string concatenation at -O2/-O3 (GCC bug 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # and, with -march=native (AVX-512), false '__Y may be used uninitialized' warnings from its own
    # avx512fintrin.h when Eigen's kernels are inlined (GCC bug 105593, fixed in GCC 13).
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-maybe-uninitialized)
  endif()
  if(HF_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
