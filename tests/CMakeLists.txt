include(GoogleTest)

# Real captures live beside the repository in ../shared/datasets; tests that use them skip
# with a message when the folder is absent (a user's clone).
get_filename_component(TESSERA_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

# The suites scripts/test-sanitizers runs under ASan + UBSan in build-san: they get the ctest
# label "sanitize", and the target tessera-sanitizer-suites builds them (and only them, with
# what they link). Left out: the Vulkan suites (vulkan, renderer, ui, app, the editor's GUI
# scene) -- under ASan they would need the renderer and lavapipe built and run instrumented,
# far more build and run time than the rest together -- and the synth/capture/viewer-process
# suites, which drive whole programs already covered by the Release run.
set(TESSERA_SANITIZER_SUITES
  test_core test_format test_format_info test_colmap test_ibr test_camera_path stages_tests
  test_pipeline test_bake test_densify test_eval test_eval_opencv test_editor_core test_replay_script)
add_custom_target(tessera-sanitizer-suites)
# For scripts/test-sanitizers to say which suites ran under the sanitizers.
string(REPLACE ";" " " suites "${TESSERA_SANITIZER_SUITES}")
file(WRITE ${CMAKE_BINARY_DIR}/sanitizer-suites.txt "${suites}\n")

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
  set(label "")
  if(name IN_LIST TESSERA_SANITIZER_SUITES)
    set(label LABELS sanitize)
    if(TESSERA_SANITIZE)
      # The run under ASan + UBSan: tests that compare one computation over a matrix of
      # settings run a reduced one there (support/SanitizerRun.h); the Release run, all.
      list(APPEND label ENVIRONMENT TESSERA_SANITIZER_RUN=1)
    endif()
    add_dependencies(tessera-sanitizer-suites ${name})
  endif()
  if(ARG_WHOLE)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 ${label})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ${label})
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
add_subdirectory(shard)
add_subdirectory(capture)
add_subdirectory(densify)
add_subdirectory(fuzz)
add_subdirectory(vulkan)
add_subdirectory(renderer)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(editor)
add_subdirectory(eval)
add_subdirectory(cluster)
add_subdirectory(memory)
add_subdirectory(docs)
