# tessera_project_target(TARGET): the warning flags for Tessera's own code. Third-party
# headers come in through imported targets, which CMake marks SYSTEM, so they stay quiet.
function(tessera_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wcast-align -Wunused
                                           -Woverloaded-virtual
                                           -Wimplicit-fallthrough)
  # GCC 12 at -O3 reports maybe-uninitialized inside libstdc++'s std::optional<std::vector>
  # moves (a known false positive); it stays a warning, never an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
  if(TESSERA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
