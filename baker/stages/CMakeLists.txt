# Per-view stages 2-4 of the bake: superpixels, depth samples, depth synthesis.
target_sources(tessera_baker_lib PRIVATE
  Superpixels.cpp
  DepthSamples.cpp
  SourceSearch.cpp
  JitteredGrid.cpp
  DepthSynthesis.cpp
)
