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

# The suites of the quick loop (ctest --preset quick): they get the ctest label "quick". Each
# needs no Vulkan device, no dataset from ../shared/datasets and no Slurm, so that the loop
# runs on any machine that builds Tessera, in a couple of minutes on two cores. Left out: the
# Vulkan suites (vulkan, renderer, the viewer's programs and scenes, the editor's GUI scene),
# the two longest suites, the bake's memory measurement (whole bakes of the long street) and
# the sharded bakes and merges (test_shard, the longest chain in the loop, which sets its
# length), the Slurm bake, the fuzz targets and the install test (it renders a frame).
set(TESSERA_QUICK_SUITES
  test_core test_format test_format_info test_colmap tessera_synth_tests test_ibr stages_tests
  test_pipeline test_bake test_capture test_densify test_camera_path test_fly_camera
  test_ui test_eval test_eval_opencv test_editor_core test_replay_script test_docs_links
  test_web_export)
# The tests of a quick suite that read a dataset (gtest filters): they stay out of the quick
# loop. TESSERA_NOT_QUICK_<suite> is "PART FILTER": a WHOLE suite runs them as a second ctest
# test, <suite>_PART.
set(TESSERA_NOT_QUICK_test_colmap datasets "Datasets/RealCapture.*:RealColmap.*")
set(TESSERA_NOT_QUICK_test_bake datasets "Shared/DatasetBake.*")
set(TESSERA_NOT_QUICK_test_capture datasets "Capture.RegistersSixDownscaledPhotosOfARealCapture")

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
  set(labels "")
  set(environment "")
  if(name IN_LIST TESSERA_SANITIZER_SUITES)
    list(APPEND labels sanitize)
    if(TESSERA_SANITIZE)
      # The run under ASan + UBSan: tests that compare one computation over a matrix of
      # settings run a reduced one there (support/SanitizerRun.h); the Release run, all.
      set(environment ENVIRONMENT TESSERA_SANITIZER_RUN=1)
    endif()
    add_dependencies(tessera-sanitizer-suites ${name})
  endif()
  set(quick_labels ${labels})
  if(name IN_LIST TESSERA_QUICK_SUITES)
    list(APPEND quick_labels quick)
  endif()
  set(not_quick_part "")
  set(not_quick_filter "")
  if(DEFINED TESSERA_NOT_QUICK_${name})
    list(GET TESSERA_NOT_QUICK_${name} 0 not_quick_part)
    list(GET TESSERA_NOT_QUICK_${name} 1 not_quick_filter)
  endif()
  if(ARG_WHOLE)
    if(not_quick_filter)
      add_test(NAME ${name} COMMAND ${name} --gtest_filter=-${not_quick_filter})
      add_test(NAME ${name}_${not_quick_part} COMMAND ${name} --gtest_filter=${not_quick_filter})
      set_tests_properties(${name}_${not_quick_part} PROPERTIES
                           TIMEOUT 900 LABELS "${labels}" ${environment})
    else()
      add_test(NAME ${name} COMMAND ${name})
    endif()
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS "${quick_labels}" ${environment})
    return()
  endif()
  # gtest_discover_tests hands its PROPERTIES on as one flat list, which splits a list of
  # labels: the labels are set by a script of this folder's that ctest runs after the
  # discovered tests' (TEST_INCLUDE_FILES, in order), on the names discovery listed.
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  if(not_quick_filter)
    gtest_discover_tests(${name} TEST_FILTER -${not_quick_filter} TEST_LIST ${name}_quick_tests
                         DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ${environment})
    gtest_discover_tests(${name} TEST_FILTER ${not_quick_filter} TEST_LIST ${name}_rest_tests
                         DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ${environment})
  else()
    gtest_discover_tests(${name} TEST_LIST ${name}_quick_tests
                         DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ${environment})
  endif()
  file(WRITE ${label_script}
"if(${name}_quick_tests)
  set_tests_properties(\${${name}_quick_tests} PROPERTIES LABELS \"${quick_labels}\")
endif()
if(${name}_rest_tests)
  set_tests_properties(\${${name}_rest_tests} PROPERTIES LABELS \"${labels}\")
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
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
add_subdirectory(install)
add_subdirectory(web)
add_subdirectory(docs)
