tessera_add_test(test_densify WHOLE
  SOURCES DensifyTest.cpp
  LIBS tessera::baker)
