tessera_add_test(test_pipeline
  SOURCES LikelihoodTest.cpp
  LIBS tessera::baker)
