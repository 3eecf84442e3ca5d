tessera_add_test(test_densify WHOLE
  SOURCES DensifyTest.cpp ShardedDensifyTest.cpp
  LIBS tessera::baker)
