# Tests for format (see tests/CMakeLists.txt for tessera_add_test).
