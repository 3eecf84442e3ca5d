# cmake --install build --prefix P: the programs in P/bin, their assets in
# P/share/tessera/assets (found from the program's own folder, tessera/core/InstallPaths.h,
# so P can be moved), the guide and the docs in P/share/doc/tessera (README.md beside docs/,
# so that its links hold). Every library of Tessera's own is static, and the installed
# programs carry no RPATH (CMake's default for the install tree): they depend on the system's
# shared libraries only, never on the build tree.
install(TARGETS tessera-view tessera-edit RUNTIME DESTINATION bin)
if(TESSERA_BUILD_BAKER)
  install(TARGETS tessera-bake RUNTIME DESTINATION bin)
endif()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION share/tessera/assets)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/tessera)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION share/doc/tessera/docs)

# cpack -G DEB (run in the build folder): the same install as a Debian package under /usr, its
# dependencies the Debian packages of the programs' shared libraries (dpkg-shlibdeps).
set(CPACK_PACKAGE_NAME tessera)
set(CPACK_PACKAGE_VENDOR Tessera)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Selective image-based rendering: the baker, the viewer and the label editor")
set(CPACK_PACKAGE_CONTACT "Tessera maintainers <tessera@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_GENERATOR DEB)
include(CPack)
