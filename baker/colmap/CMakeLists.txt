# COLMAP sparse models: text and binary readers and writers, camera models, the capture's
# summary (capture-info), and the spill files that bounded-memory readers and writers use.
tessera_baker_library(colmap
  CameraModelTable.cpp
  CameraModels.cpp
  CaptureInfo.cpp
  ColmapBinaryReader.cpp
  ColmapBinaryWriter.cpp
  ColmapModel.cpp
  ColmapTextFormat.cpp
  ColmapTextReader.cpp
  ColmapTextStream.cpp
  ColmapTextWriter.cpp
  ModelStats.cpp
  ObservationSort.cpp
  SpillFile.cpp
)
target_link_libraries(tessera_baker_colmap
  PUBLIC tessera::core tessera::ibr Eigen3::Eigen nlohmann_json::nlohmann_json)
