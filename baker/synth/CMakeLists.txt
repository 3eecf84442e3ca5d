# The synthetic capture: a CPU ray tracer over a JSON scene recipe, camera paths, an
# MVS-like point cloud and the capture writer (see assets/scenes/README.md).
tessera_baker_library(synth
  Bvh.cpp
  Primitive.cpp
  RepeatedScene.cpp
  SceneRecipe.cpp
  Shading.cpp
  SynthCameras.cpp
  SynthCapture.cpp
  SynthLens.cpp
  SynthMath.cpp
  SynthModelWriter.cpp
  SynthOutput.cpp
  SynthPoints.cpp
  SynthRender.cpp
  SynthScene.cpp
)
target_link_libraries(tessera_baker_synth
  PUBLIC tessera::core tessera::ibr
  PRIVATE tessera::baker_colmap Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS}
    TBB::tbb)
# The capture records the program that wrote it (its "generator").
target_compile_definitions(tessera_baker_synth PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
