# Sharded bakes and merge, through the real tessera-bake: byte identity with the single bake
# for several shard counts, and merge's refusals.
tessera_add_test(test_shard WHOLE
  SOURCES ShardMergeTest.cpp SpatialOrderTest.cpp
  LIBS tessera::baker)
add_dependencies(test_shard tessera-bake)
