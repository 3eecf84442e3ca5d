# Install, move, run (install_relocated_test.sh): the installed programs find their assets
# from their own location and need nothing of the build or source tree.
add_test(NAME install_relocated
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_relocated_test.sh ${CMAKE_COMMAND}
          ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/install)
set_tests_properties(install_relocated PROPERTIES TIMEOUT 600)
