# Distribution: the views in spatial order cut into shards, shard packages and their
# records, and merge, which joins the shard packages into the package one bake writes.
tessera_baker_library(shard
  Merge.cpp
  Shard.cpp
  SpatialOrder.cpp
)
target_link_libraries(tessera_baker_shard
  PUBLIC tessera::baker_import tessera::core nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE tessera::format)
