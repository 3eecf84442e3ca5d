tessera_add_test(test_core
  SOURCES ByteReaderTest.cpp FileIOTest.cpp
  LIBS tessera::core)
