tessera_add_test(test_core
  SOURCES ByteReaderTest.cpp FileIOTest.cpp InstallPathsTest.cpp
  LIBS tessera::core)
