include(GoogleTest)

# Real captures live beside the repository in ../shared/datasets; tests that use them skip
# with a message when the folder is absent (a user's clone).
get_filename_component(TESSERA_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

# tessera_add_test(NAME [WHOLE] SOURCES ... LIBS ...): one gtest executable, its tests
# discovered into ctest one by one; WHOLE runs the executable as one ctest test instead (for
# suites that share an expensive fixture, such as a rendered capture, within one process).
function(tessera_add_test name)
  cmake_parse_arguments(ARG "WHOLE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TESSERA_SHARED_DIR="${TESSERA_SHARED_DIR}"
    TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TESSERA_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    TESSERA_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  tessera_project_target(${name})
  if(ARG_WHOLE)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(format)
add_subdirectory(colmap)
add_subdirectory(synth)
add_subdirectory(ibr)
add_subdirectory(tools)
add_subdirectory(stages)
add_subdirectory(pipeline)
add_subdirectory(capture)
add_subdirectory(densify)
add_subdirectory(fuzz)
add_subdirectory(vulkan)
add_subdirectory(renderer)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(editor)
add_subdirectory(eval)
