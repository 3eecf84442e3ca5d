# The synthetic capture: a CPU ray tracer over a JSON scene recipe, camera paths, an
# MVS-like point cloud and the capture writer (see assets/scenes/README.md).
target_sources(tessera_baker_lib PRIVATE
  SynthMath.cpp
  SceneRecipe.cpp
  RepeatedScene.cpp
  Primitive.cpp
  Bvh.cpp
  SynthScene.cpp
  Shading.cpp
  SynthCameras.cpp
  SynthRender.cpp
  SynthPoints.cpp
  SynthModelWriter.cpp
  SynthLens.cpp
  SynthOutput.cpp
  SynthCapture.cpp
)
