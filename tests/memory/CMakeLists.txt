# The bounded-memory guard: drives tessera-bake as child processes and compares their peaks.
tessera_add_test(test_bake_memory WHOLE
  SOURCES BakeMemoryTest.cpp
)
add_dependencies(test_bake_memory tessera-bake)
