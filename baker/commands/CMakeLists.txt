# One file per tessera-bake subcommand: it declares its options and runs the work.
tessera_baker_library(commands
  BakeCommand.cpp
  CaptureCommand.cpp
  CaptureInfoCommand.cpp
  CommandRegistry.cpp
  DensifyCommand.cpp
  ExportGltfCommand.cpp
  ExportWebCommand.cpp
  InfoCommand.cpp
  MergeCommand.cpp
  SynthCommand.cpp
)
target_link_libraries(tessera_baker_commands
  PUBLIC tessera::core CLI11::CLI11
  PRIVATE tessera::baker_bake tessera::baker_capture tessera::baker_colmap
    tessera::baker_densify tessera::baker_shard tessera::baker_synth
    tessera::format nlohmann_json::nlohmann_json ${OpenCV_LIBS} TBB::tbb
    # export-gltf shares its exporter with tessera-edit: engine/export.
    tessera::export
    # export-web: the default layer count, as tessera-view chooses it.
    tessera::ibr)
