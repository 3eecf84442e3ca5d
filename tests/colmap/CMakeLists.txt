# Tests for colmap (see tests/CMakeLists.txt for tessera_add_test).
