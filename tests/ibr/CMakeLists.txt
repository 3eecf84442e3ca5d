# Tests for ibr (see tests/CMakeLists.txt for tessera_add_test).
