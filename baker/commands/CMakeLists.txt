# One file per tessera-bake subcommand: it declares its options and runs the work.
target_sources(tessera_baker_lib PRIVATE
  BakeCommand.cpp
  MergeCommand.cpp
  InfoCommand.cpp
  CaptureInfoCommand.cpp
  SynthCommand.cpp
  ExportGltfCommand.cpp
  CaptureCommand.cpp
  DensifyCommand.cpp
)
# export-gltf shares its exporter with tessera-edit: engine/export.
target_link_libraries(tessera_baker_lib PUBLIC tessera::export)
