# Warnings every Mote target builds with. Determinism also lives here:
# contracting a*b+c into one fused instruction changes results between
# machines and compilers, so it is switched off everywhere. -fno-math-errno
# changes no result (Mote never reads errno); it lets sqrt and floor be
# inlined and vectorised instead of called. -fno-trapping-math changes no
# result either (floating-point exceptions never trap here) and lets branches
# on floats become vector selects. -fopenmp-simd only enables `omp simd`
# pragmas (no OpenMP runtime), used where a min/max reduction is exact in any
# order so the compiler may vectorise it.
function(mote_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -ffp-contract=off
                                           -fno-math-errno -fno-trapping-math -fopenmp-simd)
  # The libraries are position-independent (MotePackage.cmake). Without
  # semantic interposition, calls inside a library stay direct and
  # inlinable, as in the executables' PIE code: -fPIC then costs nothing.
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports -Wrestrict on std::string concatenation at -O3: a false
    # positive in libstdc++ (GCC bug 105329), fixed in GCC 13.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(MOTE_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(MOTE_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
