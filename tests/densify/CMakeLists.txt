tessera_add_test(test_densify WHOLE
  SOURCES DensifyTest.cpp ShardedDensifyTest.cpp StreamingDensifyTest.cpp NeighbourSelectionTest.cpp
    DenseCloudWriterTest.cpp
  LIBS tessera::baker)
