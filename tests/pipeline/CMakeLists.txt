tessera_add_test(test_pipeline
  SOURCES LikelihoodTest.cpp ImportTest.cpp
  LIBS tessera::baker)
tessera_add_test(test_bake WHOLE
  SOURCES BakeSyntheticTest.cpp DatasetBakeTest.cpp
  LIBS tessera::baker)
