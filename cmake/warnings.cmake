# Warnings are errors on every target of the project.
function(carena_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror
    # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  # GCC 12 at -O3 reports false -Warray-bounds, -Wstringop-overflow and -Wstringop-overread
  # positives inside libstdc++'s std::string code inlined into ours (push_back of a string,
  # operator+). From a system header they stay muted, but not when that header comes from a
  # precompiled one (cmake/pch.cmake), where they stop the build. The build without precompiled
  # headers keeps the three; AddressSanitizer checks the bounds at run time in either.
  if(CARENA_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
      -Wno-stringop-overread)
  endif()
  if(CARENA_SANITIZE)
    # -g1: line tables only (the sanitizers' reports name file and line; no variables), which
    # the sanitizer build in CI compiles and links faster than with the full -g of Debug.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined -g1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
