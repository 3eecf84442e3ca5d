# Tests for synth (see tests/CMakeLists.txt for tessera_add_test).
