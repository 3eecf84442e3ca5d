# One file per tessera-bake subcommand: it declares its options and runs the work.
target_sources(tessera_baker_lib PRIVATE
  BakeCommand.cpp
  InfoCommand.cpp
  CaptureInfoCommand.cpp
  SynthCommand.cpp
  CaptureCommand.cpp
  DensifyCommand.cpp
)
