# Stage 7 of the bake: the decided views written into the package, in view order, with
# views decided early held in memory or spilled to a temporary file.
tessera_baker_library(package
  Pack.cpp
  PackStream.cpp
)
target_link_libraries(tessera_baker_package
  PUBLIC tessera::baker_stages tessera::baker_import tessera::baker_colmap tessera::format
    tessera::core nlohmann_json::nlohmann_json
  PRIVATE tessera::baker_shard ${OpenCV_LIBS})
# The package records the program that wrote it (its "generator").
target_compile_definitions(tessera_baker_package PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
