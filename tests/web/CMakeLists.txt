# The web export and the web player (see tests/CMakeLists.txt for tessera_add_test). WHOLE:
# the baked scene is shared by the tests of one process.

# export-web's folder against its contract, with a stand-in player: no browser needed.
tessera_add_test(test_web_export WHOLE
  SOURCES ExportWebTest.cpp
  LIBS tessera::baker tessera::format PkgConfig::STB)
add_dependencies(test_web_export tessera-bake)

# The page in headless Chromium (scripts/web-render) against tessera-view on lavapipe. It
# skips, saying why, where Chromium, puppeteer-core (web/node_modules) or the built player
# is missing; ctest reports that as skipped.
tessera_add_test(web_player WHOLE
  SOURCES WebPlayerTest.cpp
  LIBS tessera::baker tessera::format tessera::eval PkgConfig::STB)
add_dependencies(web_player tessera-bake tessera-view)
set_tests_properties(web_player PROPERTIES LABELS web SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
