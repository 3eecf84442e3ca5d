# Tests for tools (see tests/CMakeLists.txt for tessera_add_test).
